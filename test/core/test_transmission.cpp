#include <random>

#include <gtest/gtest.h>

#include <teleop/core/transmission.hpp>

namespace teleop::core {
namespace {

constexpr double kRoundTripTol = 1e-12;  // [rad]

TEST(Transmission, MotorAngleIsRatioTimesJointPlusOffset) {
  TransmissionParams p;
  p.ratio << 2.0, -1.5, 1.0, 3.0, -1.0, 0.5;
  p.offset_rad << 0.1, 0.2, 0.3, -0.4, 0.0, 3.0;
  const Transmission t(p);
  JointVector q;
  q << 1.0, 1.0, -1.0, 0.5, 2.0, -2.0;
  JointVector expected;
  expected << 2.1, -1.3, -0.7, 1.1, -2.0, 2.0;
  EXPECT_TRUE(t.motor_from_joint(q).isApprox(expected, 1e-15));
  JointVector speed = JointVector::Ones();
  EXPECT_TRUE(t.motor_speed(speed).isApprox(p.ratio.cwiseAbs(), 1e-15));
}

TEST(Transmission, RoundTripsOverRandomParameters) {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> ratio(0.2, 5.0);
  std::uniform_real_distribution<double> angle(-6.0, 6.0);
  std::bernoulli_distribution flip(0.5);
  for (int trial = 0; trial < 100000; ++trial) {
    TransmissionParams p;
    for (int j = 0; j < kJointCount; ++j) {
      p.ratio[j] = (flip(rng) ? -1.0 : 1.0) * ratio(rng);
      p.offset_rad[j] = angle(rng);
    }
    const Transmission t(p);
    JointVector q;
    for (int j = 0; j < kJointCount; ++j) q[j] = angle(rng);
    const JointVector back = t.joint_from_motor(t.motor_from_joint(q));
    ASSERT_LT((back - q).cwiseAbs().maxCoeff(), kRoundTripTol) << "trial " << trial;
  }
}

}  // namespace
}  // namespace teleop::core
