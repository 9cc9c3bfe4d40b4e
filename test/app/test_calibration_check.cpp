// The start-up check of a rig on real motors, as a function of what the motors read: refused
// uncalibrated, on other motor IDs, or with a joint outside the URDF's limits, and only then.

#include <random>
#include <string>

#include <gtest/gtest.h>

#include <teleop/app/config/calibration_check.hpp>
#include <teleop/hw/motor_ticks.hpp>
#include <teleop/model/urdf_loader.hpp>

namespace teleop::app {
namespace {

class CalibrationCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = model::load_urdf(std::string(TELEOP_SOURCE_DIR) + "/urdf/dental_asymmetric.urdf");
    config_.hardware.motors.driver = hw::MotorDriver::kDynamixel;
    config_.calibration.recorded = "2026-12-18T00:00:00Z";
    config_.calibration.motor_ids = config_.hardware.motors.ids;
  }
  // The motors' reading for joint angles q through the config's transmission.
  [[nodiscard]] hw::MotorState reading(const JointVector& q) const {
    hw::MotorState s;
    s.position_rad = config_.transmission.ratio.cwiseProduct(q) + config_.transmission.offset_rad;
    return s;
  }
  core::KinematicModel model_;
  Config config_;
};

TEST_F(CalibrationCheck, UncalibratedIsRefusedNamingTheStepAndTheReading) {
  config_.calibration.recorded.clear();
  hw::MotorState s;
  s.position_rad.setConstant(hw::ticks_to_rad(2131));
  const auto r = calibration_refusal(config_, model_, s, "bench.yaml");
  ASSERT_TRUE(r);
  EXPECT_NE(r->find("no zero calibration recorded"), std::string::npos) << *r;
  EXPECT_NE(r->find("joint 1 reads raw 2131"), std::string::npos) << *r;
  EXPECT_NE(r->find("`teleop-calibrate zero --config bench.yaml`"), std::string::npos) << *r;
}

TEST_F(CalibrationCheck, ACalibrationOfOtherMotorIdsIsRefused) {
  config_.calibration.motor_ids = {1, 2, 3, 4, 5, 7};
  const auto r = calibration_refusal(config_, model_, reading(JointVector::Zero()), "b.yaml");
  ASSERT_TRUE(r);
  EXPECT_NE(r->find("motor IDs [1, 2, 3, 4, 5, 7]"), std::string::npos) << *r;
}

// Seeded: random offsets and signs, random poses inside the limits start; the same with one
// joint pushed past a limit is refused naming that joint, its raw reading and its limits.
TEST_F(CalibrationCheck, OnlyAJointOutsideItsLimitsIsRefusedAndItIsTheOneNamed) {
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    for (Eigen::Index i = 0; i < kJointCount; ++i) {
      config_.transmission.offset_rad[i] = (unit(rng) - 0.5) * 0.6;
      config_.transmission.ratio[i] = unit(rng) < 0.5 ? -1.0 : 1.0;
    }
    JointVector q;
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const auto& lim = model_.limits[j];
      q[static_cast<Eigen::Index>(j)] =
          lim.lower_rad + 1e-6 + unit(rng) * (lim.upper_rad - lim.lower_rad - 2e-6);
    }
    EXPECT_FALSE(calibration_refusal(config_, model_, reading(q), "b.yaml"));
    const auto j = static_cast<std::size_t>(trial % kJointCount);
    const auto i = static_cast<Eigen::Index>(j);
    const auto& lim = model_.limits[j];
    q[i] = unit(rng) < 0.5 ? lim.lower_rad - 0.01 - unit(rng) : lim.upper_rad + 0.01 + unit(rng);
    const hw::MotorState s = reading(q);
    const auto r = calibration_refusal(config_, model_, s, "b.yaml");
    ASSERT_TRUE(r) << "trial " << trial;
    const std::string who = "joint " + std::to_string(j + 1) + " (ID " +
                            std::to_string(config_.hardware.motors.ids[j]) + ") reads raw " +
                            std::to_string(hw::nearest_tick(s.position_rad[i]));
    EXPECT_NE(r->find(who), std::string::npos) << *r;
    EXPECT_NE(r->find("outside the URDF's limits"), std::string::npos) << *r;
  }
}

}  // namespace
}  // namespace teleop::app
