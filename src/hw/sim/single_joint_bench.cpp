#include <algorithm>
#include <cmath>

#include <teleop/hw/sim/single_joint_bench.hpp>

namespace teleop::hw::sim {

double mixed_master_rad(double t) {
  constexpr double kTwoPi = 6.283185307179586;
  const double ramp = std::min(1.0, t / 2.0);
  return ramp * (0.30 * std::sin(kTwoPi * 0.15 * t) + 0.15 * std::sin(kTwoPi * 0.4 * t + 1.0) +
                 0.05 * std::sin(kTwoPi * 1.0 * t + 2.0));
}

JointLoopParams conduit_bench() {
  JointLoopParams p;
  p.servo.time_constant_s = 0.02;
  p.servo.max_velocity_rad_s = 30.0;
  p.servo.max_acceleration_rad_s2 = 3000.0;
  p.tendon.backlash_rad = 0.2;
  p.tendon.slope = 0.9;
  p.tendon.deadband_rad = 0.0;
  p.tendon.friction_coefficient = 0.1;
  p.tendon.reference_bend_angle_rad = 3.14159;
  p.tendon.friction_backlash_share = 0.8;
  return p;
}

double JointLoopResult::p2p_rad(double t0, double t1) const {
  const auto i0 = static_cast<std::size_t>(std::max(0.0, t0 / dt_s));
  const auto i1 = std::min(error_rad.size(), static_cast<std::size_t>(t1 / dt_s));
  if (i0 >= i1) return std::numeric_limits<double>::quiet_NaN();
  const auto [lo, hi] = std::minmax_element(error_rad.begin() + static_cast<long>(i0),
                                            error_rad.begin() + static_cast<long>(i1));
  return *hi - *lo;
}

JointLoopResult run_joint_loop(const JointLoopParams& p) {
  ServoModel servo(p.servo);
  TendonSheathJoint joint(p.tendon);
  joint.set_bend_angle(p.bend_angle_rad);
  servo.reset(0.0);
  joint.reset(0.0);
  core::AdaptiveBacklashCompensator law(p.law);
  const double tick_rad = 2.0 * 3.141592653589793 / p.encoder_ticks_per_turn;
  double q = 0.0;
  bool changed = false;
  JointLoopResult r;
  r.dt_s = p.dt_s;
  const auto ticks = static_cast<std::size_t>(p.duration_s / p.dt_s + 0.5);
  r.error_rad.reserve(ticks);
  for (std::size_t n = 0; n < ticks; ++n) {
    const double t = static_cast<double>(n) * p.dt_s;
    if (!changed && t >= p.change_time_s) {
      joint.set_bend_angle(p.bend_after_rad);
      changed = true;
    }
    const double y_r = mixed_master_rad(t);
    const double y = std::round(q / tick_rad) * tick_rad;  // the joint encoder
    double u = y_r;
    core::AdaptiveBacklashOutput out;
    if (p.adaptive && law.update({.reference_rad = y_r, .output_rad = y, .dt_s = p.dt_s}, out) ==
                          core::AdaptiveBacklashResult::kOk) {
      u = out.command_rad;
    }
    servo.command(p.ratio * u, 0.0, 0.0);
    servo.step(p.dt_s);
    joint.drive(servo.position_rad() / p.ratio);
    q = joint.unloaded_output_rad(q);
    r.error_rad.push_back(q - y_r);
    r.chi.push_back(law.chi());
    r.d_hat_rad.push_back(law.disturbance_rad());
    r.finite = r.finite && std::isfinite(q) && std::isfinite(u);
  }
  return r;
}

}  // namespace teleop::hw::sim
