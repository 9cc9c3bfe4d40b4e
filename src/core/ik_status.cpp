#include <teleop/core/inverse_kinematics.hpp>

namespace teleop::core {

const char* to_string(IkStatus status) noexcept {
  switch (status) {
    case IkStatus::kOk:
      return "ok";
    case IkStatus::kUnreachable:
      return "unreachable";
    case IkStatus::kOutsideLimits:
      return "outside_limits";
    case IkStatus::kInvalidTarget:
      return "invalid_target";
  }
  return "unknown";
}

}  // namespace teleop::core
