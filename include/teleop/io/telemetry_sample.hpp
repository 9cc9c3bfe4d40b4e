#pragma once
// One tick of telemetry, filled by the loop and written as one CSV row by the writer thread.
// Fixed size and copied by value through a ring; nothing in it owns memory.

#include <array>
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
  // The control pipeline (Fig. 3), base_link unless named otherwise.
  Eigen::Vector3d master_p_m{Eigen::Vector3d::Zero()};              ///< X_m position [m]
  Eigen::Vector3d master_r_rad{Eigen::Vector3d::Zero()};            ///< X_m rotation vector [rad]
  Eigen::Vector3d compensation_m{Eigen::Vector3d::Zero()};          ///< X_c [m]
  Vector6d impedance{Vector6d::Zero()};                             ///< X_f [m × 3, rad × 3]
  Eigen::Vector3d base_p_tool_actuated_m{Eigen::Vector3d::Zero()};  ///< X_a position [m]
  // Ground truth, here because it fills the hole before tool_wrench's 16-byte alignment (the
  // log's column order is telemetry_columns.hpp's, beside tool_true).
  /// What the simulated linear encoder reads: the tool while its plunger touches it [m].
  Eigen::Vector3d base_p_plunger_true_m{Eigen::Vector3d::Constant(kNotMeasured)};
  Vector6d tool_wrench{Vector6d::Zero()};  ///< filtered wrench at tool0, in tool0 [N, N·m]
  std::array<std::uint8_t, 3> compensation_case{};  ///< Eq. 8's k per axis (1 … 4)
  std::uint8_t boosting{0};                         ///< bit j: motor j on the reversal boost
  std::uint8_t mapping_flags{0};                    ///< the mapping's flags (bit values)
  std::uint8_t wrench_status{0};                    ///< the wrench filter's state (enum value)
  std::uint8_t reduced_speed{0};  ///< bit 0: the reduced-speed mode is on, bit 1: a cap limited
  JointVector profile_velocity_rad_s{JointVector::Zero()};  ///< profile sent, 0 = highest [rad/s]
  JointVector profile_acceleration_rad_s2{JointVector::Zero()};  ///< sent, 0 = highest [rad/s²]
  // The adaptive law (per joint).
  JointVector q_reference_rad{JointVector::Zero()};  ///< y_r: joint target before the law [rad]
  JointVector q_output_rad{JointVector::Constant(kNotMeasured)};  ///< y: output encoder [rad]
  JointVector adaptive_chi{JointVector::Ones()};                  ///< χ̂ [-]
  JointVector adaptive_disturbance_rad{JointVector::Zero()};      ///< D̂ [rad]
  std::uint8_t adaptive_active{0};  ///< bit j: the law set joint j's target this tick
  double compute_us{0.0};  ///< tick compute time [µs]; timing, excluded from reproducibility
};

// Eigen's fixed-size matrices are not formally trivially copyable (user-provided copy, not
// declared noexcept), but they hold their coefficients inline: a copy is a plain copy of doubles
// that cannot allocate or throw. What matters for the ring is that nothing points outside.
static_assert(std::is_trivially_destructible_v<TelemetrySample>);
static_assert(std::is_standard_layout_v<TelemetrySample>);

}  // namespace teleop::io
