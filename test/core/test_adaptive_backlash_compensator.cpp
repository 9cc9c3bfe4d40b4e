// The sampled adaptive backlash law (cable-conduit paper, Eq. 1–6, as made stable at 1 kHz):
// one update against the equations, the projections, invalid input, a Lyapunov-like decrease on
// a simple lagged plant, and seeded random inputs.

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/adaptive_backlash_compensator.hpp>

namespace teleop::core {
namespace {

constexpr double kTol = 1e-12;
constexpr double kDt = 0.001;  // [s] 1 kHz

TEST(AdaptiveBacklash, DefaultsAreThePapersGains) {
  const AdaptiveBacklashParams p;
  EXPECT_EQ(p.k, 15.0);
  EXPECT_EQ(p.alpha, 5.0);
  EXPECT_EQ(p.delta1, 10.0);
  EXPECT_EQ(p.delta2, 10.0);
  EXPECT_EQ(p.chi_initial, 1.0);
  EXPECT_EQ(p.disturbance_initial_rad, 0.0);
}

TEST(AdaptiveBacklash, OneUpdateFollowsTheEquations) {
  AdaptiveBacklashCompensator law;
  AdaptiveBacklashOutput out;
  ASSERT_EQ(law.update({.reference_rad = 0.1, .output_rad = 0.05, .dt_s = kDt}, out),
            AdaptiveBacklashResult::kOk);
  // e = −0.05, ∫e = −5e-5, ω = e + 5·∫e; D̂(0) = 0 so ū = y_r − 15·ω; u = χ̂(0)·ū.
  const double omega = -0.05 + 5.0 * -5e-5;
  const double u_bar = 0.1 - 15.0 * omega;
  EXPECT_NEAR(out.error_rad, -0.05, kTol);
  EXPECT_NEAR(out.omega_rad, omega, kTol);
  EXPECT_NEAR(out.command_rad, u_bar, kTol);
  // χ̂ ← χ̂ − δ1·y_r·ω·dt, D̂ ← D̂ + δ2·|ω|·dt (after the command).
  const double chi = 1.0 - 10.0 * 0.1 * omega * kDt;
  const double d_hat = 10.0 * std::abs(omega) * kDt;
  EXPECT_NEAR(out.chi, chi, kTol);
  EXPECT_NEAR(out.disturbance_rad, d_hat, kTol);

  // The second update uses both estimates and the smoothed switch ω/(|ω| + ε).
  ASSERT_EQ(law.update({.reference_rad = 0.1, .output_rad = 0.06, .dt_s = kDt}, out),
            AdaptiveBacklashResult::kOk);
  const double omega2 = -0.04 + 5.0 * (-5e-5 - 4e-5);
  const double sw = omega2 / (std::abs(omega2) + 0.05);
  EXPECT_NEAR(out.command_rad, chi * (0.1 - 15.0 * omega2 - sw * d_hat), kTol);
}

TEST(AdaptiveBacklash, EstimatesStayInsideTheirBounds) {
  AdaptiveBacklashParams p;
  p.chi_min = 0.5;
  p.chi_max = 2.0;
  p.disturbance_max_rad = 0.1;
  AdaptiveBacklashCompensator law(p);
  AdaptiveBacklashOutput out;
  // A large persistent error: both estimates run to a bound and stay exactly on it.
  for (int i = 0; i < 20000; ++i) law.update({.reference_rad = 1.0, .output_rad = 0.0}, out);
  EXPECT_EQ(law.chi(), 2.0);
  EXPECT_EQ(law.disturbance_rad(), 0.1);
  for (int i = 0; i < 20000; ++i) law.update({.reference_rad = 1.0, .output_rad = 3.0}, out);
  EXPECT_EQ(law.chi(), 0.5);
  EXPECT_EQ(law.disturbance_rad(), 0.1);  // D̂ only grows (Eq. 6), up to Dmax
  law.reset();
  EXPECT_EQ(law.chi(), 1.0);
  EXPECT_EQ(law.disturbance_rad(), 0.0);
  EXPECT_EQ(law.error_integral_rad_s(), 0.0);
}

TEST(AdaptiveBacklash, InvalidInputPassesTheReferenceAndLearnsNothing) {
  AdaptiveBacklashCompensator law;
  AdaptiveBacklashOutput out;
  law.update({.reference_rad = 0.2, .output_rad = 0.1}, out);
  const double chi = law.chi();
  const double integral = law.error_integral_rad_s();
  EXPECT_EQ(law.update({.reference_rad = 0.2, .output_rad = std::nan("")}, out),
            AdaptiveBacklashResult::kInvalidInput);
  EXPECT_EQ(out.command_rad, 0.2);
  EXPECT_EQ(law.update({.reference_rad = 0.2, .output_rad = 0.1, .dt_s = 0.0}, out),
            AdaptiveBacklashResult::kInvalidInput);
  EXPECT_EQ(law.update({.reference_rad = INFINITY, .output_rad = 0.1}, out),
            AdaptiveBacklashResult::kInvalidInput);
  EXPECT_EQ(out.command_rad, 0.0);  // nothing finite to pass on
  EXPECT_EQ(
      law.update(
          {.reference_rad = 0.2, .output_rad = 0.1, .command_min_rad = 0.3, .command_max_rad = 0.1},
          out),
      AdaptiveBacklashResult::kInvalidInput);
  EXPECT_FALSE(out.saturated);
  EXPECT_EQ(law.chi(), chi);
  EXPECT_EQ(law.error_integral_rad_s(), integral);
}

TEST(AdaptiveBacklash, GainLimitOfTheSampledLag) {
  // (1 + a)/(1 − a) with a = e^(−dt/τ) = coth(dt/2τ): 20.008 for τ = 10 ms at 1 kHz.
  EXPECT_NEAR(AdaptiveBacklashCompensator::stable_gain_limit(0.01, kDt), 1.0 / std::tanh(0.05),
              1e-9);
  EXPECT_EQ(AdaptiveBacklashCompensator::stable_gain_limit(0.0, kDt), 1.0);
  const AdaptiveBacklashCompensator law;
  EXPECT_NEAR(law.peak_loop_gain(), 2.0 * (15.0 + 0.1 / 0.05), kTol);
}

// A simple plant the law is meant for, sampled: y follows c·u + D through a 20 ms lag.
struct LaggedPlant {
  double c{0.8};
  double d{0.03};
  double a{std::exp(-kDt / 0.02)};
  double y{0.0};
  void step(double u) { y = a * y + (1.0 - a) * (c * u + d); }
};

TEST(AdaptiveBacklash, LyapunovFunctionDecreasesOnASimpleLaggedPlant) {
  const AdaptiveBacklashParams p;
  AdaptiveBacklashCompensator law(p);
  LaggedPlant plant;
  // V = ω²/2 + D̃²/(2µ) + c·χ̃²/(2δ), δ1 = αδ, δ2 = αµ; D̃ against the bound |D|, χ̃ against 1/c.
  const double delta = p.delta1 / p.alpha;
  const double mu = p.delta2 / p.alpha;
  auto lyapunov = [&](double omega) {
    const double d_tilde = plant.d - law.disturbance_rad();
    const double chi_tilde = 1.0 / plant.c - law.chi();
    return 0.5 * omega * omega + d_tilde * d_tilde / (2.0 * mu) +
           plant.c * chi_tilde * chi_tilde / (2.0 * delta);
  };
  constexpr double kReference = 0.3;  // [rad], a step from rest
  AdaptiveBacklashOutput out;
  law.update({.reference_rad = kReference, .output_rad = plant.y}, out);
  const double v0 = lyapunov(out.omega_rad);
  double v_second = 0.0;
  for (int i = 1; i < 6000; ++i) {
    plant.step(out.command_rad);
    law.update({.reference_rad = kReference, .output_rad = plant.y}, out);
    if (i == 1000) v_second = lyapunov(out.omega_rad);
  }
  const double v_end = lyapunov(out.omega_rad);
  EXPECT_LT(v_second, 0.5 * v0);
  EXPECT_LE(v_end, v_second);
  EXPECT_LT(std::abs(out.error_rad), 1e-3);  // the output settles on the reference
}

// A step the command can only slew toward (at most kSlew a tick, as the controller's guards
// allow): clamped outside the law, as before, the error the slewing leaves is stored in ∫e and in
// the estimates and comes back as an overshoot; given the bounds, the law holds ∫e and the
// estimates while clamped and the output settles without one.
struct SlewRun {
  double overshoot_rad{0.0};       // the largest y − y_r past the reference after the step
  double max_integral_rad_s{0.0};  // the largest |∫e| on the way
  double final_error_rad{0.0};
  double chi{0.0};
  double d_hat{0.0};
  int saturated_ticks{0};
};

SlewRun slew_step(bool bounds_to_law) {
  constexpr double kSlew = 0.0028;    // [rad/tick] 0.9 × the URDF's 3.14 rad/s at 1 kHz
  constexpr double kReference = 0.3;  // [rad] a step: some 107 ticks of slewing
  AdaptiveBacklashCompensator law;
  LaggedPlant plant;
  plant.d = 0.0;
  SlewRun run;
  double last = 0.0;
  AdaptiveBacklashOutput out;
  for (int i = 0; i < 5000; ++i) {
    AdaptiveBacklashInput in{.reference_rad = kReference, .output_rad = plant.y};
    if (bounds_to_law) {
      in.command_min_rad = last - kSlew;
      in.command_max_rad = last + kSlew;
    }
    law.update(in, out);
    const double u = std::clamp(out.command_rad, last - kSlew, last + kSlew);
    if (u != out.command_rad || out.saturated) ++run.saturated_ticks;
    last = u;
    plant.step(u);
    run.overshoot_rad = std::max(run.overshoot_rad, plant.y - kReference);
    run.max_integral_rad_s = std::max(run.max_integral_rad_s, std::abs(law.error_integral_rad_s()));
  }
  run.final_error_rad = plant.y - kReference;
  run.chi = law.chi();
  run.d_hat = law.disturbance_rad();
  return run;
}

TEST(AdaptiveBacklash, ASaturatedCommandDoesNotWindUpTheIntegralOrTheEstimates) {
  constexpr double kOvershootTol = 0.01;  // [rad] against the 0.3 rad step (3 %)
  constexpr double kSettledTol = 1e-4;    // [rad]
  const SlewRun wound = slew_step(false);
  const SlewRun held = slew_step(true);
  ASSERT_GT(held.saturated_ticks, 100);  // it was saturated for the slew's hundred-odd ticks
  // Clamped outside the law, the integral runs on through the slew and overshoots (0.117 rad).
  EXPECT_GT(wound.overshoot_rad, 5.0 * kOvershootTol) << wound.max_integral_rad_s;
  EXPECT_LT(held.overshoot_rad, kOvershootTol);
  EXPECT_LT(held.max_integral_rad_s, 0.5 * wound.max_integral_rad_s);
  EXPECT_NEAR(held.final_error_rad, 0.0, kSettledTol);
  EXPECT_GE(held.chi, 0.5);
  EXPECT_LE(held.chi, 2.0);
  EXPECT_GE(held.d_hat, 0.0);
  EXPECT_LE(held.d_hat, 0.1);
}

TEST(AdaptiveBacklash, RandomParametersAndInputsGiveFiniteBoundedOutputs) {
  std::mt19937_64 rng(2014);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    AdaptiveBacklashParams p;
    p.k = 30.0 * unit(rng);
    p.alpha = 10.0 * unit(rng);
    p.delta1 = 20.0 * unit(rng);
    p.delta2 = 20.0 * unit(rng);
    p.switching_width_rad = 1e-4 + 0.2 * unit(rng);
    p.disturbance_max_rad = 0.3 * unit(rng);
    AdaptiveBacklashCompensator law(p);
    AdaptiveBacklashOutput out;
    for (int i = 0; i < 500; ++i) {
      AdaptiveBacklashInput in{.reference_rad = 4.0 * (unit(rng) - 0.5),
                               .output_rad = 4.0 * (unit(rng) - 0.5),
                               .dt_s = kDt * (0.5 + unit(rng))};
      if (i % 2 == 0) {  // every other tick, bounds somewhere around the reference
        in.command_min_rad = in.reference_rad - unit(rng);
        in.command_max_rad = in.command_min_rad + unit(rng);
      }
      ASSERT_EQ(law.update(in, out), AdaptiveBacklashResult::kOk);
      ASSERT_TRUE(std::isfinite(out.command_rad)) << trial << " " << i;
      ASSERT_GE(out.command_rad, in.command_min_rad);
      ASSERT_LE(out.command_rad, in.command_max_rad);
      ASSERT_TRUE(std::isfinite(law.error_integral_rad_s()));
      ASSERT_GE(out.chi, p.chi_min);
      ASSERT_LE(out.chi, p.chi_max);
      ASSERT_GE(out.disturbance_rad, 0.0);
      ASSERT_LE(out.disturbance_rad, p.disturbance_max_rad);
    }
  }
}

}  // namespace
}  // namespace teleop::core
