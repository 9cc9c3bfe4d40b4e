#pragma once
// The foundation's simple simulated motors: each motor follows its goal with a first-order lag
// of time constant tau, its speed capped by the profile velocity (or the motor's maximum when
// the profile velocity is 0), and reports its position quantised to 4096 ticks a turn like a
// DYNAMIXEL encoder. Time advances only through step(dt), so runs are reproducible.

#include <teleop/core/types.hpp>
#include <teleop/hw/motor_set.hpp>
#include <teleop/hw/sim/simulated_device.hpp>

namespace teleop::hw::sim {

class FirstOrderMotorSet : public MotorSet, public SimulatedDevice {
 public:
  static constexpr double kTicksPerTurn = 4096.0;  ///< encoder resolution of the X series

  /// Throws std::invalid_argument for a non-finite initial position, a negative or non-finite
  /// time constant [s], or a non-positive or non-finite max velocity [rad/s].
  FirstOrderMotorSet(const JointVector& initial_rad, double time_constant_s,
                     double max_velocity_rad_s);

  void configure() override;
  /// Torque on; the goal becomes the present position, so nothing moves until a write().
  void activate() override;
  /// Torque off: the motors stop where they are (no load to back-drive them here).
  void deactivate() noexcept override;

  /// Works whenever configured (like the real encoder, also with torque off).
  HwResult read(MotorState& state) noexcept override;
  /// kNotActive unless activated; a non-finite goal or profile velocity is kCommError (refused).
  HwResult write(const MotorCommand& command) noexcept override;
  void step(double dt_s) noexcept override;

  /// The unquantised motor position [rad] (the plant's ground truth).
  [[nodiscard]] const JointVector& true_position_rad() const noexcept { return position_rad_; }
  [[nodiscard]] const JointVector& goal_position_rad() const noexcept { return goal_rad_; }
  [[nodiscard]] bool active() const noexcept { return active_; }
  [[nodiscard]] double time_s() const noexcept { return time_s_; }

  /// Rounds to the nearest encoder tick (4096 a turn).
  [[nodiscard]] static double quantise(double position_rad) noexcept;

 private:
  double time_constant_s_;
  double max_velocity_rad_s_;
  JointVector position_rad_;
  JointVector velocity_rad_s_{JointVector::Zero()};
  JointVector goal_rad_;
  JointVector profile_velocity_rad_s_{JointVector::Zero()};
  double time_s_{0.0};
  bool configured_{false};
  bool active_{false};
};

}  // namespace teleop::hw::sim
