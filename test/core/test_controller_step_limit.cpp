// The follow path produces only steps the guards accept: a master that jumps a few millimetres
// (a network sample after a gap, a stalled loop catching up) is followed at the velocity guard's
// speed and converges on the IK's own solution, without a fault and without changing the IK
// branch; the guards still fault what the controller did not limit.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/controller.hpp>

#include "shipped_arm.hpp"

namespace teleop::core {
namespace {

constexpr double kPoseTol = 1e-9;  // [m] and [rad]: the IK's round-trip accuracy
constexpr double kDt = 0.001;      // [s] 1 kHz
constexpr int kMaxTicks = 5000;    // a jump of a few mm is caught up well within 5 s

ControllerParams params_at(const JointVector& home) {
  ControllerParams p;
  p.home_q_rad = home;
  p.transmission.ratio.setConstant(2.0);
  return p;
}

// What the velocity guard allows a joint per tick, and the follow path's share of it.
double guard_step(const KinematicModel& m, const ControllerParams& p, int j) {
  return m.limits[static_cast<std::size_t>(j)].velocity_rad_s * p.safety.velocity_limit_scale *
         p.period_s;
}

struct JumpRun {
  int ticks_to_converge{-1};  // -1: never
  ControllerStatus worst{Progress::kOk};
  double largest_share{0.0};  // the largest joint step over what the velocity guard allows
  JointVector q_final{JointVector::Zero()};
};

// Follows a master that stands still for 10 ticks, then stands at `jump` (the same pose moved):
// the motors do what they are told. Converged: the goal is the IK's answer for the jumped target.
JumpRun follow_jump(const KinematicModel& m, const ControllerParams& p,
                    const Eigen::Isometry3d& jump, const JointVector& q_expected) {
  Controller c(m, p);
  EXPECT_TRUE(c.hold(c.transmission().motor_from_joint(p.home_q_rad)));
  EXPECT_TRUE(c.follow());
  ControllerInput in;
  in.master.valid = true;
  ControllerOutput out;
  in.motor_position_rad = c.transmission().motor_from_joint(p.home_q_rad);
  JumpRun run;
  JointVector q_last = p.home_q_rad;
  for (int k = 0; k < kMaxTicks; ++k) {
    in.time_s = k * kDt;
    in.master.stamp_s = in.time_s;
    in.master.pose = k < 10 ? Eigen::Isometry3d::Identity() : jump;
    const ControllerStatus st = c.update(in, out);
    if (st != Progress::kOk) {
      run.worst = st;
      break;
    }
    for (int j = 0; j < kJointCount; ++j) {
      run.largest_share = std::max(run.largest_share,
                                   std::abs(out.q_target_rad[j] - q_last[j]) / guard_step(m, p, j));
    }
    q_last = out.q_target_rad;
    in.motor_position_rad = out.motor_goal_rad;
    if (k >= 10 && (out.q_target_rad - q_expected).cwiseAbs().maxCoeff() < kPoseTol) {
      run.ticks_to_converge = k - 10;
      break;
    }
  }
  run.q_final = q_last;
  return run;
}

Eigen::Isometry3d moved(const Eigen::Vector3d& by_m, const Eigen::Vector3d& turn_rad) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = by_m;
  if (!turn_rad.isZero(0.0)) {
    x.linear() = Eigen::AngleAxisd(turn_rad.norm(), turn_rad.normalized()).toRotationMatrix();
  }
  return x;
}

// The IK's answer for the home pose moved by the master's motion, seeded at home (identity
// registration, unit scales: the slave moves as the master does, about base_link's axes).
bool expected_joints(const KinematicModel& m, const ControllerParams& p,
                     const Eigen::Isometry3d& master, JointVector& q) {
  const InverseKinematics ik(m, p.ik_weights);
  const Eigen::Isometry3d home = ik.kinematics().base_T_tool(p.home_q_rad);
  Eigen::Isometry3d target = home;
  target.translation() += master.translation();
  target.linear() = master.linear() * home.linear();
  return ik.solve(target, p.home_q_rad, q) == IkStatus::kOk;
}

// At sim.yaml's home a millimetre of tool travel takes 10–13 mrad of joint (the wrist keeps the
// orientation), where the velocity guard allows 3.14 mrad a tick: a jump of 0.5 mm asked for
// 6.5 mrad in one tick (joint_velocity_limit), one of 5 mm for the mapping's 2 mm a tick, i.e.
// 26 mrad (step_too_large). Both were faults the controller caused itself.
TEST(ControllerStepLimit, AMasterJumpIsFollowedAtTheGuardsSpeedWithoutAFault) {
  const auto m = test::shipped_asymmetric();
  const ControllerParams p = params_at(test::sim_home());
  const InverseKinematics ik(m, p.ik_weights);
  for (const double jump_m : {0.0005, 0.005}) {
    const Eigen::Isometry3d jump = moved({jump_m, 0.0, 0.0}, Eigen::Vector3d::Zero());
    JointVector q_expected;
    ASSERT_TRUE(expected_joints(m, p, jump, q_expected));
    // The difference shows: the first tick's step, unlimited, exceeds the velocity guard.
    JointVector q_first;
    Eigen::Isometry3d x = ik.kinematics().base_T_tool(p.home_q_rad);
    x.translation().x() += std::min(jump_m, p.mapping.max_translation_step_m);
    ASSERT_EQ(ik.solve(x, p.home_q_rad, q_first), IkStatus::kOk);
    ASSERT_GT((q_first - p.home_q_rad).cwiseAbs().maxCoeff(), 2.0 * guard_step(m, p, 0));

    const JumpRun run = follow_jump(m, p, jump, q_expected);
    EXPECT_EQ(run.worst, Progress::kOk) << jump_m << ": " << to_string(run.worst);
    EXPECT_LE(run.largest_share, 0.9 + 1e-12) << jump_m;  // the adaptive law's margin
    ASSERT_GE(run.ticks_to_converge, 0) << jump_m << ": never reached the jumped target";
    // At 0.9 × 3.14 mrad a tick the joint with the longest way sets the time.
    const double longest = (q_expected - p.home_q_rad).cwiseAbs().maxCoeff();
    EXPECT_NEAR(run.ticks_to_converge, std::ceil(longest / (0.9 * guard_step(m, p, 0))), 3.0)
        << jump_m;
  }
}

TEST(ControllerStepLimit, AJumpBeyondTheStepGuardIsFollowedAtTheStepGuardsShare) {
  const auto m = test::shipped_asymmetric();
  ControllerParams p = params_at(test::sim_home());
  p.max_joint_step_rad = 1e-3;  // below the velocity guard's 3.14 mrad: this one binds
  const Eigen::Isometry3d jump = moved({0.0, 0.002, -0.001}, Eigen::Vector3d::Zero());
  JointVector q_expected;
  ASSERT_TRUE(expected_joints(m, p, jump, q_expected));
  const JumpRun run = follow_jump(m, p, jump, q_expected);
  EXPECT_EQ(run.worst, Progress::kOk) << to_string(run.worst);
  EXPECT_GE(run.ticks_to_converge, 0);
  EXPECT_LE(run.largest_share * guard_step(m, p, 0), 0.9 * p.max_joint_step_rad * (1 + 1e-9));
}

// Seeded random poses inside the workspace and random jumps of up to 8 mm and 0.1 rad: a target
// the joints reach within the catch-up time (0.1 s at 0.9 × the guard) is reached on the IK's
// solution seeded where following began, every step accepted and within 0.9 × the guard, i.e.
// limiting the step never makes the selection change branch; a target much further is a step fault.
TEST(ControllerStepLimit, RandomJumpsConvergeOnTheSameIkBranchWithinTheGuards) {
  const auto m = test::shipped_asymmetric();
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int converged = 0;
  int too_far = 0;
  for (int trial = 0; trial < 80; ++trial) {
    JointVector home = test::sim_home();
    for (int j = 0; j < kJointCount; ++j) home[j] += 0.5 * unit(rng);
    if (std::abs(home[4]) < 0.2) continue;  // away from the wrist singularity (θ5 = 0)
    const ControllerParams p = params_at(home);
    const Eigen::Isometry3d jump = moved(0.008 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)),
                                         0.1 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    JointVector q_expected;
    if (!expected_joints(m, p, jump, q_expected)) continue;  // outside the reach or the limits
    const double catch_up_rad = 0.1 * 0.9 * m.limits[0].velocity_rad_s;
    const double distance = (q_expected - home).cwiseAbs().maxCoeff();
    const JumpRun run = follow_jump(m, p, jump, q_expected);
    ASSERT_LE(run.largest_share, 0.9 + 1e-12) << "trial " << trial;
    ASSERT_TRUE(run.q_final.allFinite());
    if (distance < 0.8 * catch_up_rad) {
      ASSERT_EQ(run.worst, Progress::kOk) << "trial " << trial << ": " << to_string(run.worst);
      ASSERT_GE(run.ticks_to_converge, 0)
          << "trial " << trial << ": ended at " << run.q_final.transpose() << ", expected "
          << q_expected.transpose();
      ++converged;
    } else if (distance > 1.2 * catch_up_rad) {
      ASSERT_EQ(run.worst, Fault::kStepTooLarge) << "trial " << trial;
      ++too_far;
    }
  }
  EXPECT_GE(converged, 25);  // enough of the trials were reachable and near to mean something
  EXPECT_GE(too_far, 3);     // and some far enough to be refused
}

// Joint 1 of the shipped arm 30 mrad below its upper limit; moving the tool along −y turns it up
// by about 6.8 mrad a millimetre.
ControllerParams near_joint_1_limit(const KinematicModel& m) {
  ControllerParams p = params_at(test::sim_home());
  p.home_q_rad[0] = m.limits[0].upper_rad - 0.03;
  return p;
}

const JointVector kNoConvergence = JointVector::Constant(std::numeric_limits<double>::quiet_NaN());

// The limit shortens steps; it does not make a bad goal good: the position guard still faults a
// goal the limited steps carry over its margin (the step guard on a hold away from the last goal
// is Controller.TheStepGuardRefusesAHoldFarFromTheLastGoal).
TEST(ControllerStepLimit, ThePositionGuardStillFaultsAtTheMargin) {
  const auto m = test::shipped_asymmetric();
  ControllerParams p = near_joint_1_limit(m);
  p.safety.joint_limit_margin_rad = 0.02;  // 2 mm along −y needs 13.6 mrad: over the margin
  const JumpRun run =
      follow_jump(m, p, moved({0.0, -0.002, 0.0}, Eigen::Vector3d::Zero()), kNoConvergence);
  EXPECT_EQ(run.worst, Fault::kJointPositionLimit) << to_string(run.worst);
  EXPECT_LE(run.q_final[0], m.limits[0].upper_rad - p.safety.joint_limit_margin_rad);
  EXPECT_GT(run.q_final[0], p.home_q_rad[0] + 0.005);  // it got there at the guard's speed
}

// 8 mm along −y would take joint 1 past its limit: the IK's selection then answers with another
// branch, half a turn away. Walked there at the guard's speed, the tool would sweep through the
// workspace; it is a step fault instead, with the arm held where the branch changed.
TEST(ControllerStepLimit, AnIkBranchChangeIsAStepFaultNotAWalk) {
  const auto m = test::shipped_asymmetric();
  const ControllerParams p = near_joint_1_limit(m);
  const JumpRun run =
      follow_jump(m, p, moved({0.0, -0.008, 0.0}, Eigen::Vector3d::Zero()), kNoConvergence);
  EXPECT_EQ(run.worst, Fault::kStepTooLarge) << to_string(run.worst);
  EXPECT_LT((run.q_final - p.home_q_rad).cwiseAbs().maxCoeff(), 0.05) << run.q_final.transpose();
  EXPECT_LE(run.q_final[0], m.limits[0].upper_rad);
}

TEST(ControllerStepLimit, ANonFiniteTargetIsRefusedNotShortened) {
  const auto m = test::shipped_asymmetric();
  const ControllerParams p = params_at(test::sim_home());
  Controller c(m, p);
  const JointVector gamma = c.transmission().motor_from_joint(p.home_q_rad);
  ASSERT_TRUE(c.hold(gamma));
  ASSERT_TRUE(c.follow());
  ControllerInput in;
  in.motor_position_rad = gamma;
  in.master.valid = true;
  in.master.pose.translation().x() = std::numeric_limits<double>::quiet_NaN();
  ControllerOutput out;
  const ControllerStatus st = c.update(in, out);
  EXPECT_NE(st, Progress::kOk) << to_string(st);
  EXPECT_EQ(out.motor_goal_rad, gamma);
}

}  // namespace
}  // namespace teleop::core
