#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <teleop/hw/sim/first_order_motor_set.hpp>

namespace teleop::hw::sim {

namespace {
constexpr double kRadPerTick = 2.0 * std::numbers::pi / FirstOrderMotorSet::kTicksPerTurn;
}  // namespace

FirstOrderMotorSet::FirstOrderMotorSet(const JointVector& initial_rad, double time_constant_s,
                                       double max_velocity_rad_s)
    : time_constant_s_(time_constant_s),
      max_velocity_rad_s_(max_velocity_rad_s),
      position_rad_(initial_rad),
      goal_rad_(initial_rad) {
  if (!initial_rad.allFinite()) {
    throw std::invalid_argument("simulated motors: initial position must be finite");
  }
  if (!std::isfinite(time_constant_s) || time_constant_s < 0.0) {
    throw std::invalid_argument("simulated motors: time constant must be finite and >= 0 s (got " +
                                std::to_string(time_constant_s) + ")");
  }
  if (!std::isfinite(max_velocity_rad_s) || max_velocity_rad_s <= 0.0) {
    throw std::invalid_argument(
        "simulated motors: max velocity must be finite and > 0 rad/s (got " +
        std::to_string(max_velocity_rad_s) + ")");
  }
}

void FirstOrderMotorSet::configure() {
  configured_ = true;
}

void FirstOrderMotorSet::activate() {
  configured_ = true;
  goal_rad_ = position_rad_;
  profile_velocity_rad_s_.setZero();
  active_ = true;
}

void FirstOrderMotorSet::deactivate() noexcept {
  active_ = false;
  velocity_rad_s_.setZero();
}

double FirstOrderMotorSet::quantise(double position_rad) noexcept {
  return std::round(position_rad / kRadPerTick) * kRadPerTick;
}

HwResult FirstOrderMotorSet::read(MotorState& state) noexcept {
  if (!configured_) return HwResult::kNotActive;
  for (int i = 0; i < kJointCount; ++i) state.position_rad[i] = quantise(position_rad_[i]);
  state.velocity_rad_s = velocity_rad_s_;
  state.current_A.setZero();
  state.hardware_error.fill(0);
  state.stamp_s = time_s_;
  return HwResult::kOk;
}

HwResult FirstOrderMotorSet::write(const MotorCommand& command) noexcept {
  if (!active_) return HwResult::kNotActive;
  if (!command.goal_position_rad.allFinite() || !command.profile_velocity_rad_s.allFinite()) {
    return HwResult::kCommError;
  }
  goal_rad_ = command.goal_position_rad;
  profile_velocity_rad_s_ = command.profile_velocity_rad_s.cwiseAbs();
  return HwResult::kOk;
}

void FirstOrderMotorSet::step(double dt_s) noexcept {
  if (!(dt_s > 0.0)) return;
  time_s_ += dt_s;
  if (!active_) return;
  // Exact step of x' = (goal − x)/tau over dt, then the speed limit on the result.
  const double approach = time_constant_s_ > 0.0 ? -std::expm1(-dt_s / time_constant_s_) : 1.0;
  for (int i = 0; i < kJointCount; ++i) {
    const double profile = profile_velocity_rad_s_[i];
    const double limit =
        profile > 0.0 ? std::min(profile, max_velocity_rad_s_) : max_velocity_rad_s_;
    const double max_step = limit * dt_s;
    const double delta =
        std::clamp((goal_rad_[i] - position_rad_[i]) * approach, -max_step, max_step);
    position_rad_[i] += delta;
    velocity_rad_s_[i] = delta / dt_s;
  }
}

}  // namespace teleop::hw::sim
