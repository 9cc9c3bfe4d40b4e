#include <gtest/gtest.h>

#include <teleop/hw/sim/zero_ft_sensor.hpp>

namespace teleop::hw::sim {
namespace {

TEST(ZeroFtSensor, ReadsZeroFreshAfterEachStep) {
  ZeroFtSensor sensor;
  FtReading reading;
  EXPECT_EQ(sensor.read(reading), HwResult::kNotActive);
  sensor.configure();
  sensor.activate();
  ASSERT_EQ(sensor.bias(), HwResult::kOk);
  for (std::uint32_t i = 1; i <= 5; ++i) {
    sensor.step(1e-3);
    ASSERT_EQ(sensor.read(reading), HwResult::kOk);
    EXPECT_TRUE(reading.fresh);
    EXPECT_EQ(reading.sequence, i);
    EXPECT_EQ(reading.status, 0U);
    EXPECT_TRUE(reading.sensor_W.force_N.isZero());
    EXPECT_TRUE(reading.sensor_W.torque_Nm.isZero());
    EXPECT_NEAR(reading.stamp_s, i * 1e-3, 1e-15);
  }
  ASSERT_EQ(sensor.read(reading), HwResult::kOk);
  EXPECT_FALSE(reading.fresh);  // no step since: the same record again
  sensor.deactivate();
  EXPECT_EQ(sensor.read(reading), HwResult::kNotActive);
}

}  // namespace
}  // namespace teleop::hw::sim
