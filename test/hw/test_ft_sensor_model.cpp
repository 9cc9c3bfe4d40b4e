#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <teleop/hw/sim/ft_sensor_model.hpp>

#include "plant_fixture.hpp"

namespace teleop::hw::sim {
namespace {

TEST(FtSensorModel, AddsBiasClampsAtTheRangeAndFlagsSaturation) {
  FtSensorParams p;
  p.noise_stddev.setZero();
  p.bias << 1.0, 0.0, 0.0, 0.0, 0.0, 0.01;
  FtSensorModel s(p);
  Wrench w;
  w.force_N = {2.0, -3.0, 4.0};
  s.sample(w, 0.001);
  FtReading r = s.take();
  EXPECT_TRUE(r.fresh);
  EXPECT_EQ(r.status, 0U);
  EXPECT_NEAR(r.sensor_W.force_N.x(), 3.0, 1e-12);
  EXPECT_NEAR(r.sensor_W.torque_Nm.z(), 0.01, 1e-12);
  EXPECT_FALSE(s.take().fresh);  // nothing new since
  w.force_N.z() = 900.0;         // beyond the mini45's 580 N
  s.sample(w, 0.002);
  r = s.take();
  EXPECT_NEAR(r.sensor_W.force_N.z(), 580.0, 1e-12);
  EXPECT_EQ(r.status, kFtStatusErrorSummary | kFtStatusSaturation);
  s.tare();  // zero at the present load
  w.force_N.z() = 4.0;
  s.sample(w, 0.003);
  EXPECT_NEAR(s.take().sensor_W.force_N.x(), 0.0, 1e-12);
}

TEST(FtSensorModel, NoiseHasTheConfiguredSpread) {
  FtSensorParams p;
  p.seed = 42;
  FtSensorModel s(p);
  double sum_sq = 0.0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    s.sample(Wrench{}, i * 0.001);
    sum_sq += std::pow(s.take().sensor_W.force_N.x(), 2);
  }
  EXPECT_NEAR(std::sqrt(sum_sq / kN), p.noise_stddev[0], 0.03 * p.noise_stddev[0]);
}

TEST(FtSensorModel, PlantSensorReadsTheEncoderForceInItsFrame) {
  const auto m = testing::asymmetric_arm();
  TendonSheathPlantParams p = testing::encoder_plant(m);
  p.ft_sensor.noise_stddev.setZero();
  TendonSheathPlant plant(m, p);
  const FtReading r = plant.ft_sensor().take();
  const Eigen::Isometry3d base_T_sensor = plant.kinematics().base_T_sensor(plant.truth().q_rad);
  const Eigen::Vector3d expected =
      base_T_sensor.linear().transpose() * plant.truth().environment_force_N;
  EXPECT_GT(plant.truth().environment_force_N.norm(), 0.01);  // the preload presses
  EXPECT_LT((r.sensor_W.force_N - expected).norm(), 1e-9);
}

// The reading the controller gets is the record latency_s old; before any record is that old,
// the first one (the rest before time started); a re-sample at the same stamp replaces the last
// (the plant settling at reset); tare zeroes what is reported; a latency beyond the ring is cut
// to the ring's length, never reads outside it.
TEST(FtSensorModel, LatencyReportsTheRecordThatOld) {
  FtSensorParams p;
  p.noise_stddev.setZero();
  p.latency_s = 0.05;
  FtSensorModel s(p);
  Wrench w;
  w.force_N.z() = 7.0;
  s.sample(w, 0.0);  // superseded at the same stamp
  w.force_N.z() = 1.0;
  s.sample(w, 0.0);
  for (int i = 1; i <= 200; ++i) {
    w.force_N.z() = 1.0 + i;  // one newton a millisecond
    s.sample(w, i * 1e-3);
    const FtReading r = s.take();
    ASSERT_TRUE(r.fresh);
    const int age = std::min(i, 50);
    EXPECT_NEAR(r.sensor_W.force_N.z(), 1.0 + (i - age), 1e-9) << i;
    EXPECT_NEAR(r.stamp_s, (i - age) * 1e-3, 1e-12) << i;
  }
  s.tare();  // zero at the level reported (151 N), not the newest (201 N)
  w.force_N.z() = 202.0;
  s.sample(w, 0.201);
  EXPECT_NEAR(s.take().sensor_W.force_N.z(), 1.0, 1e-9);

  FtSensorParams long_latency = p;
  long_latency.latency_s = 10.0;  // 10 000 records at 1 kHz: more than the ring holds
  FtSensorModel cut(long_latency);
  const int n = static_cast<int>(kFtLatencyCapacity) + 500;
  for (int i = 0; i < n; ++i) {
    w.force_N.z() = i;
    cut.sample(w, i * 1e-3);
  }
  EXPECT_NEAR(cut.take().sensor_W.force_N.z(), n - static_cast<double>(kFtLatencyCapacity), 1e-9);
}

}  // namespace
}  // namespace teleop::hw::sim
