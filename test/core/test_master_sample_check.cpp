#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/master_sample_check.hpp>

namespace teleop::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRotationTol = 1e-12;  // a normalised quaternion's matrix: rounding only
constexpr unsigned kSeed = 20261214;

MasterCheckParams params() {
  MasterCheckParams p;
  p.max_age_s = 0.05;
  p.tick_s = 0.001;
  p.max_translation_step_m = 0.002;  // 2 m/s
  p.max_rotation_step_rad = 0.02;    // 20 rad/s
  return p;
}

RawMasterSample raw_at(double t, double x = 0.0) {
  RawMasterSample r;
  r.stamp_s = t;
  r.position_m = {x, 0.0, 0.0};
  return r;
}

bool rotation_is_proper(const Eigen::Matrix3d& r) {
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < kRotationTol &&
         std::abs(r.determinant() - 1.0) < kRotationTol;
}

TEST(MasterSampleCheck, EveryReasonIsReachableAndCountedOnce) {
  MasterSampleCheck check(params());
  MasterSample out;
  ASSERT_EQ(check.update(raw_at(1.0), 1.0, out), MasterReject::kNone);

  RawMasterSample nan = raw_at(1.01);
  nan.quaternion_xyzw[2] = kNaN;
  EXPECT_EQ(check.update(nan, 1.01, out), MasterReject::kNonFinite);
  EXPECT_EQ(check.update(raw_at(1.01), kNaN, out), MasterReject::kNonFinite);
  RawMasterSample long_q = raw_at(1.01);
  long_q.quaternion_xyzw = {0.0, 0.0, 0.0, 1.0 + 2.0 * kUnitQuaternionTolerance};
  EXPECT_EQ(check.update(long_q, 1.01, out), MasterReject::kNonUnitQuaternion);
  EXPECT_EQ(check.update(raw_at(1.01), 1.01 + 0.051, out), MasterReject::kStale);
  EXPECT_EQ(check.update(raw_at(1.1), 1.01, out), MasterReject::kFuture);
  EXPECT_EQ(check.update(raw_at(1.0), 1.01, out), MasterReject::kOutOfOrder);  // duplicate
  EXPECT_EQ(check.update(raw_at(0.99), 1.01, out), MasterReject::kOutOfOrder);
  // 10 ms since the last accepted one allow 10 ticks · 2 mm = 20 mm.
  EXPECT_EQ(check.update(raw_at(1.01, 0.021), 1.01, out), MasterReject::kJump);

  const MasterCheckCounts& c = check.counts();
  EXPECT_EQ(c.accepted, 1U);
  EXPECT_EQ(c.rejected[static_cast<std::size_t>(MasterReject::kNonFinite)], 2U);
  EXPECT_EQ(c.rejected[static_cast<std::size_t>(MasterReject::kNonUnitQuaternion)], 1U);
  EXPECT_EQ(c.rejected[static_cast<std::size_t>(MasterReject::kStale)], 1U);
  EXPECT_EQ(c.rejected[static_cast<std::size_t>(MasterReject::kFuture)], 1U);
  EXPECT_EQ(c.rejected[static_cast<std::size_t>(MasterReject::kOutOfOrder)], 2U);
  EXPECT_EQ(c.rejected[static_cast<std::size_t>(MasterReject::kJump)], 1U);
  EXPECT_EQ(c.rejected_total(), 8U);
  EXPECT_EQ(out.stamp_s, 1.0);  // no refused sample touched the output
}

TEST(MasterSampleCheck, AcceptedSampleCarriesTheNormalisedPoseAndButtons) {
  MasterSampleCheck check(params());
  RawMasterSample r = raw_at(2.0, 0.01);
  const double s = 1.0 + 0.5 * kUnitQuaternionTolerance;  // slightly long, still accepted
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  r.quaternion_xyzw = {s * q.x(), s * q.y(), s * q.z(), s * q.w()};
  r.clutch = true;
  r.buttons = 0x5;
  MasterSample out;
  ASSERT_EQ(check.update(r, 2.0, out), MasterReject::kNone);
  EXPECT_TRUE(out.valid);
  EXPECT_TRUE(out.clutch);
  EXPECT_EQ(out.buttons, 0x5U);
  EXPECT_FALSE(out.enabled);  // bit 1, the enable button, is not pressed in 0x5
  EXPECT_EQ(out.stamp_s, 2.0);
  EXPECT_EQ(out.pose.translation(), Eigen::Vector3d(0.01, 0.0, 0.0));
  EXPECT_TRUE(rotation_is_proper(out.pose.linear()));
  EXPECT_TRUE(out.pose.linear().isApprox(q.toRotationMatrix(), kRotationTol));
}

// MasterSample's default is enabled (a source without the button): a sample the check accepts
// says what the master's bit 1 says, either way, and a refused one changes nothing.
TEST(MasterSampleCheck, TheEnableBitBecomesTheSamplesEnable) {
  MasterSampleCheck check(params());
  MasterSample out;
  RawMasterSample r = raw_at(1.0, 0.0);
  r.buttons = kMasterButtonEnable;
  ASSERT_EQ(check.update(r, 1.0, out), MasterReject::kNone);
  EXPECT_TRUE(out.enabled);
  r = raw_at(1.1, 0.0);
  r.buttons = 0;
  ASSERT_EQ(check.update(r, 1.1, out), MasterReject::kNone);
  EXPECT_FALSE(out.enabled);
  r = raw_at(1.08, 0.0);  // out of order: refused, out untouched
  r.buttons = kMasterButtonEnable;
  ASSERT_EQ(check.update(r, 1.1, out), MasterReject::kOutOfOrder);
  EXPECT_FALSE(out.enabled);
}

TEST(MasterSampleCheck, TheJumpAllowanceGrowsWithTimeSoARealMoveIsTakenLater) {
  MasterSampleCheck check(params());
  MasterSample out;
  ASSERT_EQ(check.update(raw_at(0.0), 0.0, out), MasterReject::kNone);
  // 0.1 m away needs 50 ticks at 2 mm a tick: refused at 10, 20, 40 ms, taken at 50 ms.
  for (const double t : {0.010, 0.020, 0.040}) {
    EXPECT_EQ(check.update(raw_at(t, 0.1), t, out), MasterReject::kJump) << t;
  }
  EXPECT_EQ(check.update(raw_at(0.0505, 0.1), 0.0505, out), MasterReject::kNone);
  EXPECT_EQ(out.pose.translation().x(), 0.1);
}

TEST(MasterSampleCheck, ScalesAndTheSignOfTheQuaternionAreRespected) {
  MasterCheckParams p = params();
  p.scale_position = 0.1;  // the slave moves a tenth: the master may move 10× farther
  p.scale_rotation = 0.0;  // rotation not mapped: any rotation is no jump
  MasterSampleCheck check(p);
  MasterSample out;
  ASSERT_EQ(check.update(raw_at(0.0), 0.0, out), MasterReject::kNone);
  RawMasterSample r = raw_at(0.001, 0.019);
  r.quaternion_xyzw = {1.0, 0.0, 0.0, 0.0};  // π about x
  EXPECT_EQ(check.update(r, 0.001, out), MasterReject::kNone);
  EXPECT_EQ(check.update(raw_at(0.002, 0.019 + 0.021), 0.002, out), MasterReject::kJump);

  MasterSampleCheck unscaled(params());
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()));
  RawMasterSample a = raw_at(0.0);
  a.quaternion_xyzw = {q.x(), q.y(), q.z(), q.w()};
  RawMasterSample b = raw_at(0.001);
  b.quaternion_xyzw = {-q.x(), -q.y(), -q.z(), -q.w()};  // the same rotation
  ASSERT_EQ(unscaled.update(a, 0.0, out), MasterReject::kNone);
  EXPECT_EQ(unscaled.update(b, 0.001, out), MasterReject::kNone);
}

TEST(MasterSampleCheck, ResetForgetsOrderAndPoseButKeepsTheCounts) {
  MasterSampleCheck check(params());
  MasterSample out;
  ASSERT_EQ(check.update(raw_at(5.0), 5.0, out), MasterReject::kNone);
  EXPECT_EQ(check.update(raw_at(1.0, 0.5), 1.0, out), MasterReject::kOutOfOrder);
  check.reset();
  EXPECT_EQ(check.update(raw_at(1.0, 0.5), 1.0, out), MasterReject::kNone);
  EXPECT_EQ(check.counts().accepted, 2U);
  EXPECT_EQ(check.counts().rejected_total(), 1U);
}

// Property: a smooth stream at an irregular rate, with delivery jitter under max_age, and moving
// below the limits (here 0.5 m/s and 5 rad/s against 2 m/s and 20 rad/s) is accepted whole.
TEST(MasterSampleCheck, PropertyAValidStreamIsAllAccepted) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> interval(0.0002, 0.02);
  std::uniform_real_distribution<double> latency(0.0, 0.049);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int run = 0; run < 20; ++run) {
    MasterSampleCheck check(params());
    const Eigen::Vector3d v = 0.5 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    const Eigen::Vector3d w = 5.0 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
    double t = 100.0 * (unit(rng) + 1.0);
    const double t0 = t;
    int n = 0;
    for (; n < 500; ++n) {
      t += interval(rng);
      const double u = t - t0;
      const Eigen::Quaterniond q(Eigen::AngleAxisd(w.norm() * u, w.normalized()));
      RawMasterSample r;
      r.stamp_s = t;
      r.position_m = {v.x() * u, v.y() * u, v.z() * u};
      r.quaternion_xyzw = {q.x(), q.y(), q.z(), q.w()};
      MasterSample out;
      ASSERT_EQ(check.update(r, t + latency(rng), out), MasterReject::kNone) << run << ":" << n;
    }
    EXPECT_EQ(check.counts().accepted, static_cast<std::uint64_t>(n));
  }
}

// Property: over random garbage (NaN, huge, non-unit, shuffled stamps) nothing non-finite and no
// improper rotation is ever accepted, and every sample is either accepted or counted once.
TEST(MasterSampleCheck, PropertyGarbageNeverYieldsANonFiniteOrImproperPose) {
  std::mt19937 rng(kSeed + 1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 9);
  const double specials[] = {kNaN, std::numeric_limits<double>::infinity(), -1e300, 0.0, 1.0};
  MasterSampleCheck check(params());
  const int kSamples = 20000;
  for (int i = 0; i < kSamples; ++i) {
    RawMasterSample r;
    auto value = [&](double scale) {
      return pick(rng) == 0 ? specials[pick(rng) % 5] : scale * unit(rng);
    };
    r.stamp_s = 10.0 + value(0.1);
    for (double& x : r.position_m) x = value(0.01);
    for (double& x : r.quaternion_xyzw) x = value(1.0);
    if (pick(rng) < 5) {  // half of them unit, to reach the later checks
      Eigen::Vector4d q(r.quaternion_xyzw[0], r.quaternion_xyzw[1], r.quaternion_xyzw[2],
                        r.quaternion_xyzw[3]);
      if (q.allFinite() && q.norm() > 0.1) {
        q.normalize();
        for (int k = 0; k < 4; ++k) r.quaternion_xyzw[static_cast<std::size_t>(k)] = q[k];
      }
    }
    MasterSample out;
    out.valid = false;
    const MasterReject reason = check.update(r, 10.0 + value(0.1), out);
    if (reason == MasterReject::kNone) {
      ASSERT_TRUE(out.valid);
      ASSERT_TRUE(std::isfinite(out.stamp_s));
      ASSERT_TRUE(out.pose.matrix().allFinite());
      ASSERT_TRUE(rotation_is_proper(out.pose.linear()));
    } else {
      ASSERT_FALSE(out.valid);
    }
  }
  const MasterCheckCounts& c = check.counts();
  EXPECT_EQ(c.accepted + c.rejected_total(), static_cast<std::uint64_t>(kSamples));
  for (std::size_t k = 1; k < kMasterRejectCount; ++k) {
    EXPECT_GT(c.rejected[k], 0U) << name_of(static_cast<MasterReject>(k));
  }
  EXPECT_GT(c.accepted, 0U);
}

}  // namespace
}  // namespace teleop::core
