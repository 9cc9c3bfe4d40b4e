#include <cmath>
#include <limits>

#include <teleop/core/safety_monitor.hpp>

namespace teleop::core {

JointVector velocity_guard_steps(const SafetyParams& params,
                                 const std::array<JointLimits, kJointCount>& limits,
                                 double dt_s) noexcept {
  JointVector step;
  for (int j = 0; j < kJointCount; ++j) {
    const double v = limits[static_cast<std::size_t>(j)].velocity_rad_s;
    step[j] =
        v > 0.0 ? v * params.velocity_limit_scale * dt_s : std::numeric_limits<double>::infinity();
  }
  return step;
}

SafetyMonitor::SafetyMonitor(const SafetyParams& params,
                             const std::array<JointLimits, kJointCount>& limits,
                             double dt_s) noexcept
    : params_(params),
      max_step_(velocity_guard_steps(params, limits, dt_s)),
      oscillation_{OscillationDetector(params.displacement_oscillation, dt_s),
                   OscillationDetector(params.displacement_oscillation, dt_s),
                   OscillationDetector(params.displacement_oscillation, dt_s),
                   OscillationDetector(params.force_oscillation, dt_s),
                   OscillationDetector(params.force_oscillation, dt_s),
                   OscillationDetector(params.force_oscillation, dt_s)} {
  for (int j = 0; j < kJointCount; ++j) {
    const JointLimits& l = limits[static_cast<std::size_t>(j)];
    lower_[j] = l.lower_rad + params.joint_limit_margin_rad;
    upper_[j] = l.upper_rad - params.joint_limit_margin_rad;
  }
}

void SafetyMonitor::reset(const JointVector& q_rad) noexcept {
  q_last_ = q_rad;
  over_force_ = 0;
  for (auto& d : oscillation_) d.reset();
}

bool SafetyMonitor::master_stale(double time_s, double stamp_s, bool valid) const noexcept {
  return !valid || !(time_s - stamp_s <= params_.master_timeout_s);
}

std::optional<Fault> SafetyMonitor::check_wrench(const Eigen::Vector3d& limit_force_N,
                                                 const Eigen::Vector3d& force_N,
                                                 const Eigen::Vector3d& displacement_m) noexcept {
  if (params_.oscillation_enabled) {
    // Every detector sees every tick, so none misses the start of an oscillation.
    bool oscillating = false;
    for (int i = 0; i < 3; ++i) {
      oscillating |= oscillation_[static_cast<std::size_t>(i)].update(displacement_m[i]);
      oscillating |= oscillation_[static_cast<std::size_t>(i) + 3].update(force_N[i]);
    }
    if (oscillating) return Fault::kOscillation;
  }
  // NaN counts as over the limit: a force that cannot be read cannot be trusted.
  over_force_ = limit_force_N.norm() <= params_.force_limit_N ? 0 : over_force_ + 1;
  if (over_force_ >= params_.force_limit_ticks) return Fault::kForceLimit;
  return std::nullopt;
}

std::optional<Fault> SafetyMonitor::check_goal(const JointVector& q_rad,
                                               const JointVector& motor_goal_rad) noexcept {
  if (!q_rad.allFinite() || !motor_goal_rad.allFinite()) return Fault::kInvalidGoal;
  if ((q_rad.array() < lower_.array()).any() || (q_rad.array() > upper_.array()).any()) {
    return Fault::kJointPositionLimit;
  }
  if (((q_rad - q_last_).cwiseAbs().array() > max_step_.array()).any()) {
    return Fault::kJointVelocityLimit;
  }
  q_last_ = q_rad;
  return std::nullopt;
}

}  // namespace teleop::core
