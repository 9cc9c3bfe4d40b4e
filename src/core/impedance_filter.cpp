#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include <Eigen/Eigenvalues>

#include <teleop/core/impedance_filter.hpp>
#include <teleop/core/parameter_error.hpp>

namespace teleop::core {

ImpedanceStep impedance_step(double mass, double damping, double stiffness, double dt_s) {
  // The augmented system d/dt [x, v, F] = [[0, 1, 0], [−K/M, −D/M, 1/M], [0, 0, 0]]·[x, v, F]
  // holds F over the tick; its exponential carries Φ in the top-left and Γ in the last column.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  a(0, 1) = 1.0;
  a(1, 0) = -stiffness / mass;
  a(1, 1) = -damping / mass;
  a(1, 2) = 1.0 / mass;
  const Eigen::Matrix3d e = (a * dt_s).exp();
  ImpedanceStep s;
  s.phi = e.topLeftCorner<2, 2>();
  s.gamma = e.topRightCorner<2, 1>();
  return s;
}

namespace {

// A step that keeps X_f finite and does not grow it by itself: Φ and Γ finite and Φ's eigenvalues
// inside the unit circle, as the exact step of M > 0, D ≥ 0, K ≥ 0 has them (on it for D = 0;
// the margin is the exponential's rounding). Extreme ratios (M = 1e-300 with K = 1e10) overflow
// the exponential to NaN: X_f would be NaN from the first tick in contact.
bool discretised(const ImpedanceStep& step) {
  if (!step.phi.allFinite() || !step.gamma.allFinite()) return false;
  constexpr double kRoundingMargin = 1e-9;
  return step.phi.eigenvalues().cwiseAbs().maxCoeff() <= 1.0 + kRoundingMargin;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

std::array<ImpedanceStep, 6> impedance_steps(const ImpedanceParams& params, double dt_s) {
  std::array<ImpedanceStep, 6> steps{};
  for (int i = 0; i < 6; ++i) {
    if (!params.axis_enabled[static_cast<std::size_t>(i)]) continue;
    const double m = params.mass[i];
    const double d = params.damping[i];
    const double k = params.stiffness[i];
    const char* bad = !(m > 0.0) || !std::isfinite(m)    ? "impedance.mass"
                      : !(d >= 0.0) || !std::isfinite(d) ? "impedance.damping"
                      : !(k >= 0.0) || !std::isfinite(k) ? "impedance.stiffness"
                                                         : nullptr;
    if (bad != nullptr) {
      throw ParameterError(bad,
                           "impedance axis " + std::to_string(i) + ": needs M > 0, D ≥ 0, K ≥ 0");
    }
    const ImpedanceStep step = impedance_step(m, d, k, dt_s);
    if (!discretised(step)) {
      throw ParameterError("impedance.mass", "impedance axis " + std::to_string(i) +
                                                 ": M = " + number(m) + ", D = " + number(d) +
                                                 ", K = " + number(k) + " at Δt = " + number(dt_s) +
                                                 " s cannot be discretised (K/M, D/M or 1/M out "
                                                 "of range): raise M or lower K and D");
    }
    steps[static_cast<std::size_t>(i)] = step;
  }
  return steps;
}

ImpedanceFilter::ImpedanceFilter(const ImpedanceParams& params, double dt_s)
    : params_(params), steps_(impedance_steps(params, dt_s)) {
  reset();
}

void ImpedanceFilter::retune(const ImpedanceParams& params,
                             const std::array<ImpedanceStep, 6>& steps) noexcept {
  params_ = params;
  steps_ = steps;
}

void ImpedanceFilter::reset() noexcept {
  for (auto& s : state_) s.setZero();
}

void ImpedanceFilter::update(const Vector6d& base_w, ImpedanceOutput& output) noexcept {
  output.saturated = 0;
  for (int i = 0; i < 6; ++i) {
    const auto u = static_cast<std::size_t>(i);
    Eigen::Vector2d& s = state_[u];
    // A non-finite force would poison the state for good: that tick the state holds (the
    // wrench filter reports the bad reading).
    if (params_.axis_enabled[u] && std::isfinite(base_w[i])) {
      s = steps_[u].phi * s + steps_[u].gamma * base_w[i];
    }
    const double bound = i < 3 ? params_.max_displacement_m : params_.max_rotation_rad;
    if (std::abs(s[0]) > bound) {
      // At the bound the displacement stops and its velocity with it, so it leaves at once.
      s[0] = std::clamp(s[0], -bound, bound);
      s[1] = 0.0;
      output.saturated |= static_cast<std::uint8_t>(1U << u);
    }
    output.displacement[i] = s[0];
    output.velocity[i] = s[1];
  }
}

}  // namespace teleop::core
