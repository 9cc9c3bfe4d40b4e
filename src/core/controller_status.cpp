#include <teleop/core/controller_status.hpp>

namespace teleop::core {

const char* to_string(Progress progress) noexcept {
  switch (progress) {
    case Progress::kOk:
      return "ok";
    case Progress::kHolding:
      return "holding";
    case Progress::kHoming:
      return "homing";
    case Progress::kHomed:
      return "homed";
    case Progress::kNoGoal:
      return "no_goal";
    case Progress::kMasterStale:
      return "master_stale";
    case Progress::kJogging:
      return "jogging";
    case Progress::kJogged:
      return "jogged";
    case Progress::kRefused:
      return "refused";
  }
  return "unknown";
}

const char* to_string(ControllerStatus status) noexcept {
  const std::optional<Fault> fault = status.fault();
  return fault ? to_string(*fault) : to_string(status.progress());
}

}  // namespace teleop::core
