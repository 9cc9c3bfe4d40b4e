#pragma once
// One tick of teleopd, as a pure function of (parameters, state, inputs):
// reference → target pose X_s → IK with selection → q → transmission → goal γ.
// No I/O, no allocation, no lock, no exception; the same inputs give the same bits.

#include <cstdint>

#include <teleop/core/inverse_kinematics.hpp>
#include <teleop/core/reference_signal.hpp>
#include <teleop/core/transmission.hpp>

namespace teleop::core {

struct ControllerParams {
  TransmissionParams transmission{};            ///< q ↔ γ
  IkSelectionWeights ik_weights{};              ///< selection cost weights
  ReferenceParams reference{};                  ///< built-in reference signal
  JointVector home_q_rad{JointVector::Zero()};  ///< joints at the home (contact-zero) pose [rad]
  double max_joint_step_rad{0.01};     ///< largest joint change per tick before it is a fault [rad]
  double profile_velocity_rad_s{0.0};  ///< motor profile velocity, 0 = the motor's highest [rad/s]
};

enum class ControllerStatus : std::uint8_t {
  kOk,            ///< goals computed from the target
  kHolding,       ///< not engaged: goals hold the last command
  kIkFailed,      ///< the target has no admissible IK solution: goals hold (see ik_status)
  kStepTooLarge,  ///< the solution jumps more than max_joint_step_rad: goals hold
  kInvalidInput,  ///< a non-finite measurement: goals hold
};

[[nodiscard]] const char* to_string(ControllerStatus status) noexcept;

struct ControllerInput {
  double time_s{0.0};                                   ///< time since following started [s]
  JointVector motor_position_rad{JointVector::Zero()};  ///< measured γ' [rad]
  bool engaged{false};                                  ///< true in the following state
};

struct ControllerOutput {
  Eigen::Isometry3d base_T_tool_target{Eigen::Isometry3d::Identity()};  ///< X_s
  double reference_m{0.0};                                  ///< reference displacement [m]
  JointVector q_target_rad{JointVector::Zero()};            ///< IK result q [rad]
  JointVector motor_goal_rad{JointVector::Zero()};          ///< γ sent to the motors [rad]
  JointVector profile_velocity_rad_s{JointVector::Zero()};  ///< profile velocity [rad/s]
  IkStatus ik_status{IkStatus::kOk};                        ///< status of this tick's IK
  ControllerStatus status{ControllerStatus::kHolding};      ///< status of this tick
};

class Controller {
 public:
  Controller(const KinematicModel& model, const ControllerParams& params);

  /// Anchors the controller to the measured motors (at activation): the held goal becomes the
  /// present position and the IK seed the joints it implies.
  void reset(const JointVector& motor_position_rad) noexcept;

  ControllerStatus update(const ControllerInput& input, ControllerOutput& output) noexcept;

  [[nodiscard]] const Eigen::Isometry3d& base_T_tool_home() const noexcept { return home_; }
  [[nodiscard]] const InverseKinematics& ik() const noexcept { return ik_; }
  [[nodiscard]] const Transmission& transmission() const noexcept { return transmission_; }

 private:
  ControllerParams params_;
  InverseKinematics ik_;
  Transmission transmission_;
  ReferenceSignal reference_;
  Eigen::Isometry3d home_;
  JointVector q_last_;     // last commanded joints: IK seed and hold value
  JointVector goal_last_;  // last motor goal
};

}  // namespace teleop::core
