// A first motion: in the reduced-speed mode no goal of homing, a jog or following steps more than
// the caps allow (joint speed, and tool speed by FK), whatever the master does; lifted, the
// controller does what it did without the mode, bit for bit. Homing farther than its bound and a
// jog past its bounds are refused before anything moves.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/controller.hpp>

#include "shipped_arm.hpp"

namespace teleop::core {
namespace {

constexpr double kDt = 0.001;  // [s] 1 kHz

ControllerParams reduced_params() {
  ControllerParams p;
  p.home_q_rad = test::sim_home();
  p.transmission.ratio.setConstant(2.0);
  p.reduced_speed.on_at_start = true;
  p.reduced_speed.max_tool_speed_m_s = 0.01;
  p.reduced_speed.max_joint_speed_rad_s = 0.2;
  return p;
}

// Checks each goal the motors get against the caps: the joints' change and tool0's travel (FK)
// since the last goal sent.
class CapWatch {
 public:
  CapWatch(const KinematicModel& m, const ControllerParams& p, const JointVector& q0)
      : kinematics_(m), p_(p), q_(q0) {}
  void see(const ControllerOutput& out) {
    const JointVector& q = out.q_target_rad;
    const double joint = (q - q_).cwiseAbs().maxCoeff();
    const double tool =
        (kinematics_.base_T_tool(q).translation() - kinematics_.base_T_tool(q_).translation())
            .norm();
    worst_joint_ = std::max(worst_joint_, joint / (p_.reduced_speed.max_joint_speed_rad_s * kDt));
    worst_tool_ = std::max(worst_tool_, tool / (p_.reduced_speed.max_tool_speed_m_s * kDt));
    for (int i = 0; i < kJointCount; ++i) {
      EXPECT_GT(out.profile_velocity_rad_s[i], 0.0);  // never the motor's highest (0)
      EXPECT_LE(out.profile_velocity_rad_s[i], p_.reduced_speed.max_joint_speed_rad_s);
    }
    q_ = q;
  }
  [[nodiscard]] double worst_joint() const { return worst_joint_; }  // share of the cap
  [[nodiscard]] double worst_tool() const { return worst_tool_; }

 private:
  Kinematics kinematics_;
  ControllerParams p_;
  JointVector q_;
  double worst_joint_{0.0};
  double worst_tool_{0.0};
};

// Seeded random master jumps of up to 6 mm and 0.1 rad, each held for 50 to 400 ticks: the
// reduced-speed mode lets no goal step over its caps (the tool's by FK), and nothing faults.
TEST(ControllerFirstMotion, FollowingRandomJumpsNoGoalStepsOverTheCaps) {
  const auto m = test::shipped_asymmetric();
  const ControllerParams p = reduced_params();
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> hold_ticks(50, 400);
  for (int run = 0; run < 8; ++run) {
    Controller c(m, p);
    ASSERT_TRUE(c.reduced_speed());
    const JointVector motors = c.transmission().motor_from_joint(p.home_q_rad);
    ASSERT_TRUE(c.hold(motors));
    ASSERT_TRUE(c.follow());
    ControllerInput in;
    in.master.valid = true;
    in.motor_position_rad = motors;
    ControllerOutput out;
    CapWatch watch(m, p, p.home_q_rad);
    int next_jump = 0;
    int limited = 0;
    for (int k = 0; k < 3000; ++k) {
      if (k == next_jump) {
        next_jump += hold_ticks(rng);
        in.master.pose = Eigen::Isometry3d::Identity();
        in.master.pose.translation() << 0.006 * u(rng), 0.006 * u(rng), 0.006 * u(rng);
        const Eigen::Vector3d turn(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
        in.master.pose.linear() = Eigen::AngleAxisd(turn.norm(), turn.normalized()).matrix();
      }
      in.time_s = k * kDt;
      in.master.stamp_s = in.time_s;
      const ControllerStatus st = c.update(in, out);
      ASSERT_EQ(st, Progress::kOk) << "run " << run << " tick " << k << ": " << to_string(st);
      watch.see(out);
      EXPECT_NE(out.reduced_speed & kReducedSpeedOn, 0);
      if ((out.reduced_speed & kReducedSpeedLimited) != 0) ++limited;
      in.motor_position_rad = out.motor_goal_rad;
    }
    EXPECT_LE(watch.worst_joint(), 1.0) << "run " << run;
    EXPECT_LE(watch.worst_tool(), 1.0) << "run " << run;
    EXPECT_GT(limited, 100) << "run " << run << ": the caps never bound, the test shows nothing";
  }
}

// The same random run with the mode lifted before the first tick and with a controller that
// never had it: the same goals and profiles, bit for bit; and a master too slow for the caps to
// bind gives the same goals with the mode on.
TEST(ControllerFirstMotion, LiftedTheModeChangesNothingBitForBit) {
  const auto m = test::shipped_asymmetric();
  ControllerParams off = reduced_params();
  off.reduced_speed = ReducedSpeedParams{};  // never on
  const ControllerParams on = reduced_params();
  for (const double amplitude_m : {0.006, 0.0}) {
    Controller a(m, off);
    Controller b(m, on);
    Controller lifted(m, on);
    lifted.set_reduced_speed(false);
    const JointVector motors = a.transmission().motor_from_joint(off.home_q_rad);
    for (Controller* c : {&a, &b, &lifted}) {
      ASSERT_TRUE(c->hold(motors));
      ASSERT_TRUE(c->follow());
    }
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ControllerInput in;
    in.master.valid = true;
    in.motor_position_rad = motors;
    ControllerOutput oa;
    ControllerOutput ob;
    ControllerOutput ol;
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    const bool slow = amplitude_m < 0.001;
    for (int k = 0; k < 2000; ++k) {
      if (k % 200 == 0) target << amplitude_m * u(rng), amplitude_m * u(rng), amplitude_m * u(rng);
      in.master.pose = Eigen::Isometry3d::Identity();
      // The slow case: a sine of 2 mm at 0.5 rad/s, 1 mm/s at most, a tenth of the tool cap.
      in.master.pose.translation() =
          slow ? Eigen::Vector3d(0.002 * std::sin(0.5 * k * kDt), 0.0, 0.0) : target;
      in.time_s = k * kDt;
      in.master.stamp_s = in.time_s;
      const ControllerStatus sa = a.update(in, oa);
      const ControllerStatus sl = lifted.update(in, ol);
      const ControllerStatus sb = b.update(in, ob);
      ASSERT_EQ(sa, sl);
      ASSERT_EQ(oa.motor_goal_rad, ol.motor_goal_rad) << "tick " << k;
      ASSERT_EQ(oa.q_target_rad, ol.q_target_rad) << "tick " << k;
      ASSERT_EQ(oa.profile_velocity_rad_s, ol.profile_velocity_rad_s) << "tick " << k;
      ASSERT_EQ(ol.reduced_speed, 0);
      if (slow) {
        ASSERT_EQ(sa, sb);
        ASSERT_EQ(oa.motor_goal_rad, ob.motor_goal_rad) << "tick " << k;
        ASSERT_EQ(ob.reduced_speed, kReducedSpeedOn) << "tick " << k;  // on, never limited
      }
      in.motor_position_rad = oa.motor_goal_rad;
    }
  }
}

// Homing from a pose a little away from home: the move keeps every goal inside the caps, arrives
// on the home pose exactly, and takes as long as the tool cap makes it (not the homing speed's).
TEST(ControllerFirstMotion, HomingInTheModeKeepsToTheCapsAndArrivesAtHome) {
  const auto m = test::shipped_asymmetric();
  const ControllerParams p = reduced_params();
  Controller c(m, p);
  JointVector start = p.home_q_rad;
  start << 0.3, 0.1, -0.2, 0.25, -0.5, 0.3;
  const JointVector motors = c.transmission().motor_from_joint(start);
  ASSERT_EQ(c.check_home(motors).refusal, MoveRefusal::kNone);
  ASSERT_TRUE(c.hold(motors));
  ASSERT_TRUE(c.home(motors));
  ControllerInput in;
  in.motor_position_rad = motors;
  ControllerOutput out;
  CapWatch watch(m, p, start);
  int ticks = 0;
  ControllerStatus st = Progress::kHoming;
  for (; ticks < 200000 && st == Progress::kHoming; ++ticks) {
    st = c.update(in, out);
    watch.see(out);
    in.motor_position_rad = out.motor_goal_rad;
  }
  ASSERT_EQ(st, Progress::kHomed);
  EXPECT_EQ(out.q_target_rad, p.home_q_rad);
  EXPECT_LE(watch.worst_joint(), 1.0);
  EXPECT_LE(watch.worst_tool(), 1.0);
  // Not a crawl either: the planned line's speed is within a few times the cap's.
  const Kinematics k(m);
  const double line_m =
      (k.base_T_tool(start).translation() - k.base_T_tool(p.home_q_rad).translation()).norm();
  EXPECT_GT(ticks * kDt, line_m / p.reduced_speed.max_tool_speed_m_s);
  EXPECT_LT(ticks * kDt, 4.0 * line_m / p.reduced_speed.max_tool_speed_m_s + 2.0);
}

// A joint farther from home than homing.max_distance_rad: check_home names it and its distance,
// home() refuses and the controller keeps holding; within the bound the same joint is allowed.
TEST(ControllerFirstMotion, HomingFartherThanTheBoundIsRefusedNamingTheJoint) {
  const auto m = test::shipped_asymmetric();
  ControllerParams p = reduced_params();
  p.homing.max_distance_rad = 0.4;
  Controller c(m, p);
  JointVector away = p.home_q_rad;
  away[2] += 0.55;  // joint 3
  away[4] -= 0.3;
  const JointVector motors = c.transmission().motor_from_joint(away);
  const MoveCheck check = c.check_home(motors);
  EXPECT_EQ(check.refusal, MoveRefusal::kTooFarFromHome);
  EXPECT_EQ(check.joint, 2);
  EXPECT_NEAR(check.value_rad, 0.55, 1e-12);
  EXPECT_EQ(check.bound_rad, 0.4);
  ASSERT_TRUE(c.hold(motors));
  EXPECT_FALSE(c.home(motors));
  EXPECT_EQ(c.mode(), ControllerMode::kHold);
  ControllerInput in;
  in.motor_position_rad = motors;
  ControllerOutput out;
  EXPECT_EQ(c.update(in, out), Progress::kHolding);
  EXPECT_EQ(out.motor_goal_rad, motors);

  away[2] = p.home_q_rad[2] + 0.39;
  EXPECT_EQ(c.check_home(c.transmission().motor_from_joint(away)).refusal, MoveRefusal::kNone);
  JointVector bad = motors;
  bad[0] = std::nan("");
  EXPECT_EQ(c.check_home(bad).refusal, MoveRefusal::kInvalid);
}

// A jog moves the one joint by its step, inside the caps, and arrives there; the others stay.
TEST(ControllerFirstMotion, AJogMovesOneJointByItsStepWithinTheCaps) {
  const auto m = test::shipped_asymmetric();
  const ControllerParams p = reduced_params();
  for (const bool reduced : {true, false}) {
    Controller c(m, p);
    c.set_reduced_speed(reduced);
    const JointVector motors = c.transmission().motor_from_joint(p.home_q_rad);
    ASSERT_TRUE(c.hold(motors));
    ASSERT_TRUE(c.jog(motors, 1, -0.08));
    EXPECT_EQ(c.mode(), ControllerMode::kJog);
    ControllerInput in;
    in.motor_position_rad = motors;
    ControllerOutput out;
    CapWatch watch(m, p, p.home_q_rad);
    ControllerStatus st = Progress::kJogging;
    JointVector last = p.home_q_rad;
    int ticks = 0;
    for (; ticks < 100000 && st == Progress::kJogging; ++ticks) {
      st = c.update(in, out);
      if (reduced) watch.see(out);
      for (int j = 0; j < kJointCount; ++j) {
        if (j != 1) {
          ASSERT_EQ(out.q_target_rad[j], p.home_q_rad[j]);
        }
      }
      // The homing move's limits, whose share of the step guard is a half.
      EXPECT_LE(std::abs(out.q_target_rad[1] - last[1]), 0.5 * p.max_joint_step_rad + 1e-12);
      last = out.q_target_rad;
      in.motor_position_rad = out.motor_goal_rad;
    }
    ASSERT_EQ(st, Progress::kJogged) << reduced;
    EXPECT_DOUBLE_EQ(out.q_target_rad[1], p.home_q_rad[1] - 0.08);
    EXPECT_LE(watch.worst_joint(), 1.0);
    EXPECT_LE(watch.worst_tool(), 1.0);
  }
}

TEST(ControllerFirstMotion, AJogPastItsBoundsIsRefused) {
  const auto m = test::shipped_asymmetric();
  ControllerParams p = reduced_params();
  p.jog.max_step_rad = 0.1;
  Controller c(m, p);
  JointVector near_limit = p.home_q_rad;
  near_limit[1] = m.limits[1].upper_rad - 0.05;
  const JointVector motors = c.transmission().motor_from_joint(near_limit);
  ASSERT_TRUE(c.hold(motors));

  MoveCheck check = c.check_jog(motors, 3, 0.12);
  EXPECT_EQ(check.refusal, MoveRefusal::kJogTooLarge);
  EXPECT_EQ(check.joint, 3);
  EXPECT_EQ(check.bound_rad, 0.1);
  check = c.check_jog(motors, 1, 0.08);
  EXPECT_EQ(check.refusal, MoveRefusal::kOutsideLimits);
  EXPECT_EQ(check.bound_rad, m.limits[1].upper_rad);
  EXPECT_NEAR(check.value_rad, m.limits[1].upper_rad + 0.03, 1e-12);
  EXPECT_EQ(c.check_jog(motors, 1, -0.08).refusal, MoveRefusal::kNone);  // back inside
  EXPECT_EQ(c.check_jog(motors, 6, 0.01).refusal, MoveRefusal::kInvalid);
  EXPECT_EQ(c.check_jog(motors, -1, 0.01).refusal, MoveRefusal::kInvalid);
  EXPECT_EQ(c.check_jog(motors, 0, std::nan("")).refusal, MoveRefusal::kInvalid);
  EXPECT_FALSE(c.jog(motors, 1, 0.08));
  EXPECT_EQ(c.mode(), ControllerMode::kHold);
}

// The mode caps the motors' profile velocity in every mode, the hold's too, and gives it back.
TEST(ControllerFirstMotion, TheModeCapsTheProfileVelocity) {
  const auto m = test::shipped_asymmetric();
  ControllerParams p = reduced_params();
  p.reversal.profile_velocity_rad_s = 0.0;  // the motors' highest
  Controller c(m, p);
  const JointVector motors = c.transmission().motor_from_joint(p.home_q_rad);
  ASSERT_TRUE(c.hold(motors));
  ControllerInput in;
  in.motor_position_rad = motors;
  ControllerOutput out;
  ASSERT_EQ(c.update(in, out), Progress::kHolding);
  EXPECT_EQ(out.profile_velocity_rad_s, JointVector::Constant(0.2));
  EXPECT_EQ(out.motor_goal_rad, motors);  // a hold's goal is the measurement, never capped
  c.set_reduced_speed(false);
  ASSERT_EQ(c.update(in, out), Progress::kHolding);
  EXPECT_EQ(out.profile_velocity_rad_s, JointVector::Zero());
}

}  // namespace
}  // namespace teleop::core
