#include <algorithm>
#include <cmath>
#include <limits>

#include <teleop/core/adaptive_backlash_compensator.hpp>

namespace teleop::core {

AdaptiveBacklashCompensator::AdaptiveBacklashCompensator(
    const AdaptiveBacklashParams& params) noexcept
    : params_(params) {
  reset();
}

void AdaptiveBacklashCompensator::reset() noexcept {
  chi_ = std::clamp(params_.chi_initial, params_.chi_min, params_.chi_max);
  d_hat_ = std::clamp(params_.disturbance_initial_rad, 0.0, params_.disturbance_max_rad);
  integral_ = 0.0;
}

AdaptiveBacklashResult AdaptiveBacklashCompensator::update(
    const AdaptiveBacklashInput& input, AdaptiveBacklashOutput& output) noexcept {
  const double y_r = input.reference_rad;
  const double dt = input.dt_s;
  if (!std::isfinite(y_r) || !std::isfinite(input.output_rad) || !std::isfinite(dt) ||
      !(dt > 0.0) || !(input.command_min_rad <= input.command_max_rad)) {
    // Nothing to learn from: pass the reference through, as an uncompensated drive would.
    output.command_rad = std::isfinite(y_r) ? y_r : 0.0;
    output.error_rad = output.omega_rad = 0.0;
    output.saturated = false;
    output.chi = chi_;
    output.disturbance_rad = d_hat_;
    return AdaptiveBacklashResult::kInvalidInput;
  }
  const AdaptiveBacklashParams& p = params_;
  const double e = input.output_rad - y_r;
  const auto command_at = [&](double integral, double& omega) {
    omega = e + p.alpha * integral;
    const double switching = omega / (std::abs(omega) + p.switching_width_rad);
    return chi_ * (y_r - p.k * omega - switching * d_hat_);
  };
  const double lo = input.command_min_rad;
  const double hi = input.command_max_rad;
  double omega = 0.0;
  double u = command_at(integral_ + e * dt, omega);
  // u falls as ω rises (χ̂ > 0): a positive e·dt drives u down, a negative one up.
  const bool outward = (u < lo && e > 0.0) || (u > hi && e < 0.0);
  if (outward) {
    u = command_at(integral_, omega);
  } else {
    integral_ += e * dt;
  }
  const bool saturated = u < lo || u > hi;
  output.command_rad = std::clamp(u, lo, hi);
  output.saturated = saturated;
  // The estimates move after the command that used them: the tick's command is the law's u(t).
  // While saturated the error is the motor's speed, not the plant's c or D: nothing to learn.
  if (!saturated) {
    chi_ = std::clamp(chi_ - p.delta1 * y_r * omega * dt, p.chi_min, p.chi_max);
    d_hat_ = std::clamp(d_hat_ + p.delta2 * std::abs(omega) * dt, 0.0, p.disturbance_max_rad);
  }
  output.error_rad = e;
  output.omega_rad = omega;
  output.chi = chi_;
  output.disturbance_rad = d_hat_;
  return AdaptiveBacklashResult::kOk;
}

double AdaptiveBacklashCompensator::stable_gain_limit(double lag_s, double dt_s) noexcept {
  if (!(lag_s > 0.0)) return 1.0;
  if (!std::isfinite(lag_s)) return std::numeric_limits<double>::infinity();
  const double a = std::exp(-dt_s / lag_s);
  return (1.0 + a) / (1.0 - a);
}

double AdaptiveBacklashCompensator::peak_loop_gain() const noexcept {
  return params_.chi_max * (params_.k + params_.disturbance_max_rad / params_.switching_width_rad);
}

}  // namespace teleop::core
