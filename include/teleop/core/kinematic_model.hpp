#pragma once
// The geometry the closed-form kinematics needs, read from a URDF by teleop::model.
// Nothing in core hard-codes a length: every number here comes from the robot description.

#include <array>

#include <teleop/core/types.hpp>

namespace teleop::core {

/// Limits of one joint, from the URDF <limit> element.
struct JointLimits {
  double lower_rad{0.0};       ///< lowest position [rad]
  double upper_rad{0.0};       ///< highest position [rad]
  double velocity_rad_s{0.0};  ///< speed limit [rad/s]
  double effort_Nm{0.0};       ///< torque limit [N·m]
};

/// Lengths of the asymmetric configuration (dental paper, Table I, Eq. 1–3), in metres.
/// The symmetric configuration is the same family with l2 = 0.
struct KinematicModel {
  double l0_m{0.0};  ///< base height: base_link origin to the joint-2 axis along z [m]
  double l2_m{0.0};  ///< L-shaped offset between joints 2 and 3 [m]
  double l3_m{0.0};  ///< joint 2 to joint 3 along the upper arm [m]
  double l4_m{0.0};  ///< joint 3 to the wrist centre O6 [m]
  /// Joint zero offsets: q_model = q_urdf + offset, so the URDF's zero maps to Eq. 1–3's zero
  /// [rad].
  JointVector zero_offset_rad{JointVector::Zero()};
  /// Joint axis signs relative to the closed form's convention (+1 or −1).
  JointVector axis_sign{JointVector::Ones()};
  /// Frame 6 is Rz(θ1)·Ry(π/2 − θ2 − θ3)·Rz(θ4)·Ry(θ5)·Rz(θ6) at O6 (z along the last axis).
  Eigen::Isometry3d wrist_T_tool{Eigen::Isometry3d::Identity()};    ///< O6 frame to tool0 (l5, l6)
  Eigen::Isometry3d wrist_T_sensor{Eigen::Isometry3d::Identity()};  ///< O6 frame to ft_sensor
  std::array<JointLimits, kJointCount> limits{};                    ///< per joint, URDF order
};

}  // namespace teleop::core
