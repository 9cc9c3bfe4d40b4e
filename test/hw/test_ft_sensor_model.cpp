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

}  // namespace
}  // namespace teleop::hw::sim
