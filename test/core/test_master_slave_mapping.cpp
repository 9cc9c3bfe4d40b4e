#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/master_slave_mapping.hpp>

namespace teleop::core {
namespace {

constexpr double kTol = 1e-12;       // compositions of exact rotations: rounding only
constexpr double kOrthoTol = 1e-12;  // the target's rotation stays orthonormal

Eigen::Isometry3d slave_home() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0.2, 0.05, 0.15);
  t.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return t;
}

MappingInput at(const Eigen::Vector3d& p, const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity(),
                bool clutch = false) {
  MappingInput in;
  in.engaged = true;
  in.master.valid = true;
  in.master.pose.translation() = p;
  in.master.pose.linear() = r;
  in.master.clutch = clutch;
  return in;
}

MappingParams unlimited() {
  MappingParams p;
  p.max_translation_step_m = 1.0;
  p.max_rotation_step_rad = 3.0;
  return p;
}

TEST(MasterSlaveMapping, EngagingAnywhereDoesNotMoveTheSlave) {
  MasterSlaveMapping m(unlimited());
  m.reset(slave_home());
  MappingOutput out;
  m.update(
      at({0.3, -0.2, 0.1}, Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()).toRotationMatrix()),
      out);
  EXPECT_TRUE(out.base_T_target.isApprox(slave_home(), kTol));
  EXPECT_TRUE((out.flags & kMappingReanchored) != 0);
}

// issue 18: a new sender session (a UDP bridge that restarted, or took over from a silent one)
// re-anchors like a clutch press: its first pose, 10 mm from the last one, does not move the
// slave; its motion from there on does.
TEST(MasterSlaveMapping, ANewMasterSessionReanchorsInsteadOfJumping) {
  MasterSlaveMapping m(unlimited());
  m.reset(slave_home());
  MappingOutput out;
  MappingInput in = at({0.0, 0.0, 0.0});
  in.master.session = 1;
  m.update(in, out);
  in.master.pose.translation().x() = 0.001;
  m.update(in, out);
  const Eigen::Vector3d followed = out.base_T_target.translation();
  EXPECT_NEAR(followed.x(), slave_home().translation().x() + 0.001, kTol);
  in.master.session = 2;
  in.master.pose.translation().x() = 0.011;
  m.update(in, out);
  EXPECT_TRUE((out.flags & kMappingReanchored) != 0);
  EXPECT_TRUE(out.base_T_target.translation().isApprox(followed, kTol));
  in.master.pose.translation().x() = 0.012;
  m.update(in, out);
  EXPECT_NEAR(out.base_T_target.translation().x(), followed.x() + 0.001, kTol);
}

TEST(MasterSlaveMapping, ScalesAndRegistersTheMastersIncrement) {
  MappingParams p = unlimited();
  p.scale_position = 0.5;
  p.scale_rotation = 0.25;
  p.registration = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  MasterSlaveMapping m(p);
  m.reset(slave_home());
  MappingOutput out;
  m.update(at({0.1, 0.1, 0.1}), out);
  const Eigen::Matrix3d dr = Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitX()).toRotationMatrix();
  m.update(at({0.1 + 0.01, 0.1, 0.1}, dr), out);
  // P′ = P′₀ + s_p·R_reg·ΔP: +x on the master is +y on the slave, halved.
  EXPECT_NEAR((out.base_T_target.translation() -
               (slave_home().translation() + Eigen::Vector3d(0, 0.005, 0)))
                  .norm(),
              0.0, kTol);
  // R′ = R_reg·ΔR_s·R_regᵀ·R′₀: a rotation of 0.8 about master x is 0.2 about base y.
  const Eigen::Matrix3d want =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).toRotationMatrix() * slave_home().linear();
  EXPECT_NEAR((out.base_T_target.linear() - want).norm(), 0.0, kTol);
}

// The clutch pressed and the enable (deadman) button released hold the slave the same way.
TEST(MasterSlaveMapping, ClutchOrDisableHoldsTheSlaveAndReleaseReanchorsWithoutAJump) {
  for (const bool by_enable : {false, true}) {
    MasterSlaveMapping m(unlimited());
    m.reset(slave_home());
    MappingOutput out;
    m.update(at({0, 0, 0}), out);
    m.update(at({0.01, 0, 0}), out);
    const Eigen::Vector3d held = out.base_T_target.translation();
    for (int k = 1; k <= 10; ++k) {
      MappingInput in = at({0.01 + 0.01 * k, 0, 0}, Eigen::Matrix3d::Identity(), !by_enable);
      in.master.enabled = !by_enable;
      m.update(in, out);
      EXPECT_EQ(out.flags, by_enable ? kMappingDisabled : kMappingClutched) << by_enable;
      EXPECT_EQ(out.base_T_target.translation(), held);
    }
    m.update(at({0.11, 0, 0}), out);  // released far away: no jump
    EXPECT_NEAR((out.base_T_target.translation() - held).norm(), 0.0, kTol);
    EXPECT_TRUE((out.flags & kMappingReanchored) != 0);
    m.update(at({0.12, 0, 0}), out);  // and the increments count from there
    EXPECT_NEAR((out.base_T_target.translation() - held - Eigen::Vector3d(0.01, 0, 0)).norm(), 0.0,
                kTol);
  }
}

TEST(MasterSlaveMapping, AChangeOfScaleReanchors) {
  MasterSlaveMapping m(unlimited());
  m.reset(slave_home());
  MappingOutput out;
  m.update(at({0, 0, 0}), out);
  m.update(at({0.02, 0, 0}), out);
  const Eigen::Vector3d before = out.base_T_target.translation();
  m.set_scale(0.1, 1.0);
  m.update(at({0.02, 0, 0}), out);
  EXPECT_NEAR((out.base_T_target.translation() - before).norm(), 0.0, kTol);
  m.update(at({0.03, 0, 0}), out);
  EXPECT_NEAR(out.base_T_target.translation().x() - before.x(), 0.001, kTol);
}

TEST(MasterSlaveMapping, StepLimitAndWorkspaceBoxBoundTheTarget) {
  MappingParams p;
  p.max_translation_step_m = 0.001;
  p.max_rotation_step_rad = 0.01;
  p.workspace_min_m = Eigen::Vector3d(0.1, 0.0, 0.1);
  p.workspace_max_m = Eigen::Vector3d(0.21, 0.1, 0.2);
  MasterSlaveMapping m(p);
  m.reset(slave_home());
  MappingOutput out;
  m.update(at({0, 0, 0}), out);
  m.update(at({0.05, 0, 0}, Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix()),
           out);
  EXPECT_TRUE((out.flags & kMappingStepLimited) != 0);
  EXPECT_NEAR(out.base_T_target.translation().x(), 0.201, kTol);
  EXPECT_NEAR(
      Eigen::AngleAxisd(out.base_T_target.linear() * slave_home().linear().transpose()).angle(),
      0.01, 1e-9);
  for (int k = 0; k < 100; ++k) m.update(at({0.05, 0, 0}), out);
  EXPECT_TRUE((out.flags & kMappingWorkspaceLimited) != 0);
  EXPECT_EQ(out.base_T_target.translation().x(), 0.21);
}

TEST(MasterSlaveMapping, RandomWalksStayBoundedContinuousAndOrthonormal) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 0.002);
  std::bernoulli_distribution toggle(0.01);
  MappingParams p;
  p.scale_position = 0.4;
  p.scale_rotation = 0.6;
  p.registration = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  p.workspace_min_m = Eigen::Vector3d(0.15, 0.0, 0.1);
  p.workspace_max_m = Eigen::Vector3d(0.25, 0.1, 0.2);
  MasterSlaveMapping m(p);
  m.reset(slave_home());
  MappingInput in = at({0, 0, 0});
  MappingOutput out;
  Eigen::Isometry3d last = slave_home();
  for (int k = 0; k < 20000; ++k) {
    in.master.pose.translation() += Eigen::Vector3d(n(rng), n(rng), n(rng));
    const Eigen::Vector3d w(n(rng), n(rng), n(rng));
    in.master.pose.linear() =
        Eigen::AngleAxisd(10.0 * w.norm(), w.normalized()).toRotationMatrix() *
        in.master.pose.linear();
    if (toggle(rng)) in.master.clutch = !in.master.clutch;
    if (toggle(rng)) in.engaged = !in.engaged;
    m.update(in, out);
    const Eigen::Isometry3d& t = out.base_T_target;
    ASSERT_TRUE(t.matrix().allFinite());
    ASSERT_LE((t.translation() - last.translation()).norm(), p.max_translation_step_m + kTol);
    ASSERT_LE(Eigen::Quaterniond(last.linear()).angularDistance(Eigen::Quaterniond(t.linear())),
              p.max_rotation_step_rad + 1e-9);
    ASSERT_NEAR((t.linear().transpose() * t.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0,
                kOrthoTol * 100);
    ASSERT_TRUE((t.translation().array() >= p.workspace_min_m.array()).all());
    ASSERT_TRUE((t.translation().array() <= p.workspace_max_m.array()).all());
    last = t;
  }
}

}  // namespace
}  // namespace teleop::core
