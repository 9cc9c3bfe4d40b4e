#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <teleop/core/impedance_filter.hpp>
#include <teleop/core/parameter_error.hpp>

namespace teleop::core {
namespace {

constexpr double kDt = 0.001;      // [s]
constexpr double kRelTol = 1e-10;  // exact discretisation: the discrete and continuous
                                   // solutions agree to rounding at every sample
constexpr double kExpTol = 1e-12;  // e^{AΔt} by scaling and squaring: rounding × (1 + ‖AΔt‖)

// The continuous step response x(t) of M·ẍ + D·ẋ + K·x = F from rest, in closed form.
double step_response(double m, double d, double k, double f, double t) {
  const double wn = std::sqrt(k / m);
  const double zeta = d / (2.0 * std::sqrt(k * m));
  const double xs = f / k;
  if (zeta < 1.0) {
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    return xs * (1.0 -
                 std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t)));
  }
  if (zeta == 1.0) return xs * (1.0 - std::exp(-wn * t) * (1.0 + wn * t));
  const double s = wn * std::sqrt(zeta * zeta - 1.0);
  const double p1 = -zeta * wn + s;  // the slow pole
  const double p2 = -zeta * wn - s;
  return xs * (1.0 + (p2 * std::exp(p1 * t) - p1 * std::exp(p2 * t)) / (p1 - p2));
}

ImpedanceParams one_axis(double m, double d, double k) {
  ImpedanceParams p;
  p.axis_enabled = {true, false, false, false, false, false};
  p.mass[0] = m;
  p.damping[0] = d;
  p.stiffness[0] = k;
  p.max_displacement_m = 1e9;
  return p;
}

void expect_matches_continuous(double m, double d, double k) {
  ImpedanceFilter f(one_axis(m, d, k), kDt);
  ImpedanceOutput out;
  const double force = 2.0;  // [N]
  double worst = 0.0;
  for (int n = 1; n <= 5000; ++n) {
    f.update((Vector6d() << force, 0, 0, 0, 0, 0).finished(), out);
    const double want = step_response(m, d, k, force, n * kDt);
    worst = std::max(worst, std::abs(out.displacement[0] - want) / (force / k));
  }
  EXPECT_LT(worst, kRelTol) << "M=" << m << " D=" << d << " K=" << k;
}

TEST(ImpedanceFilter, DiscreteStepResponseIsTheContinuousOneAtEverySample) {
  expect_matches_continuous(1.0, 0.4, 4.0);  // under-damped, ζ = 0.1
  expect_matches_continuous(1.0, 4.0, 4.0);  // critically damped
  // The paper's runs in SI (M = 0.8258 kg; D, K ×1000): all over-damped.
  expect_matches_continuous(0.8258, 1000.0, 1000.0);
  expect_matches_continuous(0.8258, 100.0, 1000.0);
  expect_matches_continuous(0.8258, 50.0, 500.0);
  expect_matches_continuous(0.8258, 100.0, 100.0);
}

TEST(ImpedanceFilter, SettlesAtForceOverStiffness) {
  // The paper's K = 1 (N/mm) is 1000 N/m: 1 mm per newton; K = 0.5 gives 2 mm per newton.
  for (double k : {1000.0, 500.0, 100.0}) {
    ImpedanceFilter f(one_axis(0.8258, 100.0, k), kDt);
    ImpedanceOutput out;
    for (int n = 0; n < 30000; ++n) f.update((Vector6d() << 1.0, 0, 0, 0, 0, 0).finished(), out);
    EXPECT_NEAR(out.displacement[0], 1.0 / k, 1e-9 / k) << k;
  }
}

TEST(ImpedanceFilter, TransitionIsStableForEveryPositiveMDK) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> log10(-4.0, 4.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double m = std::pow(10.0, log10(rng));
    const double d = std::pow(10.0, log10(rng));
    const double k = std::pow(10.0, log10(rng));
    const double dt = std::pow(10.0, log10(rng) / 2.0 - 3.0);
    const ImpedanceStep s = impedance_step(m, d, k, dt);
    ASSERT_TRUE(s.phi.allFinite() && s.gamma.allFinite());
    const double radius = s.phi.eigenvalues().cwiseAbs().maxCoeff();
    ASSERT_LT(radius, 1.0) << m << " " << d << " " << k << " " << dt;
    // The discrete map keeps the continuous steady state x = F/K, v = 0: Γ·K = (I − Φ)·[1, 0]ᵀ
    // (compared scaled by K, where both sides are O(1)).
    const Eigen::Vector2d lhs = s.gamma * k;
    const Eigen::Vector2d rhs = (Eigen::Matrix2d::Identity() - s.phi).col(0);
    const double a_norm = (k / m + d / m + 1.0 / m + 1.0) * dt;
    ASSERT_NEAR((lhs - rhs).norm(), 0.0, kExpTol * (1.0 + a_norm))
        << m << " " << d << " " << k << " " << dt;
  }
}

TEST(ImpedanceFilter, BoundsTheDisplacementAndLeavesTheBoundAtOnce) {
  ImpedanceParams p = one_axis(0.8258, 100.0, 100.0);
  p.max_displacement_m = 0.002;
  ImpedanceFilter f(p, kDt);
  ImpedanceOutput out;
  for (int n = 0; n < 5000; ++n) f.update((Vector6d() << 5.0, 0, 0, 0, 0, 0).finished(), out);
  EXPECT_EQ(out.displacement[0], 0.002);
  EXPECT_EQ(out.saturated, 1);
  f.update((Vector6d() << -5.0, 0, 0, 0, 0, 0).finished(), out);
  EXPECT_LT(out.displacement[0], 0.002);
  EXPECT_EQ(out.saturated, 0);
}

TEST(ImpedanceFilter, DisabledAxesAndNonFiniteForcesLeaveTheStateAlone) {
  ImpedanceFilter f(one_axis(1.0, 1.0, 1.0), kDt);
  ImpedanceOutput out;
  f.update((Vector6d() << 1.0, 1.0, 1.0, 1.0, 1.0, 1.0).finished(), out);
  const double x = out.displacement[0];
  EXPECT_GT(x, 0.0);
  EXPECT_EQ(out.displacement.tail<5>(), Vector6d::Zero().tail<5>());
  f.update((Vector6d() << std::nan(""), 0, 0, 0, 0, 0).finished(), out);
  EXPECT_TRUE(out.displacement.allFinite());
}

TEST(ImpedanceFilter, RefusesNonPhysicalParametersAtSetUp) {
  EXPECT_THROW(ImpedanceFilter(one_axis(0.0, 1.0, 1.0), kDt), std::invalid_argument);
  EXPECT_THROW(ImpedanceFilter(one_axis(1.0, -1.0, 1.0), kDt), std::invalid_argument);
  EXPECT_THROW(ImpedanceFilter(one_axis(1.0, 1.0, std::nan("")), kDt), std::invalid_argument);
}

// Issue 18's live set: M = 1e-300 with K = 1e10 overflows −K/M, and e^{AΔt} is NaN. Main's code
// took it (X_f NaN on the next tick); it is refused naming impedance.mass.
TEST(ImpedanceFilter, RefusesParametersWithoutAFiniteStep) {
  try {
    (void)impedance_steps(one_axis(1e-300, 1000.0, 1e10), kDt);
    ADD_FAILURE() << "M = 1e-300, K = 1e10 accepted";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.parameter(), "impedance.mass");
    EXPECT_NE(std::string(e.what()).find("cannot be discretised"), std::string::npos) << e.what();
  }
}

// Seeded M, D, K over double's whole range (log-uniform, D and K also 0): either refused at
// set-up naming impedance.mass, or X_f and its speed stay finite and within the bound under any
// force, tick after tick. Main's code let most extreme ratios through to a NaN X_f.
TEST(ImpedanceFilter, EveryAcceptedStepKeepsXfFinite) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0);
  std::uniform_real_distribution<double> force(-50.0, 50.0);
  std::bernoulli_distribution zero(0.1);
  const auto draw = [&](bool may_be_zero) {
    return may_be_zero && zero(rng) ? 0.0 : std::pow(10.0, exponent(rng));
  };
  int refused = 0;
  int accepted = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double m = draw(false);
    const double d = draw(true);
    const double k = draw(true);
    ImpedanceParams p = one_axis(m, d, k);
    std::array<ImpedanceStep, 6> steps{};
    try {
      steps = impedance_steps(p, kDt);
    } catch (const ParameterError& e) {
      EXPECT_EQ(e.parameter(), "impedance.mass") << m << " " << d << " " << k;
      ++refused;
      continue;
    }
    ++accepted;
    ImpedanceFilter f(one_axis(1.0, 1.0, 1.0), kDt);
    f.retune(p, steps);
    ImpedanceOutput out;
    for (int n = 0; n < 200; ++n) {
      f.update((Vector6d() << force(rng), 0, 0, 0, 0, 0).finished(), out);
      ASSERT_TRUE(out.displacement.allFinite() && out.velocity.allFinite())
          << "M " << m << " D " << d << " K " << k << " tick " << n;
      ASSERT_LE(std::abs(out.displacement[0]), p.max_displacement_m);
    }
  }
  RecordProperty("refused", refused);
  RecordProperty("accepted", accepted);
  EXPECT_GT(accepted, 0);
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace teleop::core
