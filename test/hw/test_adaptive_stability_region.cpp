// core::adaptive_stability() against the bench it was fitted to (the single-joint loop that
// tools/adaptive-sweep runs): at seeded random motors (acceleration 80 … 5000 rad/s², lag
// 5 … 40 ms, Dmax/ε 0 … 5, the paper's 30 rad/s), a gain well inside the region settles (the
// law's error at least 2× below none) and one well outside rings (2× or less: the limit cycle the
// sweep's table marks, or worse) wherever the acceleration sets the bound. And on the DYNAMIXEL's
// own limits (4.8 rad/s, 80 rad/s²): the paper's k = 15 rings, the shipped k = 2 settles.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/adaptive_stability.hpp>
#include <teleop/hw/sim/single_joint_bench.hpp>

namespace teleop::testing {

using hw::sim::conduit_bench;
using hw::sim::JointLoopParams;
using hw::sim::JointLoopResult;
using hw::sim::run_joint_loop;

namespace {

constexpr double kScoreFrom_s = 10.0;
constexpr double kScoreTo_s = 30.0;
constexpr double kWidth_rad = 0.05;  // ε, as the sweep

// The sweep's figure: p2p error without the law over p2p with it.
double reduction(JointLoopParams p, double k, double slope) {
  p.duration_s = kScoreTo_s;
  JointLoopParams off = p;
  off.adaptive = false;
  p.law.k = k;
  p.law.switching_width_rad = kWidth_rad;
  p.law.disturbance_max_rad = slope * kWidth_rad;
  const JointLoopResult on = run_joint_loop(p);
  if (!on.finite) return 0.0;
  return run_joint_loop(off).p2p_rad(kScoreFrom_s, kScoreTo_s) /
         on.p2p_rad(kScoreFrom_s, kScoreTo_s);
}

core::AdaptiveStabilityVerdict verdict(const JointLoopParams& p, double k, double slope) {
  return core::adaptive_stability({.k = k,
                                   .disturbance_max_rad = slope * kWidth_rad,
                                   .switching_width_rad = kWidth_rad,
                                   .motor_time_constant_s = p.servo.time_constant_s,
                                   .motor_max_acceleration_rad_s2 = p.servo.max_acceleration_rad_s2,
                                   .ratio = p.ratio});
}

TEST(AdaptiveStabilityRegion, MatchesTheSweepAtSeededMotors) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> log_a(std::log(80.0), std::log(5000.0));
  std::uniform_real_distribution<double> log_lag(std::log(0.005), std::log(0.04));
  std::uniform_int_distribution<int> slope_pick(0, 2);
  constexpr double kSlopes[] = {0.0, 2.0, 5.0};
  int inside = 0;
  int outside = 0;
  for (int n = 0; n < 10; ++n) {
    JointLoopParams p = conduit_bench();
    p.servo.max_acceleration_rad_s2 = std::exp(log_a(rng));
    p.servo.time_constant_s = std::exp(log_lag(rng));
    const double slope = kSlopes[slope_pick(rng)];
    const double bound = verdict(p, 0.0, 0.0).gain_bound;
    SCOPED_TRACE(::testing::Message() << "a = " << p.servo.max_acceleration_rad_s2
                                      << " rad/s², lag = " << p.servo.time_constant_s
                                      << " s, Dmax/eps = " << slope << ", bound " << bound);
    // Well inside: k + Dmax/ε at 60 % of the bound, but k at least 2 (a weaker law reduces less
    // than 2× without ringing, which is not what is tested here).
    const double k_in = std::max(2.0, 0.6 * bound - slope);
    if (verdict(p, k_in, slope).settles) {
      EXPECT_GT(reduction(p, k_in, slope), 2.0) << "k = " << k_in;
      ++inside;
    }
    // Well outside: 1.6 × the bound, where the acceleration sets it. At the cap the region is
    // conservative (past 3000 rad/s² larger gains settle than the cap allows): not tested.
    if (bound >= core::kStabilityGainCap) continue;
    const double k_out = 1.6 * bound - slope;
    ASSERT_FALSE(verdict(p, k_out, slope).settles);
    EXPECT_LE(reduction(p, k_out, slope), 2.0) << "k = " << k_out;
    ++outside;
  }
  EXPECT_GE(inside, 5);  // the seeds reach both sides
  EXPECT_GE(outside, 5);
}

TEST(AdaptiveStabilityRegion, OnTheDynamixelsLimitsThePapersGainRingsAndTheDefaultSettles) {
  JointLoopParams p = conduit_bench();
  p.servo.time_constant_s = 0.01;
  p.servo.max_velocity_rad_s = 4.8;
  p.servo.max_acceleration_rad_s2 = 80.0;
  EXPECT_FALSE(verdict(p, 15.0, 2.0).settles);
  EXPECT_LT(reduction(p, 15.0, 2.0), 1.0);  // worse than no law at all
  EXPECT_TRUE(verdict(p, 2.0, 2.0).settles);
  EXPECT_GT(reduction(p, 2.0, 2.0), 2.0);
}

}  // namespace
}  // namespace teleop::testing
