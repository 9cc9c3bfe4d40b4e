#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/wrench_filter.hpp>

namespace teleop::core {
namespace {

constexpr double kDt = 0.001;   // [s]
constexpr double kTol = 1e-12;  // a few products and sums of O(1) numbers [N, N·m]

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

WrenchFilterParams plain() {
  WrenchFilterParams p;
  p.tare_samples = 10;
  p.cutoff_hz = 0.0;
  p.force_deadband_N = 0.0;
  p.torque_deadband_Nm = 0.0;
  return p;
}

// A filter with no tare, running from the first reading.
WrenchFilter running(WrenchFilterParams p) {
  p.tare_samples = 0;
  WrenchFilter w(p, kDt);
  w.start_tare();
  return w;
}

WrenchFilterInput reading(const Eigen::Vector3d& f, const Eigen::Vector3d& t,
                          const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  WrenchFilterInput in;
  in.sensor_W.force_N = f;
  in.sensor_W.torque_Nm = t;
  in.fresh = true;
  in.base_R_sensor = r;
  return in;
}

TEST(WrenchFilter, IsZeroUntilTaredAndRemovesTheBias) {
  WrenchFilter w(plain(), kDt);
  WrenchFilterOutput out;
  const Eigen::Vector3d bias_f(1.0, -2.0, 0.5);
  const Eigen::Vector3d bias_t(0.01, 0.02, -0.03);
  w.update(reading(bias_f, bias_t), out);
  EXPECT_EQ(out.status, WrenchStatus::kIdle);
  w.start_tare();
  for (int k = 0; k < 10; ++k) {
    w.update(reading(bias_f, bias_t), out);
    EXPECT_EQ(out.status, WrenchStatus::kTaring);
    EXPECT_EQ(out.tool_W.force_N, Eigen::Vector3d::Zero());
  }
  w.update(reading(bias_f + Eigen::Vector3d(0, 0, 3.0), bias_t), out);
  EXPECT_EQ(out.status, WrenchStatus::kOk);
  EXPECT_NEAR((out.tool_W.force_N - Eigen::Vector3d(0, 0, 3.0)).norm(), 0.0, kTol);
}

TEST(WrenchFilter, CancelsTheToolsGravityInEveryOrientation) {
  std::mt19937_64 rng(3);
  WrenchFilterParams p = plain();
  p.tool_mass_kg = 0.12;
  p.sensor_p_com_m = Eigen::Vector3d(0.01, -0.005, 0.04);
  p.tool_T_sensor.translation() = Eigen::Vector3d(0.0, 0.02, -0.1);
  p.tool_T_sensor.linear() = random_rotation(rng);
  WrenchFilter w(p, kDt);
  WrenchFilterOutput out;
  const Vector6d bias = (Vector6d() << 0.3, 0.1, -0.4, 0.002, 0.0, 0.001).finished();
  auto loaded = [&](const Eigen::Matrix3d& r) {
    const Vector6d g = w.gravity_wrench(r) + bias;
    return reading(g.head<3>(), g.tail<3>(), r);
  };
  w.start_tare();
  for (int k = 0; k < 10; ++k) w.update(loaded(random_rotation(rng)), out);
  for (int k = 0; k < 1000; ++k) {
    w.update(loaded(random_rotation(rng)), out);
    ASSERT_EQ(out.status, WrenchStatus::kOk);
    ASSERT_NEAR(out.tool_W.force_N.norm(), 0.0, kTol);
    ASSERT_NEAR(out.tool_W.torque_Nm.norm(), 0.0, kTol);
  }
  // The gravity wrench itself: m·g down in base, its moment about the sensor from the COM.
  const Vector6d g = w.gravity_wrench(Eigen::Matrix3d::Identity());
  EXPECT_NEAR(g[2], -0.12 * 9.80665, kTol);
  EXPECT_NEAR((g.tail<3>() - p.sensor_p_com_m.cross(g.head<3>())).norm(), 0.0, kTol);
}

TEST(WrenchFilter, MovesAPointForceToTool0AsTheAdjointSays) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  WrenchFilterParams p = plain();
  p.tool_T_sensor.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  p.tool_T_sensor.linear() = random_rotation(rng);
  const WrenchFilter w(p, kDt);
  for (int k = 0; k < 1000; ++k) {
    // A force f through a point r (sensor frame) is (f, r × f) at the sensor and
    // (R·f, r_tool × R·f) at tool0, r_tool the same point in tool0.
    const Eigen::Vector3d f(100 * u(rng), 100 * u(rng), 100 * u(rng));
    const Eigen::Vector3d r(u(rng), u(rng), u(rng));
    Vector6d sensor_w;
    sensor_w << f, r.cross(f);
    const Vector6d tool_w = w.to_tool(sensor_w);
    const Eigen::Vector3d f_tool = p.tool_T_sensor.linear() * f;
    const Eigen::Vector3d r_tool = p.tool_T_sensor * r;
    ASSERT_NEAR((tool_w.head<3>() - f_tool).norm(), 0.0, kTol);
    ASSERT_NEAR((tool_w.tail<3>() - r_tool.cross(f_tool)).norm(), 0.0, kTol);
  }
}

TEST(WrenchFilter, LowPassIsTheExactFirstOrderStepResponse) {
  WrenchFilterParams p = plain();
  p.cutoff_hz = 5.0;
  WrenchFilter w = running(p);
  WrenchFilterOutput out;
  for (int k = 1; k <= 500; ++k) {
    w.update(reading({0, 0, 2.0}, Eigen::Vector3d::Zero()), out);
    const double want = 2.0 * (1.0 - std::exp(-2.0 * std::numbers::pi * 5.0 * k * kDt));
    ASSERT_NEAR(out.tool_W.force_N.z(), want, 1e-12) << k;
  }
}

TEST(WrenchFilter, DeadbandShrinksTheMagnitudeWithoutAJump) {
  WrenchFilterParams p = plain();
  p.force_deadband_N = 0.5;
  WrenchFilter w = running(p);
  WrenchFilterOutput out;
  w.update(reading({0.3, 0.0, 0.4}, Eigen::Vector3d::Zero()), out);  // |F| = 0.5: at the band
  EXPECT_EQ(out.tool_W.force_N, Eigen::Vector3d::Zero());
  w.update(reading({0.6, 0.0, 0.8}, Eigen::Vector3d::Zero()), out);  // |F| = 1: half of it left
  EXPECT_NEAR((out.tool_W.force_N - Eigen::Vector3d(0.3, 0.0, 0.4)).norm(), 0.0, kTol);
}

TEST(WrenchFilter, ABrokenReadingIsFlaggedAndHoldsTheLastValue) {
  WrenchFilter w = running(plain());
  WrenchFilterOutput out;
  w.update(reading({1.0, 0, 0}, Eigen::Vector3d::Zero()), out);
  w.update(reading({std::nan(""), 0, 0}, Eigen::Vector3d::Zero()), out);
  EXPECT_EQ(out.status, WrenchStatus::kInvalid);
  EXPECT_EQ(out.tool_W.force_N.x(), 1.0);
  WrenchFilterInput stale = reading({5.0, 0, 0}, Eigen::Vector3d::Zero());
  stale.fresh = false;
  w.update(stale, out);
  EXPECT_EQ(out.status, WrenchStatus::kOk);
  EXPECT_EQ(out.tool_W.force_N.x(), 1.0);
}

// The force the safety limit sees is the tared force at tool0 before the low-pass and the
// deadband, whatever they are set to (seeded readings, orientations and settings, retuned live):
// the same as a filter with neither gives.
TEST(WrenchFilter, TheUnfilteredForceIgnoresTheLowPassAndTheDeadband) {
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> f(-40.0, 40.0);
  std::uniform_real_distribution<double> exponent(-9.0, 3.0);
  WrenchFilterParams p = plain();
  p.tool_mass_kg = 0.3;
  p.sensor_p_com_m = Eigen::Vector3d(0.0, 0.01, 0.05);
  p.tool_T_sensor.translation() = Eigen::Vector3d(0.0, 0.0, 0.04);
  WrenchFilter reference(p, kDt);  // no corner, no deadband
  p.cutoff_hz = 20.0;
  p.force_deadband_N = 1000.0;
  WrenchFilter filter(p, kDt);
  reference.start_tare();
  filter.start_tare();
  WrenchFilterOutput want;
  WrenchFilterOutput got;
  for (int k = 0; k < 2000; ++k) {
    if (k % 100 == 50) filter.retune(std::pow(10.0, exponent(rng)), 1000.0, 1.0, kDt);
    const WrenchFilterInput in = reading(Eigen::Vector3d(f(rng), f(rng), f(rng)),
                                         Eigen::Vector3d::Zero(), random_rotation(rng));
    reference.update(in, want);
    filter.update(in, got);
    // The reference's unit-gain low-pass, a + (b − a), rounds: tens of N to rounding.
    ASSERT_NEAR((got.unfiltered_force_N - want.tool_W.force_N).norm(), 0.0, 100.0 * kTol) << k;
    if (k >= p.tare_samples) {
      ASSERT_EQ(got.tool_W.force_N, Eigen::Vector3d::Zero()) << k;
    }
  }
  // A missing reading holds it, as the filtered force is held.
  WrenchFilterInput stale;
  const Eigen::Vector3d last = got.unfiltered_force_N;
  filter.update(stale, got);
  EXPECT_EQ(got.unfiltered_force_N, last);
}

}  // namespace
}  // namespace teleop::core
