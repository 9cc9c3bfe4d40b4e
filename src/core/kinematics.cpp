#include <utility>

#include <teleop/core/closed_form.hpp>
#include <teleop/core/kinematics.hpp>

namespace teleop::core {

Kinematics::Kinematics(KinematicModel model) : model_(std::move(model)) {}

Eigen::Isometry3d Kinematics::base_T_tool(const JointVector& q) const noexcept {
  const JointVector theta = closed_form::model_angles(model_, q);
  return closed_form::tool_pose(closed_form::arm_pose(model_, theta[0], theta[1], theta[2]), theta,
                                model_.wrist_T_tool);
}

Eigen::Isometry3d Kinematics::base_T_sensor(const JointVector& q) const noexcept {
  const JointVector theta = closed_form::model_angles(model_, q);
  return closed_form::tool_pose(closed_form::arm_pose(model_, theta[0], theta[1], theta[2]), theta,
                                model_.wrist_T_sensor);
}

Eigen::Vector3d Kinematics::base_p_wrist(const JointVector& q) const noexcept {
  return closed_form::wrist_centre(model_, closed_form::model_angles(model_, q));
}

Matrix6d Kinematics::jacobian(const JointVector& q) const noexcept {
  using closed_form::rot_z;
  const JointVector theta = closed_form::model_angles(model_, q);
  const KinematicModel& m = model_;
  const Eigen::Vector3d z_base = Eigen::Vector3d::UnitZ();
  // Joints 2 and 3 turn about −e_t, the arm plane's normal (positive θ2 lifts the arm).
  const Eigen::Vector3d e_t{-std::sin(theta[0]), std::cos(theta[0]), 0.0};
  const Eigen::Matrix3d r3 = closed_form::base_R_3(theta[0], theta[1] + theta[2]);
  const Eigen::Matrix3d r4 = r3 * rot_z(theta[3]);
  const Eigen::Vector3d p_wrist = closed_form::wrist_centre(m, theta);
  const Eigen::Vector3d p_tool =
      p_wrist + r4 * closed_form::rot_y(theta[4]) * rot_z(theta[5]) * m.wrist_T_tool.translation();

  const double s2 = std::sin(theta[1]);
  const double c2 = std::cos(theta[1]);
  const Eigen::Vector3d e_r{std::cos(theta[0]), std::sin(theta[0]), 0.0};
  const Eigen::Vector3d p_joint2{0.0, 0.0, m.l0_m};
  const Eigen::Vector3d p_joint3 =
      p_joint2 + e_r * (m.l3_m * c2 - m.l2_m * s2) + z_base * (m.l3_m * s2 + m.l2_m * c2);

  const std::array<Eigen::Vector3d, kJointCount> axis{
      z_base, -e_t, -e_t, r3.col(2), r4.col(1), (r4 * closed_form::rot_y(theta[4])).col(2)};
  const std::array<Eigen::Vector3d, kJointCount> point{
      Eigen::Vector3d::Zero(), p_joint2, p_joint3, p_wrist, p_wrist, p_wrist};
  Matrix6d j;
  for (int i = 0; i < kJointCount; ++i) {
    // dθ/dq = axis_sign: a URDF joint turning the other way flips its column.
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector3d w = axis[k] * m.axis_sign[i];
    j.block<3, 1>(0, i) = w.cross(p_tool - point[k]);
    j.block<3, 1>(3, i) = w;
  }
  return j;
}

}  // namespace teleop::core
