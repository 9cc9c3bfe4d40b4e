// The cable-conduit paper's single-joint test (Sec. 3, Fig. 6–7, Table 1) on the plant's joint
// model: the adaptive law against no compensation, and after a change of the sheath's bend.

#include <cstdio>

#include <gtest/gtest.h>

#include <teleop/hw/sim/single_joint_bench.hpp>

namespace teleop::testing {

using hw::sim::conduit_bench;
using hw::sim::JointLoopParams;
using hw::sim::JointLoopResult;
using hw::sim::run_joint_loop;

namespace {

// The paper: 0.2669 rad peak-to-peak error without compensation, 0.0874 rad with the law (3×),
// 0.0974 rad after a configuration change. Goals: at least 3× lower with the law; after the
// change the error back within 20 % of its earlier value within 5 s.
constexpr double kReductionGoal = 3.0;
constexpr double kRecoveryTolerance = 0.20;
constexpr double kRecovery_s = 5.0;
// The mixed master motion repeats every 20 s: score whole periods.
constexpr double kPeriod_s = 20.0;
constexpr double kSettle_s = 10.0;

TEST(AdaptiveJointLoop, TheLawCutsThePeakToPeakErrorAtLeastThreefold) {
  JointLoopParams p = conduit_bench();
  p.duration_s = kSettle_s + kPeriod_s;
  const JointLoopResult with = run_joint_loop(p);
  p.adaptive = false;
  const JointLoopResult without = run_joint_loop(p);
  ASSERT_TRUE(with.finite);
  const double p2p_without = without.p2p_rad(kSettle_s, kSettle_s + kPeriod_s);
  const double p2p_with = with.p2p_rad(kSettle_s, kSettle_s + kPeriod_s);
  std::printf("p2p error without %.4f rad, with the law %.4f rad (%.1fx lower); chi %.3f, D %.3f\n",
              p2p_without, p2p_with, p2p_without / p2p_with, with.chi.back(),
              with.d_hat_rad.back());
  EXPECT_GT(p2p_without, 0.2);  // the bench's backlash shows, as on the paper's (0.27 rad)
  EXPECT_GE(p2p_without / p2p_with, kReductionGoal) << p2p_without << " " << p2p_with;
  // The estimates learnt something and stayed inside their bounds.
  EXPECT_GT(with.chi.back(), 1.0);  // toward 1/c = 1.11
  EXPECT_GT(with.d_hat_rad.back(), 0.0);
}

TEST(AdaptiveJointLoop, AfterABendChangeTheErrorRecoversWithinFiveSeconds) {
  JointLoopParams p = conduit_bench();
  constexpr double kChange_s = kSettle_s + kPeriod_s;
  p.change_time_s = kChange_s;
  p.bend_after_rad = 3.9;  // 43° more bend: the backlash grows by a fifth
  p.duration_s = kChange_s + kRecovery_s + kPeriod_s;
  const JointLoopResult with = run_joint_loop(p);
  ASSERT_TRUE(with.finite);
  const double before = with.p2p_rad(kSettle_s, kChange_s);
  const double after = with.p2p_rad(kChange_s + kRecovery_s, p.duration_s);
  EXPECT_LE(after, (1.0 + kRecoveryTolerance) * before) << before << " " << after;
  p.adaptive = false;
  const JointLoopResult without = run_joint_loop(p);
  std::printf(
      "with the law: p2p %.4f rad before the change, %.4f rad from 5 s after (%+.0f %%); "
      "without: %.4f → %.4f rad\n",
      before, after, 100.0 * (after / before - 1.0), without.p2p_rad(kSettle_s, kChange_s),
      without.p2p_rad(kChange_s + kRecovery_s, p.duration_s));
  // The change is real: uncompensated, the error grows with the wider backlash.
  EXPECT_GT(without.p2p_rad(kChange_s + kRecovery_s, p.duration_s),
            without.p2p_rad(kSettle_s, kChange_s));
}

}  // namespace
}  // namespace teleop::testing
