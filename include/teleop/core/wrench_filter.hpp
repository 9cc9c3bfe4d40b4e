#pragma once
// The F/T path of Fig. 3 before the impedance: a software bias (tare over N samples when following
// begins), the tool's gravity removed, the wrench moved from ft_sensor to tool0 (the adjoint), a
// first-order low-pass and a deadband. The wrench is what the environment applies to the tool.

#include <cstdint>

#include <teleop/core/types.hpp>

namespace teleop::core {

struct WrenchFilterParams {
  int tare_samples{200};     ///< samples averaged into the bias (0: no tare)
  double tool_mass_kg{0.0};  ///< mass carried by the sensor (drill, holder) [kg]
  Eigen::Vector3d sensor_p_com_m{Eigen::Vector3d::Zero()};  ///< its centre of mass in ft_sensor [m]
  Eigen::Vector3d base_gravity_m_s2{0.0, 0.0, -9.80665};    ///< gravity in base_link [m/s²]
  /// Pose of ft_sensor in tool0 (from the robot model).
  Eigen::Isometry3d tool_T_sensor{Eigen::Isometry3d::Identity()};
  double cutoff_hz{20.0};            ///< low-pass corner frequency [Hz]; 0 = no filtering
  double force_deadband_N{0.1};      ///< force magnitude treated as zero [N]
  double torque_deadband_Nm{0.005};  ///< torque magnitude treated as zero [N·m]
};

enum class WrenchStatus : std::uint8_t {
  kIdle,     ///< no tare yet: the output is zero
  kTaring,   ///< averaging the bias: the output is zero
  kOk,       ///< the output is the filtered wrench
  kInvalid,  ///< a non-finite or missing reading: the output holds the last value
};

struct WrenchFilterInput {
  Wrench sensor_W{};  ///< raw reading in ft_sensor [N, N·m]
  bool fresh{false};  ///< a new reading this tick (else the filter holds)
  Eigen::Matrix3d base_R_sensor{Eigen::Matrix3d::Identity()};  ///< sensor orientation (gravity)
};

struct WrenchFilterOutput {
  Wrench tool_W{};  ///< filtered wrench at tool0, in tool0 [N, N·m]
  /// The same force before the low-pass and the deadband (tared, gravity removed, at tool0, in
  /// tool0) [N]: what the safety's force limit acts on, so that no filter setting can hide it.
  Eigen::Vector3d unfiltered_force_N{Eigen::Vector3d::Zero()};
  WrenchStatus status{WrenchStatus::kIdle};  ///< what the output is
};

class WrenchFilter {
 public:
  WrenchFilter(const WrenchFilterParams& params, double dt_s) noexcept;

  /// Drops the bias and the filter's state and averages the next tare_samples readings.
  void start_tare() noexcept;
  /// A new corner and deadbands, keeping the filter's state and the bias: the output stays
  /// continuous (the low-pass carries on from where it is).
  void retune(double cutoff_hz, double force_deadband_N, double torque_deadband_Nm,
              double dt_s) noexcept;
  void update(const WrenchFilterInput& input, WrenchFilterOutput& output) noexcept;

  /// Gravity's wrench on the tool load, in ft_sensor, for a sensor orientation.
  [[nodiscard]] Vector6d gravity_wrench(const Eigen::Matrix3d& base_R_sensor) const noexcept;
  /// A wrench at ft_sensor (in ft_sensor) moved to tool0 (in tool0): the adjoint's transpose.
  [[nodiscard]] Vector6d to_tool(const Vector6d& sensor_w) const noexcept;
  /// Low-pass gain per tick, 1 − exp(−2π·f_c·Δt) (the exact discretisation of 1/(1 + s/ω_c)).
  [[nodiscard]] double smoothing() const noexcept { return alpha_; }
  [[nodiscard]] const Vector6d& bias() const noexcept { return bias_; }

 private:
  WrenchFilterParams params_;
  double alpha_;
  Vector6d bias_{Vector6d::Zero()};
  Vector6d sum_{Vector6d::Zero()};
  Vector6d filtered_{Vector6d::Zero()};
  int taken_{0};
  WrenchStatus status_{WrenchStatus::kIdle};
  Wrench last_{};
  Eigen::Vector3d last_unfiltered_N_{Eigen::Vector3d::Zero()};
};

}  // namespace teleop::core
