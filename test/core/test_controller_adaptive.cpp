// The adaptive law inside the controller step: the joint-space drive (held while disabled or
// clutched), one tick against the law's equations on displacements from where following began,
// the joint mask, missing feedback, the command saturated inside the step guard and the velocity
// limit, and seeded random feedback.

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/controller.hpp>
#include <teleop/model/urdf_loader.hpp>

namespace teleop::core {
namespace {

constexpr double kTol = 1e-12;  // [rad] the same arithmetic, one rounding apart at most
constexpr double kDt = 0.001;   // [s] 1 kHz

KinematicModel asymmetric() {
  return model::load_urdf(std::string(TELEOP_SOURCE_DIR) + "/urdf/dental_asymmetric.urdf");
}

JointVector home() {
  JointVector q;
  q << 0.1, -0.2, 0.3, 0.0, 0.7, -0.1;
  return q;
}

ControllerParams joint_space(CompensationMode mode) {
  ControllerParams p;
  p.home_q_rad = home();
  p.transmission.ratio.setConstant(2.0);
  p.master_space = MasterSpace::kJoint;
  p.master_joint = 2;
  p.compensation_mode = mode;
  return p;
}

// Holds at the home joints and starts following there: the law's origin is home().
void start_following(Controller& c) {
  ASSERT_TRUE(c.hold(c.transmission().motor_from_joint(home())));
  ASSERT_TRUE(c.follow());
}

ControllerInput at(double t, double joint_rad, const JointVector& output, bool valid = true) {
  ControllerInput in;
  in.time_s = t;
  in.motor_position_rad = JointVector::Zero();
  in.master.stamp_s = t;
  in.master.valid = true;
  in.master.joint_rad = joint_rad;
  in.output_position_rad = output;
  in.output_valid = valid;
  return in;
}

TEST(ControllerAdaptive, JointSpaceDrivesOneJointAndHoldsTheOthers) {
  const auto m = asymmetric();
  Controller c(m, joint_space(CompensationMode::kNone));
  start_following(c);
  ControllerOutput out;
  ASSERT_EQ(c.update(at(kDt, 0.002, home()), out), Progress::kOk);
  JointVector expected = home();
  expected[2] += 0.002;  // inside the URDF speed (3.14 mrad a tick)
  EXPECT_TRUE(out.q_target_rad.isApprox(expected, kTol));
  EXPECT_EQ(out.q_reference_rad, out.q_target_rad);  // no law: the reference is sent
  EXPECT_EQ(out.adaptive_active, 0);
  EXPECT_TRUE(out.motor_goal_rad.isApprox(c.transmission().motor_from_joint(expected), kTol));
  // The target pose is where those joints put the tool.
  EXPECT_TRUE(out.base_T_tool_target.isApprox(c.ik().kinematics().base_T_tool(expected), kTol));
}

// The operator's disable (or the master's enable released) and the clutch hold the driven joint
// in joint space too; engaged again, the drive continues from there with the master's increments.
TEST(ControllerAdaptive, JointSpaceHoldsWhileDisabledOrClutchedAndResumesWithoutAJump) {
  const auto m = asymmetric();
  for (const bool by_clutch : {false, true}) {
    Controller c(m, joint_space(CompensationMode::kNone));
    start_following(c);
    ControllerOutput out;
    int n = 1;
    for (; n <= 5; ++n) ASSERT_EQ(c.update(at(n * kDt, 0.001 * n, home()), out), Progress::kOk);
    const double held = out.q_target_rad[2];
    EXPECT_NEAR(held, home()[2] + 0.005, kTol);
    for (; n <= 15; ++n) {  // the master goes on to 15 mrad meanwhile
      ControllerInput in = at(n * kDt, 0.001 * n, home());
      in.master.clutch = by_clutch;
      in.master.enabled = by_clutch;
      ASSERT_EQ(c.update(in, out), Progress::kOk);
      EXPECT_EQ(out.q_target_rad[2], held) << n;
      EXPECT_EQ(out.mapping_flags, by_clutch ? kMappingClutched : kMappingDisabled);
    }
    ASSERT_EQ(c.update(at(n * kDt, 0.001 * n, home()), out), Progress::kOk);
    EXPECT_EQ(out.mapping_flags, kMappingReanchored);
    EXPECT_NEAR(out.q_target_rad[2], held, kTol);  // engaged again where it stood
    ++n;
    ASSERT_EQ(c.update(at(n * kDt, 0.001 * n, home()), out), Progress::kOk);
    EXPECT_NEAR(out.q_target_rad[2], held + 0.001, kTol);  // and the increments count from there
  }
}

TEST(ControllerAdaptive, OneTickFollowsTheLawOnDisplacementsFromTheAnchor) {
  const auto m = asymmetric();
  const ControllerParams p = joint_space(CompensationMode::kAdaptive);
  Controller c(m, p);
  start_following(c);
  JointVector y = home();
  y[2] += 0.0012;  // the output 1.2 mrad ahead of where following began
  ControllerOutput out;
  ASSERT_EQ(c.update(at(kDt, 0.001, y), out), Progress::kOk);
  // y_r = 0.001, e = y − y_r = 0.0002, ∫e = e·dt, ω = e + α∫e, D̂(0) = 0, χ̂(0) = 1:
  // u = y_r − k·ω (design: ū = y_r − k·ω − sgn(ω)·D̂, u = χ̂·ū; ė dropped).
  const double e = 0.0002;
  const double omega = e + p.adaptive.alpha * e * kDt;
  const double u = 0.001 - p.adaptive.k * omega;
  EXPECT_NEAR(out.q_reference_rad[2], home()[2] + 0.001, kTol);
  EXPECT_NEAR(out.q_target_rad[2], home()[2] + u, kTol);
  EXPECT_NEAR(out.adaptive_chi[2], 1.0 - p.adaptive.delta1 * 0.001 * omega * kDt, kTol);
  EXPECT_NEAR(out.adaptive_disturbance_rad[2], p.adaptive.delta2 * omega * kDt, kTol);
  // Every joint runs the law by default: the held ones see y = y_r = 0 and stay.
  EXPECT_EQ(out.adaptive_active, 0b111111);
  EXPECT_NEAR(out.q_target_rad[0], home()[0], kTol);
}

TEST(ControllerAdaptive, TheMaskAndMissingFeedbackLeaveTheReference) {
  const auto m = asymmetric();
  ControllerParams p = joint_space(CompensationMode::kAdaptive);
  p.adaptive_joints = {true, true, false, true, true, true};  // not the driven joint
  Controller c(m, p);
  start_following(c);
  JointVector y = home();
  y[2] += 0.05;
  ControllerOutput out;
  ASSERT_EQ(c.update(at(kDt, 0.001, y), out), Progress::kOk);
  EXPECT_EQ(out.q_target_rad[2], out.q_reference_rad[2]);
  EXPECT_EQ(out.adaptive_active & 0b100, 0);

  // A failed encoder read, or one joint without a reading: the reference, nothing learnt.
  p.adaptive_joints.fill(true);
  Controller d(m, p);
  start_following(d);
  ASSERT_EQ(d.update(at(kDt, 0.001, y, false), out), Progress::kOk);
  EXPECT_EQ(out.adaptive_active, 0);
  EXPECT_EQ(out.q_target_rad, out.q_reference_rad);
  y[2] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_EQ(d.update(at(2 * kDt, 0.002, y), out), Progress::kOk);
  EXPECT_EQ(out.adaptive_active, 0b111011);
  EXPECT_EQ(out.q_target_rad[2], out.q_reference_rad[2]);
  EXPECT_EQ(out.adaptive_chi[2], p.adaptive.chi_initial);
  EXPECT_EQ(out.adaptive_disturbance_rad[2], p.adaptive.disturbance_initial_rad);
}

TEST(ControllerAdaptive, ALargeCorrectionSaturatesInsideTheGuardsInsteadOfFaulting) {
  const auto m = asymmetric();
  const ControllerParams p = joint_space(CompensationMode::kAdaptive);
  Controller c(m, p);
  start_following(c);
  JointVector y = home();
  y[2] -= 0.1;  // the output 0.1 rad behind: k·ω asks for 1.5 rad at once
  ControllerOutput out;
  // The URDF allows 3.14 rad/s (3.14 mrad a tick), the step guard 10 mrad: 0.9 × the smaller.
  const double step = 0.9 * std::min(p.max_joint_step_rad, m.limits[2].velocity_rad_s *
                                                               p.safety.velocity_limit_scale * kDt);
  double last = home()[2];
  for (int n = 1; n <= 20; ++n) {
    ASSERT_EQ(c.update(at(n * kDt, 0.0, y), out), Progress::kOk) << n;
    EXPECT_NEAR(out.q_target_rad[2] - last, step, kTol) << n;
    last = out.q_target_rad[2];
  }
}

TEST(ControllerAdaptive, CartesianModeRunsTheLawOnTheIkResult) {
  const auto m = asymmetric();
  ControllerParams p = joint_space(CompensationMode::kAdaptive);
  p.master_space = MasterSpace::kCartesian;
  Controller c(m, p);
  start_following(c);
  JointVector y = home();
  y[0] += 0.001;
  ControllerInput in = at(kDt, 0.0, y);
  in.master.pose = Eigen::Isometry3d::Identity();  // the anchor: the IK gives home() back
  ControllerOutput out;
  ASSERT_EQ(c.update(in, out), Progress::kOk);
  EXPECT_TRUE(out.q_reference_rad.isApprox(home(), 1e-9));
  EXPECT_EQ(out.adaptive_active, 0b111111);
  EXPECT_LT(out.q_target_rad[0], out.q_reference_rad[0]);  // the output ahead: u pulls back
}

TEST(ControllerAdaptive, SeededRandomFeedbackGivesFiniteGoalsWithinTheGuard) {
  const auto m = asymmetric();
  const ControllerParams p = joint_space(CompensationMode::kAdaptive);
  Controller c(m, p);
  start_following(c);
  std::mt19937_64 rng(20260315);
  std::uniform_real_distribution<double> noise(-0.2, 0.2);
  ControllerOutput out;
  JointVector last = home();
  for (int n = 1; n <= 5000; ++n) {
    const double t = n * kDt;
    const double y_r = 0.3 * std::sin(2.0 * t);
    JointVector y = home();
    y[2] += y_r + noise(rng);
    ASSERT_EQ(c.update(at(t, y_r, y), out), Progress::kOk) << n;
    ASSERT_TRUE(out.motor_goal_rad.allFinite());
    ASSERT_LE((out.q_target_rad - last).cwiseAbs().maxCoeff(), p.max_joint_step_rad);
    ASSERT_GE(out.adaptive_chi[2], p.adaptive.chi_min);
    ASSERT_LE(out.adaptive_chi[2], p.adaptive.chi_max);
    ASSERT_GE(out.adaptive_disturbance_rad[2], 0.0);
    ASSERT_LE(out.adaptive_disturbance_rad[2], p.adaptive.disturbance_max_rad);
    last = out.q_target_rad;
  }
}

TEST(ControllerAdaptive, RefusesParametersNoStepCouldRunWith) {
  const auto m = asymmetric();
  ControllerParams p = joint_space(CompensationMode::kAdaptive);
  p.master_joint = 6;
  EXPECT_THROW(Controller(m, p), std::invalid_argument);
  p.master_joint = 0;
  p.adaptive.chi_min = 0.0;
  EXPECT_THROW(Controller(m, p), std::invalid_argument);
}

}  // namespace
}  // namespace teleop::core
