#pragma once
// The closed-form chain of Eq. 1–3 in the model's angles θ (not the URDF's q). Shared by the
// forward and inverse kinematics so both use one convention:
//   frame 3 = Rz(θ1)·Ry(π/2 − θ2 − θ3)   (z along the forearm, y along joint 5's zero axis)
//   frame 6 = frame 3 · Rz(θ4)·Ry(θ5)·Rz(θ6)   at the wrist centre O6.

#include <cmath>

#include <teleop/core/kinematic_model.hpp>

namespace teleop::core::closed_form {

/// θ = axis_sign·q + offset [rad].
[[nodiscard]] inline JointVector model_angles(const KinematicModel& m,
                                              const JointVector& q) noexcept {
  return m.axis_sign.cwiseProduct(q) + m.zero_offset_rad;
}

/// q = (θ − offset)·axis_sign [rad] (the signs are ±1, their own inverse).
[[nodiscard]] inline JointVector urdf_angles(const KinematicModel& m,
                                             const JointVector& theta) noexcept {
  return (theta - m.zero_offset_rad).cwiseProduct(m.axis_sign);
}

[[nodiscard]] inline Eigen::Matrix3d rot_z(double a) noexcept {
  const double c = std::cos(a);
  const double s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

[[nodiscard]] inline Eigen::Matrix3d rot_y(double a) noexcept {
  const double c = std::cos(a);
  const double s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return r;
}

/// Orientation of frame 3 in base: Rz(θ1)·Ry(π/2 − θ23).
[[nodiscard]] inline Eigen::Matrix3d base_R_3(double theta1, double theta23) noexcept {
  return rot_z(theta1) * rot_y(0.5 * M_PI - theta23);
}

/// The ZYZ wrist Rz(θ4)·Ry(θ5)·Rz(θ6), written out (one sine and cosine per angle).
[[nodiscard]] inline Eigen::Matrix3d wrist_R(double t4, double t5, double t6) noexcept {
  const double s4 = std::sin(t4), c4 = std::cos(t4);
  const double s5 = std::sin(t5), c5 = std::cos(t5);
  const double s6 = std::sin(t6), c6 = std::cos(t6);
  Eigen::Matrix3d r;
  r << c4 * c5 * c6 - s4 * s6, -c4 * c5 * s6 - s4 * c6, c4 * s5,  //
      s4 * c5 * c6 + c4 * s6, -s4 * c5 * s6 + c4 * c6, s4 * s5,   //
      -s5 * c6, s5 * s6, c5;
  return r;
}

/// Rz(θ1)·Ry(π/2 − θ23) from the sines and cosines (cos(π/2 − θ23) = sin θ23).
[[nodiscard]] inline Eigen::Matrix3d base_R_3(double s1, double c1, double s23,
                                              double c23) noexcept {
  Eigen::Matrix3d r;
  r << c1 * s23, -s1, c1 * c23,  //
      s1 * s23, c1, s1 * c23,    //
      -c23, 0.0, s23;
  return r;
}

/// Joints 1–3: frame 3's orientation and the wrist centre O6 (Eq. 1–3), one sine and cosine
/// each of θ1, θ2 and θ2 + θ3.
struct ArmPose {
  Eigen::Matrix3d base_R_3;  ///< Rz(θ1)·Ry(π/2 − θ23)
  Eigen::Vector3d wrist;     ///< O6 in base [m]
};

[[nodiscard]] inline ArmPose arm_pose(const KinematicModel& m, double t1, double t2,
                                      double t3) noexcept {
  const double s1 = std::sin(t1), c1 = std::cos(t1);
  const double s2 = std::sin(t2), c2 = std::cos(t2);
  const double s23 = std::sin(t2 + t3), c23 = std::cos(t2 + t3);
  const double rho = m.l4_m * c23 + m.l3_m * c2 - m.l2_m * s2;
  ArmPose a;
  a.base_R_3 = base_R_3(s1, c1, s23, c23);
  a.wrist << c1 * rho, s1 * rho, m.l4_m * s23 + m.l3_m * s2 + m.l2_m * c2 + m.l0_m;
  return a;
}

/// Wrist centre O6 in base from θ1..θ3 (Eq. 1–3) [m].
[[nodiscard]] inline Eigen::Vector3d wrist_centre(const KinematicModel& m,
                                                  const JointVector& theta) noexcept {
  return arm_pose(m, theta[0], theta[1], theta[2]).wrist;
}

/// Frame 6 (at O6) in base.
[[nodiscard]] inline Eigen::Isometry3d base_T_wrist(const KinematicModel& m,
                                                    const JointVector& theta) noexcept {
  const ArmPose arm = arm_pose(m, theta[0], theta[1], theta[2]);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = arm.base_R_3 * wrist_R(theta[3], theta[4], theta[5]);
  t.translation() = arm.wrist;
  return t;
}

/// A frame fixed to link 6 (wrist_T_frame) in base, from the arm part and θ4..θ6.
[[nodiscard]] inline Eigen::Isometry3d tool_pose(const ArmPose& arm, const JointVector& theta,
                                                 const Eigen::Isometry3d& wrist_T_frame) noexcept {
  const Eigen::Matrix3d base_R_6 = arm.base_R_3 * wrist_R(theta[3], theta[4], theta[5]);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = base_R_6 * wrist_T_frame.linear();
  t.translation() = arm.wrist + base_R_6 * wrist_T_frame.translation();
  return t;
}

}  // namespace teleop::core::closed_form
