#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/safety_monitor.hpp>

namespace teleop::core {
namespace {

constexpr std::optional<Fault> kAllowed;  // no fault: the goal may go

constexpr double kDt = 0.001;  // [s]

// Feeds a·g^(t)·sin(2π·f·t) until the detector fires; the tick it fired at, or −1.
int first_detection(OscillationDetector& d, double amplitude, double growth_per_s, double hz,
                    double seconds, double noise = 0.0, std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise > 0.0 ? noise : 1.0);
  const int ticks = static_cast<int>(seconds / kDt);
  for (int k = 0; k < ticks; ++k) {
    const double t = k * kDt;
    const double x =
        amplitude * std::pow(growth_per_s, t) * std::sin(2.0 * std::numbers::pi * hz * t) +
        (noise > 0.0 ? noise * n(rng) : 0.0);
    if (d.update(x)) return k;
  }
  return -1;
}

OscillationParams detector() {
  OscillationParams p;
  p.min_swing = 1e-4;
  p.max_half_period_s = 0.5;
  p.growth_ratio = 0.9;
  p.half_cycles = 6;
  return p;
}

TEST(OscillationDetector, FiresOnAGrowingFastOscillationAfterItsHalfCycles) {
  OscillationDetector d(detector(), kDt);
  // 4 Hz (half period 125 ms), from 0.2 mm, growing 3× a second.
  const int k = first_detection(d, 2e-4, 3.0, 4.0, 10.0);
  ASSERT_GE(k, 0);
  // Extremes at 62.5 ms and every 125 ms after; the first half cycle (from the start value)
  // counts, so the sixth ends at 62.5 + 5·125 ms, confirmed once the signal has come min_swing
  // back from it (about 30 ms at that amplitude).
  EXPECT_GT(k * kDt, 0.0625 + 5 * 0.125);
  EXPECT_LT(k * kDt, 0.0625 + 5 * 0.125 + 0.04);
}

TEST(OscillationDetector, FiresOnASustainedOneAndNotOnADecayingOne) {
  OscillationDetector sustained(detector(), kDt);
  EXPECT_GE(first_detection(sustained, 1e-3, 1.0, 3.0, 10.0), 0);
  OscillationDetector decaying(detector(), kDt);
  // Halving every 0.2 s: each half cycle (~0.167 s) is about 0.56 of the last, below 0.9.
  EXPECT_EQ(first_detection(decaying, 1e-3, 1.0 / 32.0, 3.0, 10.0), -1);
}

TEST(OscillationDetector, IgnoresTheSlowTrackingMotionAndNoise) {
  OscillationDetector slow(detector(), kDt);
  // The tracking sine: 5 mm at 0.5 rad/s, half period 2π s, however large.
  EXPECT_EQ(first_detection(slow, 5e-3, 1.0, 0.5 / (2.0 * std::numbers::pi), 60.0), -1);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    OscillationDetector quiet(detector(), kDt);
    // White noise a fifth of the hysteresis: its wiggles never make a counted half cycle.
    EXPECT_EQ(first_detection(quiet, 0.0, 1.0, 1.0, 20.0, 2e-5, seed), -1) << seed;
  }
}

TEST(OscillationDetector, DefaultsCoverTheSlowestLoopInstabilityButNotTheTrackingSines) {
  // The slowest crossover of the too-compliant loop (2.5 rad/s: half period 1.26 s), from 0.2 mm
  // growing 1.5× a second, is caught with the shipped defaults ...
  OscillationDetector unstable(OscillationParams{}, kDt);
  EXPECT_GE(first_detection(unstable, 2e-4, 1.5, 2.5 / (2.0 * std::numbers::pi), 30.0), 0);
  // ... and neither of the papers' tracking sines (0.5 and 0.25 rad/s, 5 mm) ever is.
  for (const double omega : {0.5, 0.25}) {
    OscillationDetector tracking(OscillationParams{}, kDt);
    EXPECT_EQ(first_detection(tracking, 5e-3, 1.0, omega / (2.0 * std::numbers::pi), 120.0), -1)
        << omega;
  }
}

std::array<JointLimits, kJointCount> limits() {
  std::array<JointLimits, kJointCount> l{};
  for (auto& j : l) j = JointLimits{-1.0, 1.0, 3.14, 1.0};
  return l;
}

TEST(SafetyMonitor, ForceLimitNeedsItsTicksInARow) {
  SafetyParams p;
  p.force_limit_N = 10.0;
  p.force_limit_ticks = 5;
  p.oscillation_enabled = false;
  SafetyMonitor s(p, limits(), kDt);
  const Eigen::Vector3d over(0.0, 0.0, 10.5);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(s.check_wrench(over, over, Eigen::Vector3d::Zero()), kAllowed);
  EXPECT_EQ(
      s.check_wrench(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
      kAllowed);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(s.check_wrench(over, over, Eigen::Vector3d::Zero()), kAllowed);
  EXPECT_EQ(s.check_wrench(over, over, Eigen::Vector3d::Zero()), Fault::kForceLimit);
  // A force that cannot be read counts as over the limit.
  s.reset(JointVector::Zero());
  const Eigen::Vector3d nan(std::nan(""), 0.0, 0.0);
  for (int k = 0; k < 4; ++k)
    EXPECT_EQ(s.check_wrench(nan, nan, Eigen::Vector3d::Zero()), kAllowed);
  EXPECT_EQ(s.check_wrench(nan, nan, Eigen::Vector3d::Zero()), Fault::kForceLimit);
}

// The limit acts on the unfiltered force alone: a filtered force held at zero (a deadband, a
// low corner) does not hide a contact, and a filtered force over the limit is not the limit's.
TEST(SafetyMonitor, ForceLimitActsOnTheUnfilteredForce) {
  SafetyParams p;
  p.force_limit_N = 10.0;
  p.force_limit_ticks = 3;
  SafetyMonitor s(p, limits(), kDt);
  const Eigen::Vector3d over(0.0, 10.5, 0.0);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  for (int k = 0; k < 100; ++k) ASSERT_EQ(s.check_wrench(zero, over, zero), kAllowed);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(s.check_wrench(over, zero, zero), kAllowed);
  EXPECT_EQ(s.check_wrench(over, zero, zero), Fault::kForceLimit);
}

TEST(SafetyMonitor, AGrowingForceOscillationFaultsBeforeTheForceLimit) {
  SafetyParams p;
  p.force_limit_N = 15.0;
  SafetyMonitor s(p, limits(), kDt);
  std::optional<Fault> cause;
  double force_at_fault = 0.0;
  for (int k = 0; k < 20000 && !cause; ++k) {
    const double t = k * kDt;
    // 0.5 N at 3 Hz doubling every second: it would pass 15 N after about 5 s.
    force_at_fault = 0.5 * std::pow(2.0, t) * std::sin(2.0 * std::numbers::pi * 3.0 * t);
    const Eigen::Vector3d f(0.0, 0.0, 2.0 + force_at_fault);
    cause = s.check_wrench(f, f, Eigen::Vector3d::Zero());
  }
  EXPECT_EQ(cause, Fault::kOscillation);
  EXPECT_LT(std::abs(force_at_fault) + 2.0, p.force_limit_N);
}

TEST(SafetyMonitor, WatchdogSeesOldOrMissingSamples) {
  SafetyParams p;
  p.master_timeout_s = 0.05;
  const SafetyMonitor s(p, limits(), kDt);
  EXPECT_FALSE(s.master_stale(1.0, 0.96, true));
  EXPECT_TRUE(s.master_stale(1.0, 0.94, true));
  EXPECT_TRUE(s.master_stale(1.0, 1.0, false));
  EXPECT_TRUE(s.master_stale(1.0, std::nan(""), true));
}

TEST(SafetyMonitor, ChecksEveryGoalForNaNRangeAndSpeed) {
  SafetyMonitor s(SafetyParams{}, limits(), kDt);
  s.reset(JointVector::Zero());
  JointVector q = JointVector::Constant(0.002);
  const JointVector gamma = JointVector::Constant(0.5);
  EXPECT_EQ(s.check_goal(q, gamma), kAllowed);
  JointVector fast = q;
  fast[3] += 0.0032;  // 3.2 rad/s against the 3.14 rad/s limit
  EXPECT_EQ(s.check_goal(fast, gamma), Fault::kJointVelocityLimit);
  fast[3] = q[3] + 0.0031;  // the reference stayed at q: within the limit from there
  EXPECT_EQ(s.check_goal(fast, gamma), kAllowed);
  JointVector out = JointVector::Constant(0.99);
  s.reset(out);
  out[2] = 1.0005;
  EXPECT_EQ(s.check_goal(out, gamma), Fault::kJointPositionLimit);
  JointVector nan = JointVector::Zero();
  nan[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(s.check_goal(nan, gamma), Fault::kInvalidGoal);
  JointVector bad_goal = gamma;
  bad_goal[5] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(s.check_goal(JointVector::Constant(0.99), bad_goal), Fault::kInvalidGoal);
}

TEST(SafetyMonitor, NamesEveryCauseAsTheFaultList) {
  EXPECT_STREQ(to_string(Fault::kOscillation), "oscillation");
  EXPECT_STREQ(to_string(Fault::kForceLimit), "force_limit");
  EXPECT_STREQ(to_string(Fault::kJointVelocityLimit), "joint_velocity_limit");
}

}  // namespace
}  // namespace teleop::core
