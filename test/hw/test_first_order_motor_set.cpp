#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include <teleop/hw/sim/first_order_motor_set.hpp>

namespace teleop::hw::sim {
namespace {

constexpr double kDt = 1e-3;
constexpr double kTau = 0.02;
constexpr double kMaxVelocity = 5.0;
constexpr double kTick = 2.0 * std::numbers::pi / 4096.0;  // one encoder tick [rad]

// Motors at zero, configured and torque on (the type is neither copyable nor movable).
struct ActiveMotors : FirstOrderMotorSet {
  ActiveMotors() : FirstOrderMotorSet(JointVector::Zero(), kTau, kMaxVelocity) {
    configure();
    activate();
  }
};

MotorCommand goal(double position_rad, double profile_velocity = 0.0) {
  MotorCommand command;
  command.goal_position_rad.setConstant(position_rad);
  command.profile_velocity_rad_s.setConstant(profile_velocity);
  return command;
}

TEST(FirstOrderMotorSet, RejectsBadParameters) {
  const JointVector zero = JointVector::Zero();
  EXPECT_THROW(FirstOrderMotorSet(zero, -0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(FirstOrderMotorSet(zero, std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(FirstOrderMotorSet(zero, 0.01, 0.0), std::invalid_argument);
  EXPECT_THROW(FirstOrderMotorSet(zero, 0.01, std::numeric_limits<double>::infinity()),
               std::invalid_argument);
  EXPECT_THROW(FirstOrderMotorSet(JointVector::Constant(std::nan("")), 0.01, 1.0),
               std::invalid_argument);
}

TEST(FirstOrderMotorSet, WriteNeedsActivationAndActivateHoldsPosition) {
  FirstOrderMotorSet motors(JointVector::Constant(0.3), kTau, kMaxVelocity);
  MotorState state;
  EXPECT_EQ(motors.read(state), HwResult::kNotActive);  // not even configured
  motors.configure();
  EXPECT_EQ(motors.read(state), HwResult::kOk);  // encoders read with torque off
  EXPECT_EQ(motors.write(goal(1.0)), HwResult::kNotActive);
  motors.activate();
  for (int i = 0; i < 100; ++i) motors.step(kDt);
  EXPECT_TRUE(motors.true_position_rad().isApprox(JointVector::Constant(0.3)));  // goal = present
  motors.deactivate();
  EXPECT_EQ(motors.write(goal(1.0)), HwResult::kNotActive);
}

TEST(FirstOrderMotorSet, SmallStepFollowsTheFirstOrderLag) {
  ActiveMotors motors;
  constexpr double kStep = 0.05;  // slow enough that the velocity limit never binds
  ASSERT_EQ(motors.write(goal(kStep)), HwResult::kOk);
  const int steps_per_tau = static_cast<int>(std::lround(kTau / kDt));
  for (int i = 0; i < steps_per_tau; ++i) motors.step(kDt);
  // The discretisation is exact: after one time constant, 1 − e^−1 of the step.
  const double expected = kStep * (1.0 - std::exp(-1.0));
  for (int j = 0; j < kJointCount; ++j) EXPECT_NEAR(motors.true_position_rad()[j], expected, 1e-12);
  for (int i = 0; i < 20 * steps_per_tau; ++i) motors.step(kDt);
  EXPECT_NEAR(motors.true_position_rad()[0], kStep, 1e-9);
}

TEST(FirstOrderMotorSet, LargeStepIsVelocityLimited) {
  ActiveMotors motors;
  ASSERT_EQ(motors.write(goal(10.0)), HwResult::kOk);
  JointVector previous = motors.true_position_rad();
  for (int i = 0; i < 200; ++i) {
    motors.step(kDt);
    const JointVector step = motors.true_position_rad() - previous;
    ASSERT_LE(step.cwiseAbs().maxCoeff(), kMaxVelocity * kDt * (1.0 + 1e-12));
    previous = motors.true_position_rad();
  }
  EXPECT_NEAR(motors.true_position_rad()[0], 200 * kMaxVelocity * kDt, 1e-9);  // saturated
  MotorState state;
  ASSERT_EQ(motors.read(state), HwResult::kOk);
  EXPECT_NEAR(state.velocity_rad_s[0], kMaxVelocity, 1e-9);
}

TEST(FirstOrderMotorSet, ProfileVelocityCapsBelowTheMaximumAndZeroMeansMaximum) {
  ActiveMotors motors;
  ASSERT_EQ(motors.write(goal(10.0, 1.0)), HwResult::kOk);
  motors.step(kDt);
  EXPECT_NEAR(motors.true_position_rad()[0], 1.0 * kDt, 1e-15);
  ASSERT_EQ(motors.write(goal(10.0, 100.0)), HwResult::kOk);  // above the maximum: maximum
  motors.step(kDt);
  EXPECT_NEAR(motors.true_position_rad()[0], 1.0 * kDt + kMaxVelocity * kDt, 1e-15);
  ASSERT_EQ(motors.write(goal(10.0, 0.0)), HwResult::kOk);  // 0: the motor's highest
  motors.step(kDt);
  EXPECT_NEAR(motors.true_position_rad()[0], 1.0 * kDt + 2 * kMaxVelocity * kDt, 1e-15);
}

TEST(FirstOrderMotorSet, ReadQuantisesToEncoderTicks) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-10.0, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    JointVector initial;
    for (int j = 0; j < kJointCount; ++j) initial[j] = angle(rng);
    FirstOrderMotorSet motors(initial, kTau, kMaxVelocity);
    motors.configure();
    MotorState state;
    ASSERT_EQ(motors.read(state), HwResult::kOk);
    for (int j = 0; j < kJointCount; ++j) {
      const double ticks = state.position_rad[j] / kTick;
      EXPECT_NEAR(ticks, std::round(ticks), 1e-6);                                   // on a tick
      EXPECT_LE(std::abs(state.position_rad[j] - initial[j]), 0.5 * kTick + 1e-12);  // nearest
    }
  }
}

TEST(FirstOrderMotorSet, NonFiniteCommandIsRefused) {
  ActiveMotors motors;
  EXPECT_EQ(motors.write(goal(std::nan(""))), HwResult::kCommError);
  motors.step(kDt);
  EXPECT_TRUE(motors.true_position_rad().isZero());
}

TEST(FirstOrderMotorSet, SameInputsSameBits) {
  ActiveMotors a;
  ActiveMotors b;
  for (int i = 0; i < 1000; ++i) {
    const MotorCommand command = goal(std::sin(0.01 * i), i % 100 == 0 ? 0.0 : 2.0);
    a.write(command);
    b.write(command);
    a.step(kDt);
    b.step(kDt);
  }
  EXPECT_EQ(a.true_position_rad(), b.true_position_rad());
  EXPECT_DOUBLE_EQ(a.time_s(), b.time_s());
}

}  // namespace
}  // namespace teleop::hw::sim
