#pragma once
// What one controller step did. A refused step (a fault, or a stale master) sends the last goal
// again; the faults latch the daemon's fault state and name their cause in the summary.

#include <cstdint>

#include <teleop/core/safety_monitor.hpp>

namespace teleop::core {

enum class ControllerStatus : std::uint8_t {
  kOk,                  ///< following: goals computed from the target
  kHolding,             ///< hold: the goal is the captured position
  kIkFailed,            ///< fault: the target has no admissible IK solution (see ik_status)
  kStepTooLarge,        ///< fault: the new goal is more than max_joint_step_rad from the last
  kInvalidInput,        ///< fault: a non-finite measurement
  kHoming,              ///< home: the goal is this tick's sample of the homing move
  kHomed,               ///< home: the move has arrived, the goal is the home pose
  kNoGoal,              ///< no measurement captured yet: there is nothing to send
  kMasterStale,         ///< hold: the master's newest sample is older than the watchdog allows
  kForceLimit,          ///< fault: |F| over the limit for its ticks
  kOscillation,         ///< fault: a fast oscillation of X_f or F that does not die out
  kJointPositionLimit,  ///< fault: a joint target outside the URDF's limits
  kJointVelocityLimit,  ///< fault: a joint target faster than the URDF's velocity limit
  kInvalidGoal,         ///< fault: a non-finite goal
  kJogging,             ///< jog: the goal is this tick's sample of the jog
  kJogged,              ///< jog: the move has arrived at its target
  kInvalidImpedance,    ///< fault: X_f not finite (the impedance's state is lost)
};

[[nodiscard]] const char* to_string(ControllerStatus status) noexcept;

[[nodiscard]] constexpr ControllerStatus status_of(SafetyCause cause) noexcept {
  switch (cause) {
    case SafetyCause::kNone:
      return ControllerStatus::kOk;
    case SafetyCause::kForceLimit:
      return ControllerStatus::kForceLimit;
    case SafetyCause::kOscillation:
      return ControllerStatus::kOscillation;
    case SafetyCause::kJointPositionLimit:
      return ControllerStatus::kJointPositionLimit;
    case SafetyCause::kJointVelocityLimit:
      return ControllerStatus::kJointVelocityLimit;
    case SafetyCause::kInvalidGoal:
      return ControllerStatus::kInvalidGoal;
  }
  return ControllerStatus::kInvalidGoal;
}

}  // namespace teleop::core
