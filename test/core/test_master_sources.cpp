#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/core/reference_master.hpp>
#include <teleop/core/replay_master.hpp>

namespace teleop::core {
namespace {

constexpr double kTol = 1e-12;  // interpolation of exact data: rounding only

TEST(ReferenceMaster, MovesTheMasterAlongOrAboutItsAxis) {
  ReferenceParams p;
  p.waveform = Waveform::kSine;
  p.amplitude_m = 0.005;
  p.amplitude_rad = 0.2;
  p.angular_frequency_rad_s = 0.5;
  p.base_axis = Eigen::Vector3d(0.0, 0.0, -1.0);
  const double peak = std::numbers::pi;  // ω·t = π/2
  ReferenceMaster translation(p);
  MasterSample s;
  s.enabled = false;  // whatever the sample held before
  translation.read(peak, s);
  EXPECT_TRUE(s.valid);
  EXPECT_TRUE(s.enabled);  // the generator has no enable button: always enabled
  EXPECT_EQ(s.stamp_s, peak);
  EXPECT_NEAR((s.pose.translation() - Eigen::Vector3d(0, 0, -0.005)).norm(), 0.0, kTol);
  EXPECT_TRUE(s.pose.linear().isIdentity(0.0));

  p.motion = ReferenceMotion::kRotation;
  ReferenceMaster rotation(p);
  rotation.read(peak, s);
  const Eigen::AngleAxisd aa(s.pose.linear());
  EXPECT_NEAR(aa.angle(), 0.2, kTol);
  EXPECT_NEAR((aa.axis() - p.base_axis).norm(), 0.0, kTol);
  EXPECT_TRUE(s.pose.translation().isZero(0.0));
}

MasterSample sample(double t, const Eigen::Vector3d& p, double angle_z, bool clutch) {
  MasterSample s;
  s.stamp_s = t;
  s.pose.translation() = p;
  s.pose.linear() = Eigen::AngleAxisd(angle_z, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.clutch = clutch;
  return s;
}

TEST(ReplayMaster, InterpolatesPoseAndTakesTheButtonsOfTheEarlierSample) {
  ReplayMaster r({sample(0.0, {0, 0, 0}, 0.0, false), sample(1.0, {0.01, 0, 0}, 0.4, true),
                  sample(3.0, {0.01, 0.02, 0}, 0.0, false)});
  MasterSample s;
  r.read(0.5, s);
  EXPECT_NEAR(s.pose.translation().x(), 0.005, kTol);
  EXPECT_NEAR(Eigen::AngleAxisd(s.pose.linear()).angle(), 0.2, kTol);  // slerp half way
  EXPECT_FALSE(s.clutch);
  EXPECT_EQ(s.stamp_s, 0.5);
  r.read(2.0, s);
  EXPECT_NEAR(s.pose.translation().y(), 0.01, kTol);
  EXPECT_TRUE(s.clutch);
  // Past the end the pose holds and the stamp stops: the watchdog sees the recording end.
  r.read(10.0, s);
  EXPECT_EQ(s.stamp_s, 3.0);
  EXPECT_NEAR(s.pose.translation().y(), 0.02, kTol);
  // Back in time (a new run) it searches again.
  r.read(0.25, s);
  EXPECT_NEAR(s.pose.translation().x(), 0.0025, kTol);
}

TEST(ReplayMaster, ReturnsEachRecordedSampleAtItsTime) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<MasterSample> rec;
  double t = 0.0;
  for (int i = 0; i < 500; ++i) {
    rec.push_back(sample(t, {u(rng), u(rng), u(rng)}, 20.0 * u(rng), i % 7 == 0));
    t += 0.001 + std::abs(u(rng));
  }
  const std::vector<MasterSample> copy = rec;
  ReplayMaster r(std::move(rec));
  MasterSample s;
  for (const MasterSample& want : copy) {
    r.read(want.stamp_s, s);
    ASSERT_TRUE(s.valid);
    ASSERT_NEAR((s.pose.translation() - want.pose.translation()).norm(), 0.0, kTol);
    ASSERT_NEAR((s.pose.linear() - want.pose.linear()).norm(), 0.0, 1e-9);
    ASSERT_EQ(s.clutch, want.clutch);
  }
}

TEST(ReplayMaster, RefusesABadRecordingAtSetUp) {
  EXPECT_THROW(ReplayMaster({}), std::invalid_argument);
  EXPECT_THROW(ReplayMaster({sample(0.0, {0, 0, 0}, 0, false), sample(0.0, {0, 0, 0}, 0, false)}),
               std::invalid_argument);
  MasterSample skew = sample(0.0, {0, 0, 0}, 0, false);
  skew.pose.linear()(0, 1) = 0.1;
  EXPECT_THROW(ReplayMaster({skew}), std::invalid_argument);
  MasterSample nan = sample(0.0, {std::nan(""), 0, 0}, 0, false);
  EXPECT_THROW(ReplayMaster({nan}), std::invalid_argument);
}

}  // namespace
}  // namespace teleop::core
