#pragma once
// Fixed-size types shared by every layer. SI units throughout: m, rad, s, N, N·m.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace teleop {

inline constexpr int kJointCount = 6;

using JointVector = Eigen::Matrix<double, kJointCount, 1>;  ///< one value per joint or motor
using Vector6d = Eigen::Matrix<double, 6, 1>;               ///< twist or wrench, linear part first
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// A force and torque, expressed in the frame named by the variable (e.g. `sensor_F`).
struct Wrench {
  Eigen::Vector3d force_N{Eigen::Vector3d::Zero()};    ///< force [N]
  Eigen::Vector3d torque_Nm{Eigen::Vector3d::Zero()};  ///< torque [N·m]
};

}  // namespace teleop
