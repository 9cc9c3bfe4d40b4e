#pragma once
// One tick of telemetry, filled by the loop and written as one CSV row by the writer thread.
// Fixed size and copied by value through a ring; nothing in it owns memory.

#include <cstdint>
#include <limits>
#include <type_traits>

#include <teleop/core/types.hpp>

namespace teleop::io {

inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

struct TelemetrySample {
  std::uint64_t tick{0};                            ///< loop tick number, from 0
  double time_s{0.0};                               ///< nominal tick time [s]
  std::uint8_t state{0};                            ///< daemon state (the app's state enum value)
  std::uint8_t controller_status{0};                ///< controller step result (enum value)
  std::uint8_t ik_status{0};                        ///< inverse-kinematics result (enum value)
  double reference_m{0.0};                          ///< reference signal value [m]
  JointVector q_target_rad{JointVector::Zero()};    ///< joint target from IK [rad]
  JointVector motor_goal_rad{JointVector::Zero()};  ///< motor goal γ sent [rad]
  JointVector motor_position_rad{JointVector::Zero()};  ///< motor present position γ' [rad]
  JointVector q_measured_rad{JointVector::Zero()};      ///< joint angle from the motors [rad]
  Vector6d sensor_wrench{Vector6d::Zero()};  ///< Fx Fy Fz [N], Tx Ty Tz [N·m] in ft_sensor
  // Ground truth of a simulated plant; NaN on real hardware.
  JointVector q_true_rad{JointVector::Constant(kNotMeasured)};  ///< plant joint angle [rad]
  Eigen::Vector3d base_p_tool_true_m{Eigen::Vector3d::Constant(kNotMeasured)};    ///< tool [m]
  Eigen::Vector3d base_p_tool_target_m{Eigen::Vector3d::Constant(kNotMeasured)};  ///< goal [m]
  Eigen::Vector3d environment_force_N{Eigen::Vector3d::Constant(kNotMeasured)};   ///< base [N]
  double compute_us{0.0};  ///< tick compute time [µs]; timing, excluded from reproducibility
};

// Eigen's fixed-size matrices are not formally trivially copyable (user-provided copy, not
// declared noexcept), but they hold their coefficients inline: a copy is a plain copy of doubles
// that cannot allocate or throw. What matters for the ring is that nothing points outside.
static_assert(std::is_trivially_destructible_v<TelemetrySample>);
static_assert(std::is_standard_layout_v<TelemetrySample>);

}  // namespace teleop::io
