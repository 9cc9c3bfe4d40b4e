#pragma once
// Forward kinematics and the geometric Jacobian of the dental manipulator. Allocation-free.

#include <teleop/core/kinematic_model.hpp>
#include <teleop/core/types.hpp>

namespace teleop::core {

class Kinematics {
 public:
  explicit Kinematics(KinematicModel model);

  /// Pose of tool0 in base_link for joint positions q [rad] (URDF convention).
  [[nodiscard]] Eigen::Isometry3d base_T_tool(const JointVector& q) const noexcept;
  /// Pose of ft_sensor in base_link.
  [[nodiscard]] Eigen::Isometry3d base_T_sensor(const JointVector& q) const noexcept;
  /// Wrist centre O6 in base_link [m] (Eq. 1–3).
  [[nodiscard]] Eigen::Vector3d base_p_wrist(const JointVector& q) const noexcept;
  /// Geometric Jacobian of tool0's origin, expressed in base_link: rows [v (m/s); ω (rad/s)].
  [[nodiscard]] Matrix6d jacobian(const JointVector& q) const noexcept;

  [[nodiscard]] const KinematicModel& model() const noexcept { return model_; }

 private:
  KinematicModel model_;
};

}  // namespace teleop::core
