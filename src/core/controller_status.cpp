#include <teleop/core/controller_status.hpp>

namespace teleop::core {

const char* to_string(ControllerStatus status) noexcept {
  switch (status) {
    case ControllerStatus::kOk:
      return "ok";
    case ControllerStatus::kHolding:
      return "holding";
    case ControllerStatus::kIkFailed:
      return "ik_failed";
    case ControllerStatus::kStepTooLarge:
      return "step_too_large";
    case ControllerStatus::kInvalidInput:
      return "invalid_input";
    case ControllerStatus::kHoming:
      return "homing";
    case ControllerStatus::kHomed:
      return "homed";
    case ControllerStatus::kNoGoal:
      return "no_goal";
    case ControllerStatus::kMasterStale:
      return "master_stale";
    case ControllerStatus::kForceLimit:
      return to_string(SafetyCause::kForceLimit);
    case ControllerStatus::kOscillation:
      return to_string(SafetyCause::kOscillation);
    case ControllerStatus::kJointPositionLimit:
      return to_string(SafetyCause::kJointPositionLimit);
    case ControllerStatus::kJointVelocityLimit:
      return to_string(SafetyCause::kJointVelocityLimit);
    case ControllerStatus::kJogging:
      return "jogging";
    case ControllerStatus::kJogged:
      return "jogged";
    case ControllerStatus::kInvalidGoal:
      return to_string(SafetyCause::kInvalidGoal);
    case ControllerStatus::kInvalidImpedance:
      return "invalid_impedance";
  }
  return "unknown";
}

}  // namespace teleop::core
