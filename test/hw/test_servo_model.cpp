#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <teleop/hw/sim/servo_model.hpp>

namespace teleop::hw::sim {
namespace {

constexpr double kDt = 0.001;                              // [s]
constexpr double kTick = 2.0 * std::numbers::pi / 4096.0;  // [rad]
constexpr double kTightTol = 1e-12;                        // [rad]

TEST(ServoModel, ReportsWholeTicks) {
  ServoModel servo;
  servo.reset(0.3);
  servo.command(1.234567, 0.0);
  for (int i = 0; i < 700; ++i) {
    servo.step(kDt);
    const double ticks = servo.reported_position_rad() / kTick;
    EXPECT_NEAR(ticks, std::round(ticks), 1e-9);
    EXPECT_LE(std::abs(servo.reported_position_rad() - servo.position_rad()), 0.5 * kTick + 1e-12);
  }
}

TEST(ServoModel, SettlesOnTheQuantisedGoalWithoutOvershoot) {
  ServoModel servo;
  servo.reset(0.0);
  servo.command(1.0, 0.0);
  const double goal = servo.goal_rad();
  EXPECT_NEAR(goal, std::round(1.0 / kTick) * kTick, kTightTol);
  for (int i = 0; i < 2000; ++i) {
    servo.step(kDt);
    EXPECT_LE(servo.position_rad(), goal + kTightTol);
  }
  EXPECT_NEAR(servo.position_rad(), goal, 1e-9);
}

TEST(ServoModel, ProfileVelocityBoundsTheSpeed) {
  ServoParams p;
  ServoModel servo(p);
  servo.reset(0.0);
  constexpr double kProfile = 0.5;  // [rad/s]
  servo.command(2.0, kProfile);
  double peak = 0.0;
  for (int i = 0; i < 1000; ++i) {
    servo.step(kDt);
    peak = std::max(peak, std::abs(servo.velocity_rad_s()));
  }
  EXPECT_NEAR(peak, kProfile, 1e-12);
  // Zero means the motor's highest (the paper's hysteresis trick, Sec. IV-A).
  servo.command(-2.0, 0.0);
  peak = 0.0;
  for (int i = 0; i < 2000; ++i) {
    servo.step(kDt);
    peak = std::max(peak, std::abs(servo.velocity_rad_s()));
  }
  EXPECT_NEAR(peak, p.max_velocity_rad_s, 1e-9);
}

TEST(ServoModel, AccelerationIsBounded) {
  ServoParams p;
  p.profile_acceleration_rad_s2 = 10.0;
  ServoModel servo(p);
  servo.reset(0.0);
  servo.command(3.0, 0.0);
  double v_prev = 0.0;
  for (int i = 0; i < 3000; ++i) {
    servo.step(kDt);
    EXPECT_LE(std::abs(servo.velocity_rad_s() - v_prev), 10.0 * kDt + 1e-12);
    v_prev = servo.velocity_rad_s();
  }
  EXPECT_NEAR(servo.position_rad(), servo.goal_rad(), 1e-6);
}

TEST(ServoModel, FollowsAFirstOrderLagBelowTheLimits) {
  ServoParams p;
  p.time_constant_s = 0.02;
  p.max_acceleration_rad_s2 = 1e9;
  ServoModel servo(p);
  servo.reset(0.0);
  const double step = 20.0 * kTick;  // small enough to stay under the velocity limit
  servo.command(step, 0.0);
  const int n = 20;  // one time constant
  for (int i = 0; i < n; ++i) servo.step(kDt);
  EXPECT_NEAR(servo.position_rad() / step, 1.0 - std::exp(-1.0), 1e-9);
}

TEST(ServoModel, AtRestStaysAtRest) {
  ServoModel servo;
  servo.reset(0.123456789);
  const double start = servo.position_rad();
  for (int i = 0; i < 1000; ++i) servo.step(kDt);
  EXPECT_EQ(servo.position_rad(), start);
  EXPECT_EQ(servo.velocity_rad_s(), 0.0);
}

}  // namespace
}  // namespace teleop::hw::sim
