// The analytic IK's statuses, its selection (Fig. 3 of the dental paper) and its continuity
// through the wrist singularity and across ±π, on hand-built models with Table I's lengths.
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/ik_tolerances.hpp>
#include <teleop/core/inverse_kinematics.hpp>

#include "test_kinematics_models.hpp"

namespace {

using teleop::JointVector;
using teleop::core::IkSolutions;
using teleop::core::IkStatus;
using teleop::core::InverseKinematics;
using teleop::core::KinematicModel;

constexpr double kTrackTol_rad = 1e-9;  // the selected joints follow an exact path to this [rad]

JointVector q_of(double q1, double q2, double q3, double q4, double q5, double q6) {
  JointVector q;
  q << q1, q2, q3, q4, q5, q6;
  return q;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& r) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r.toRotationMatrix();  // no normalisation: a non-unit quaternion stays visible
  t.translation() = p;
  return t;
}

class Ik : public ::testing::TestWithParam<bool> {
 protected:
  KinematicModel model_{GetParam() ? teleop::test::asymmetric_model()
                                   : teleop::test::symmetric_model()};
  InverseKinematics ik_{model_, {}};
  JointVector home_ = q_of(0.2, 0.5, -1.0, 0.3, 0.8, -0.4);
};

TEST_P(Ik, EightSolutionsAwayFromSingularities) {
  IkSolutions all;
  ASSERT_EQ(ik_.solve_all(ik_.kinematics().base_T_tool(home_), home_, all), IkStatus::kOk);
  EXPECT_EQ(all.count, teleop::core::kMaxIkSolutions);
}

TEST_P(Ik, SelectionReturnsTheCurrentJointsWhenTheTargetStays) {
  std::mt19937_64 rng(5);
  for (int n = 0; n < 5000; ++n) {
    JointVector q;
    for (int i = 0; i < 6; ++i) {
      const auto& l = model_.limits[static_cast<std::size_t>(i)];
      q[i] = std::uniform_real_distribution<double>(l.lower_rad, l.upper_rad)(rng);
    }
    JointVector out;
    ASSERT_EQ(ik_.solve(ik_.kinematics().base_T_tool(q), q, out), IkStatus::kOk);
    EXPECT_LT((out - q).cwiseAbs().maxCoeff(), kTrackTol_rad) << q.transpose();
  }
}

TEST_P(Ik, UnreachableTargetHasItsOwnStatus) {
  const Eigen::Isometry3d far = pose({1.0, 0.0, 0.1}, Eigen::Quaterniond::Identity());
  IkSolutions all;
  JointVector out = home_;
  EXPECT_EQ(ik_.solve_all(far, home_, all), IkStatus::kUnreachable);
  EXPECT_EQ(all.count, 0);
  EXPECT_EQ(ik_.solve(far, home_, out), IkStatus::kUnreachable);
  EXPECT_EQ(out, home_);  // written only on kOk: nothing nearest substituted
  // Just beyond the stretched arm along the tool's own direction.
  Eigen::Isometry3d edge = ik_.kinematics().base_T_tool(q_of(0.0, 0.3, 0.0, 0.0, 0.0, 0.0));
  const Eigen::Isometry3d stretched_wrist =
      pose(ik_.kinematics().base_p_wrist(q_of(0.0, 0.3, 0.0, 0.0, 0.0, 0.0)),
           Eigen::Quaterniond::Identity());
  const Eigen::Vector3d outward =
      (stretched_wrist.translation() - Eigen::Vector3d{0, 0, model_.l0_m}).normalized();
  edge.translation() += 1e-6 * outward;
  if (model_.l2_m == 0.0) {  // only the symmetric arm is stretched at θ3 = 0
    EXPECT_EQ(ik_.solve(edge, home_, out), IkStatus::kUnreachable);
  }
}

TEST_P(Ik, MalformedTargetsAreInvalid) {
  const Eigen::Isometry3d good = ik_.kinematics().base_T_tool(home_);
  const Eigen::Quaterniond r(good.linear());
  JointVector out;
  IkSolutions all;
  Eigen::Isometry3d nan = good;
  nan.translation().x() = std::nan("");
  EXPECT_EQ(ik_.solve(nan, home_, out), IkStatus::kInvalidTarget);
  EXPECT_EQ(ik_.solve_all(nan, home_, all), IkStatus::kInvalidTarget);
  Eigen::Isometry3d inf = good;
  inf.linear()(1, 1) = INFINITY;
  EXPECT_EQ(ik_.solve(inf, home_, out), IkStatus::kInvalidTarget);
  // Non-unit quaternion: 1 % too long is refused, not normalised.
  const Eigen::Quaterniond long_q(1.01 * r.w(), 1.01 * r.x(), 1.01 * r.y(), 1.01 * r.z());
  EXPECT_EQ(ik_.solve(pose(good.translation(), long_q), home_, out), IkStatus::kInvalidTarget);
  // Within the named tolerance it is a rotation.
  const double tiny = 0.1 * teleop::core::kIkOrthonormalityTolerance;
  const Eigen::Quaterniond close_q(r.coeffs() * (1.0 + tiny));
  EXPECT_EQ(ik_.solve(pose(good.translation(), close_q), home_, out), IkStatus::kOk);
  // A reflection is orthonormal but not a rotation.
  Eigen::Isometry3d mirrored = good;
  mirrored.linear().col(2) *= -1.0;
  EXPECT_EQ(ik_.solve(mirrored, home_, out), IkStatus::kInvalidTarget);
  // NaN current joints cannot be unwrapped toward.
  JointVector bad_current = home_;
  bad_current[2] = std::nan("");
  EXPECT_EQ(ik_.solve(good, bad_current, out), IkStatus::kInvalidTarget);
}

TEST_P(Ik, OutsideLimitsWhenOnlyForbiddenSolutionsExist) {
  KinematicModel narrow = model_;
  narrow.limits[1] = {-0.1, 0.1, 3.14, 1.0};  // the shoulder barely moves
  const InverseKinematics ik(narrow, {});
  JointVector out;
  const JointVector q = q_of(0.0, 1.0, -0.5, 0.0, 0.5, 0.0);
  EXPECT_EQ(ik.solve(ik.kinematics().base_T_tool(q), q_of(0, 0, 0, 0, 0.5, 0), out),
            IkStatus::kOutsideLimits);
}

/// Follows a path with solve(), each tick seeded with the previous answer; returns the largest
/// deviation from the path's own joints, skipping samples exactly at θ5 = 0 (there only θ4 + θ6
/// is defined), whose answer goes to *at_singular.
double track(const InverseKinematics& ik, const std::function<JointVector(double)>& path, int steps,
             JointVector* at_singular = nullptr) {
  JointVector current = path(0.0);
  double worst = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const JointVector q = path(static_cast<double>(k) / steps);
    JointVector next;
    EXPECT_EQ(ik.solve(ik.kinematics().base_T_tool(q), current, next), IkStatus::kOk) << k;
    if (q[4] == 0.0) {
      if (at_singular != nullptr) *at_singular = next;
    } else {
      worst = std::max(worst, (next - q).cwiseAbs().maxCoeff());
    }
    current = next;
  }
  return worst;
}

TEST_P(Ik, ContinuousThroughTheWristSingularity) {
  // θ5 goes from +0.3 through exactly 0 (step 200 of 400) to −0.3 while θ4 and θ6 keep moving:
  // the selection must follow the path, never flipping θ4 by π.
  const auto path = [](double t) {
    return q_of(0.1 + 0.2 * t, 0.4, -0.9 + 0.3 * t, 0.5 + 0.4 * t, 0.3 - 0.6 * t, -0.2 + 0.5 * t);
  };
  JointVector at_zero = JointVector::Constant(NAN);
  EXPECT_LT(track(ik_, path, 400, &at_zero), kTrackTol_rad);
  // At θ5 = 0 exactly only θ4 + θ6 is defined: θ4 is kept from the previous tick (0.5 +
  // 0.4·0.4975).
  EXPECT_NEAR(at_zero[3], 0.5 + 0.4 * 199.0 / 400.0, 1e-12);
  EXPECT_NEAR(at_zero[3] + at_zero[5], (0.5 + 0.4 * 0.5) + (-0.2 + 0.5 * 0.5), 1e-9);
}

TEST_P(Ik, StaysAtTheSingularityWithoutSpinning) {
  // Sitting at θ5 = 0 with the target still: the wrist keeps the current θ4, θ6.
  const JointVector q = q_of(0.3, 0.2, -0.6, 1.2, 0.0, -0.7);
  JointVector out;
  ASSERT_EQ(ik_.solve(ik_.kinematics().base_T_tool(q), q, out), IkStatus::kOk);
  EXPECT_LT((out - q).cwiseAbs().maxCoeff(), kTrackTol_rad);
  IkSolutions all;
  ASSERT_EQ(ik_.solve_all(ik_.kinematics().base_T_tool(q), q, all), IkStatus::kOk);
  // The two arm branches with this forearm direction (θ1 and θ1 + π mirrored) are singular and
  // offer one wrist solution each (the flip is the same pose); the other two offer two.
  EXPECT_EQ(all.count, 6);
}

TEST_P(Ik, ContinuousAcrossPlusMinusPi) {
  // Joints 4 and 6 (±270°) roll through ±π; the answer unwraps toward the current joints.
  const auto path = [](double t) {
    return q_of(-0.4 + 0.5 * t, 0.3, -0.8, 2.8 + 1.2 * t, 0.7, -2.7 - 1.3 * t);
  };
  EXPECT_LT(track(ik_, path, 300), kTrackTol_rad);
}

/// True when the straight path a → b stays clear of the arm's own singularities: the wrist
/// centre off joint 1's axis (ρ ≠ 0) and the elbow neither stretched nor folded (θ3 ≠ φ, φ + π,
/// where the two roots of Eq. 6 meet and nearest-joint selection keeps the branch instead).
bool clear_of_arm_singularities(const KinematicModel& m, const JointVector& a,
                                const JointVector& b) {
  const double phi = std::atan2(m.l2_m, m.l3_m);
  for (int k = 0; k <= 100; ++k) {
    const JointVector q = a + (b - a) * (k / 100.0);
    const double rho =
        m.l4_m * std::cos(q[1] + q[2]) + m.l3_m * std::cos(q[1]) - m.l2_m * std::sin(q[1]);
    if (std::abs(rho) < 0.01 || std::abs(std::sin(q[2] - phi)) < 0.05) return false;
  }
  return true;
}

TEST_P(Ik, TracksRandomSmoothPaths) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tracked = 0;
  while (tracked < 50) {
    JointVector a, b;
    for (int i = 0; i < 6; ++i) {
      const auto& l = model_.limits[static_cast<std::size_t>(i)];
      const double mid = 0.5 * (l.lower_rad + l.upper_rad);
      const double half = 0.4 * (l.upper_rad - l.lower_rad);
      a[i] = mid + half * u(rng);
      b[i] = mid + half * u(rng);
    }
    if (!clear_of_arm_singularities(model_, a, b)) continue;
    ++tracked;
    const auto path = [&](double t) { return JointVector(a + t * (b - a)); };
    EXPECT_LT(track(ik_, path, 2000), kTrackTol_rad) << a.transpose() << " -> " << b.transpose();
  }
}

/// Through a stretched elbow the answer stays continuous (and exact), though it may keep its
/// elbow branch rather than follow the path's.
TEST_P(Ik, ContinuousThroughTheStretchedElbow) {
  const double phi = std::atan2(model_.l2_m, model_.l3_m);
  const auto path = [phi](double t) { return q_of(0.2, 0.3, phi + 0.2 - 0.4 * t, 0.4, 0.9, 0.1); };
  JointVector current = path(0.0);
  for (int k = 1; k <= 400; ++k) {
    const Eigen::Isometry3d target = ik_.kinematics().base_T_tool(path(k / 400.0));
    JointVector next;
    ASSERT_EQ(ik_.solve(target, current, next), IkStatus::kOk);
    EXPECT_LT((ik_.kinematics().base_T_tool(next).matrix() - target.matrix()).norm(), 1e-9);
    EXPECT_LT((next - current).cwiseAbs().maxCoeff(), 0.01) << "step " << k;
    current = next;
  }
}

INSTANTIATE_TEST_SUITE_P(BothConfigurations, Ik, ::testing::Values(true, false),
                         [](const auto& param_info) {
                           return param_info.param ? "asymmetric" : "symmetric";
                         });

}  // namespace
