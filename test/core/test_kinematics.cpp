// Forward kinematics against positions worked out by hand from Eq. 1–3 of the dental paper,
// and the geometric Jacobian against finite differences of the forward kinematics.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/kinematics.hpp>

#include "test_kinematics_models.hpp"

namespace {

using teleop::JointVector;
using teleop::core::Kinematics;

constexpr double kHandTol_m = 1e-12;            // hand values are exact decimals [m]
constexpr double kJacobianTol = 1e-8;           // central difference, step 1e-6 [m/rad, 1]
constexpr double kFiniteDifferenceStep = 1e-6;  // [rad]

JointVector q_of(double q1, double q2, double q3, double q4, double q5, double q6) {
  JointVector q;
  q << q1, q2, q3, q4, q5, q6;
  return q;
}

// Asymmetric, l0 .100, l2 .0905, l3 .0775, l4 .0975, l5 .07402, l6 .11839 (Table I, metres).
TEST(ForwardKinematics, WristCentreByHandAsymmetric) {
  const Kinematics kin(teleop::test::asymmetric_model());
  // All zero: ρ = l4 + l3, z = l2 + l0.
  EXPECT_TRUE(kin.base_p_wrist(JointVector::Zero())
                  .isApprox(Eigen::Vector3d{0.175, 0.0, 0.1905}, kHandTol_m));
  // θ2 = π/2: ρ = −l2, z = l4 + l3 + l0.
  EXPECT_LT(
      (kin.base_p_wrist(q_of(0, M_PI / 2, 0, 0, 0, 0)) - Eigen::Vector3d{-0.0905, 0, 0.275}).norm(),
      kHandTol_m);
  // θ1 = π/2, θ3 = −π/2: ρ = l3 along y, z = −l4 + l2 + l0.
  EXPECT_LT((kin.base_p_wrist(q_of(M_PI / 2, 0, -M_PI / 2, 0, 0, 0)) -
             Eigen::Vector3d{0.0, 0.0775, 0.093})
                .norm(),
            kHandTol_m);
  // θ1 = π, θ2 = −π/2, θ3 = π/2: ρ = l4 + l2 = .188 mirrored to −x, z = −l3 + l0.
  EXPECT_LT((kin.base_p_wrist(q_of(M_PI, -M_PI / 2, M_PI / 2, 0, 0, 0)) -
             Eigen::Vector3d{-0.188, 0.0, 0.0225})
                .norm(),
            kHandTol_m);
}

TEST(ForwardKinematics, ToolByHandAsymmetric) {
  const Kinematics kin(teleop::test::asymmetric_model());
  // Zero: the last axis along +x, the drill l6 straight down.
  EXPECT_LT((kin.base_T_tool(JointVector::Zero()).translation() -
             Eigen::Vector3d{0.175 + 0.07402, 0.0, 0.1905 - 0.11839})
                .norm(),
            kHandTol_m);
  // θ5 = π/2 turns the last axis down: l5 down, the drill along −x.
  EXPECT_LT((kin.base_T_tool(q_of(0, 0, 0, 0, M_PI / 2, 0)).translation() -
             Eigen::Vector3d{0.175 - 0.11839, 0.0, 0.1905 - 0.07402})
                .norm(),
            kHandTol_m);
  // θ4 = π/2 rolls the drill from −z to +y; θ6 then does not move the tip's distance from O6.
  const Eigen::Vector3d tip = kin.base_T_tool(q_of(0, 0, 0, M_PI / 2, 0, 0)).translation();
  EXPECT_LT((tip - Eigen::Vector3d{0.175 + 0.07402, 0.11839, 0.1905}).norm(), kHandTol_m);
}

TEST(ForwardKinematics, GeneralPoseMatchesEquations1To3) {
  const auto m = teleop::test::asymmetric_model();
  const Kinematics kin(m);
  const double t1 = 0.3, t2 = 0.4, t3 = -0.7;
  const double rho = m.l4_m * std::cos(t2 + t3) + m.l3_m * std::cos(t2) - m.l2_m * std::sin(t2);
  const Eigen::Vector3d expected{
      std::cos(t1) * rho, std::sin(t1) * rho,
      m.l4_m * std::sin(t2 + t3) + m.l3_m * std::sin(t2) + m.l2_m * std::cos(t2) + m.l0_m};
  const JointVector q = q_of(t1, t2, t3, 1.0, -0.5, 2.0);  // the wrist leaves O6 in place
  EXPECT_LT((kin.base_p_wrist(q) - expected).norm(), kHandTol_m);
  // The tool is l5, l6 away from O6 whatever the wrist does.
  EXPECT_NEAR((kin.base_T_tool(q).translation() - expected).norm(), std::hypot(0.07402, 0.11839),
              kHandTol_m);
}

TEST(ForwardKinematics, SymmetricDrillAlongTheArm) {
  const Kinematics kin(teleop::test::symmetric_model());
  // Zero: everything along +x, l3 + l4 + l6 at the joint-2 height.
  EXPECT_LT((kin.base_T_tool(JointVector::Zero()).translation() -
             Eigen::Vector3d{0.0535 + 0.0978 + 0.1784, 0.0, 0.100})
                .norm(),
            kHandTol_m);
  // θ2 = π/2: the arm straight up.
  EXPECT_LT((kin.base_T_tool(q_of(0, M_PI / 2, 0, 0, 0, 0)).translation() -
             Eigen::Vector3d{0.0, 0.0, 0.100 + 0.0535 + 0.0978 + 0.1784})
                .norm(),
            kHandTol_m);
}

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

class JacobianMatchesFiniteDifferences : public ::testing::TestWithParam<bool> {};

TEST_P(JacobianMatchesFiniteDifferences, AtRandomJoints) {
  auto m = GetParam() ? teleop::test::asymmetric_model() : teleop::test::symmetric_model();
  m.axis_sign << 1, -1, 1, -1, 1, -1;  // signs and offsets must carry into the Jacobian
  m.zero_offset_rad << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6;
  const Kinematics kin(m);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 0; n < 200; ++n) {
    JointVector q;
    for (int i = 0; i < 6; ++i) q[i] = u(rng);
    const teleop::Matrix6d j = kin.jacobian(q);
    const Eigen::Isometry3d t0 = kin.base_T_tool(q);
    for (int i = 0; i < 6; ++i) {
      JointVector qp = q, qm = q;
      qp[i] += kFiniteDifferenceStep;
      qm[i] -= kFiniteDifferenceStep;
      const Eigen::Isometry3d tp = kin.base_T_tool(qp), tm = kin.base_T_tool(qm);
      const Eigen::Vector3d v =
          (tp.translation() - tm.translation()) / (2.0 * kFiniteDifferenceStep);
      const Eigen::Vector3d w = (rotation_vector(tp.linear() * t0.linear().transpose()) -
                                 rotation_vector(tm.linear() * t0.linear().transpose())) /
                                (2.0 * kFiniteDifferenceStep);
      EXPECT_LT((j.block<3, 1>(0, i) - v).norm(), kJacobianTol) << "joint " << i;
      EXPECT_LT((j.block<3, 1>(3, i) - w).norm(), kJacobianTol) << "joint " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothConfigurations, JacobianMatchesFiniteDifferences,
                         ::testing::Values(true, false));

}  // namespace
