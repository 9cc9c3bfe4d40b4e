#pragma once
// The ground truth of a simulated plant: where the arm really is, which no real sensor reports.
// It is optional by construction: Hardware::plant_truth is null on real hardware, so the code
// that scores a run (the log's *_true columns, the summary's tracking section) needs no
// simulator header and no driver can feed it to the controller by mistake.

#include <Eigen/Core>

#include <teleop/core/types.hpp>

namespace teleop::hw {

/// What only the log, the summary and a simulated output encoder may see.
struct PlantTruth {
  double time_s{0.0};                                   ///< plant time [s]
  JointVector q_rad{JointVector::Zero()};               ///< joint outputs [rad]
  JointVector motor_position_rad{JointVector::Zero()};  ///< shaft angles, unquantised [rad]
  JointVector joint_load_Nm{JointVector::Zero()};  ///< τ = Jᵀ·F from the environment [N·m]
  Eigen::Vector3d base_p_tool_m{Eigen::Vector3d::Zero()};       ///< tool0 origin [m]
  Eigen::Vector3d base_p_tool_rest_m{Eigen::Vector3d::Zero()};  ///< tool0 at rest at start [m]
  /// What the linear encoder reads: tool0 while its plunger touches the tool, the plunger's tip
  /// at the end of its travel once the tool has retracted past it (tool0 for other kinds) [m].
  Eigen::Vector3d base_p_plunger_m{Eigen::Vector3d::Zero()};
  Eigen::Vector3d environment_force_N{Eigen::Vector3d::Zero()};  ///< force on the tool [N]
  double penetration_m{0.0};                                     ///< n·(p − p_contact) [m]
  bool configuration_changed{false};                             ///< the bend change has happened
};

}  // namespace teleop::hw
