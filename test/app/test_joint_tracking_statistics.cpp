// The joint-space run's scores against a synthetic error of known shape: peak-to-peak, mean
// squared error, and the recovery after a change.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <teleop/app/report/joint_tracking_statistics.hpp>

namespace teleop::app {
namespace {

constexpr double kDt = 0.001;  // [s]
constexpr double kTol = 1e-6;  // [rad] sampling of a 1 Hz sine at 1 kHz: the peak within 2e-5·A

double sine(double t, double amplitude) {
  return amplitude * std::sin(2.0 * std::numbers::pi * t);
}

TEST(JointTrackingStatistics, ScoresThePeakToPeakAndTheMeanSquaredErrorAfterSettling) {
  JointTrackingParams p;
  p.settle_s = 2.0;
  JointTrackingStatistics s(p);
  for (int n = 0; n < 12000; ++n) {
    const double t = 5.0 + n * kDt;  // following began at 5 s
    // Before settling a large error that must not count; after it e = 0.05·sin(2πt).
    const double e = t < 7.0 ? 1.0 : sine(t, 0.05);
    s.add(t, 0.3, 0.3 + e);
  }
  const JointTrackingSummary r = s.compute();
  EXPECT_EQ(r.joint, 1);
  EXPECT_EQ(r.samples, 10000U);
  EXPECT_NEAR(r.p2p_error_rad, 0.1, kTol);
  EXPECT_NEAR(r.mse_rad2, 0.05 * 0.05 / 2.0, 1e-9);  // A²/2 over whole periods
  EXPECT_NEAR(r.max_abs_error_rad, 0.05, kTol);
  EXPECT_FALSE(r.changed);
}

TEST(JointTrackingStatistics, RecoveryIsWhenTheTailIsBackWithinTolerance) {
  JointTrackingParams p;
  p.settle_s = 0.0;
  p.change_s = 10.0;
  p.recovery_min_tail_s = 5.0;
  JointTrackingStatistics s(p);
  // 0.05 before the change, 0.09 for 3 s after it, then 0.055 (+10 %): back after 3 s.
  for (int n = 0; n < 25000; ++n) {
    const double t = n * kDt;
    const double a = t < 10.0 ? 0.05 : (t < 13.0 ? 0.09 : 0.055);
    s.add(t, 0.0, sine(t, a));
  }
  const JointTrackingSummary r = s.compute();
  ASSERT_TRUE(r.changed);
  EXPECT_NEAR(r.p2p_before_rad, 0.1, kTol);
  EXPECT_NEAR(r.p2p_after_rad, 0.11, kTol);  // from 5 s after the change
  // The last sample of the 0.09 stretch above the tolerance sits just before 13 s.
  EXPECT_NEAR(r.recovery_s, 3.0, 0.3);
  EXPECT_GT(r.recovery_s, 2.5);
}

TEST(JointTrackingStatistics, NeverBackIsNaNNotTheLastFewSamples) {
  JointTrackingParams p;
  p.settle_s = 0.0;
  p.change_s = 10.0;
  JointTrackingStatistics s(p);
  for (int n = 0; n < 25000; ++n) {
    const double t = n * kDt;
    s.add(t, 0.0, sine(t, t < 10.0 ? 0.05 : 0.08));  // +60 % for good
  }
  const JointTrackingSummary r = s.compute();
  EXPECT_TRUE(std::isnan(r.recovery_s));
  EXPECT_NEAR(r.p2p_after_rad, 0.16, kTol);
}

TEST(JointTrackingStatistics, NothingScoredIsNaN) {
  const JointTrackingStatistics s(JointTrackingParams{});
  const JointTrackingSummary r = s.compute();
  EXPECT_EQ(r.samples, 0U);
  EXPECT_TRUE(std::isnan(r.p2p_error_rad));
  EXPECT_TRUE(std::isnan(r.mse_rad2));
}

}  // namespace
}  // namespace teleop::app
