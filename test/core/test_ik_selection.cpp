// The selection skips the candidates it can rule out before their wrist or FK check (a joint
// distance alone above the best cost found): its answer must stay the exhaustive selection's,
// the candidate of smallest w_mu·μ + w_nu·ν among all of solve_all's inside the limits.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <teleop/core/ik_tolerances.hpp>
#include <teleop/core/inverse_kinematics.hpp>

#include "test_kinematics_models.hpp"

namespace {

using teleop::JointVector;
namespace core = teleop::core;

// The reference recomputes the cost with its own unwrap and FK: the same candidate to this [rad].
constexpr double kSameCandidate_rad = 1e-12;

/// The exhaustive selection: every candidate unwrapped toward current, kept inside the limits,
/// costed, the first of the smallest cost. False when none is inside the limits.
bool exhaustive(const core::InverseKinematics& ik, const core::IkSelectionWeights& w,
                const Eigen::Isometry3d& target, const JointVector& current, JointVector& best) {
  const core::KinematicModel& m = ik.kinematics().model();
  core::IkSolutions all;
  if (ik.solve_all(target, current, all) != core::IkStatus::kOk) return false;
  double best_cost = std::numeric_limits<double>::infinity();
  bool found = false;
  for (int i = 0; i < all.count; ++i) {
    JointVector q = all.q[static_cast<std::size_t>(i)];
    bool inside = true;
    double sum = 0.0;
    for (int j = 0; j < 6; ++j) {
      const auto& l = m.limits[static_cast<std::size_t>(j)];
      q[j] = current[j] + std::remainder(q[j] - current[j], 2.0 * M_PI);
      if (q[j] > l.upper_rad) q[j] -= 2.0 * M_PI;
      if (q[j] < l.lower_rad) q[j] += 2.0 * M_PI;
      inside = inside && q[j] >= l.lower_rad && q[j] <= l.upper_rad;
      sum += std::pow((q[j] - current[j]) / (l.upper_rad - l.lower_rad), 2);
    }
    if (!inside) continue;
    const Eigen::Isometry3d fk = ik.kinematics().base_T_tool(q);
    const Eigen::Matrix3d d = fk.linear().transpose() * target.linear();
    const double e_r =
        0.5 * Eigen::Vector3d(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1)).norm();
    const double e_p = (fk.translation() - target.translation()).norm();
    const double nu = e_p / core::kIkSelectionPoseUnit_m + e_r / core::kIkSelectionPoseUnit_rad;
    const double cost = w.joint_distance * std::sqrt(sum / 6.0) + w.pose_error * nu;
    if (cost < best_cost) {
      best_cost = cost;
      best = q;
      found = true;
    }
  }
  return found;
}

class IkSelection : public ::testing::TestWithParam<bool> {
 protected:
  core::KinematicModel model_{GetParam() ? teleop::test::asymmetric_model()
                                         : teleop::test::symmetric_model()};
};

TEST_P(IkSelection, PickTheExhaustiveSelectionsCandidate) {
  // Seeds near the answer (a teleoperation step), further off (another branch may be nearer)
  // and near the wrist singularity; weights that make ν negligible, equal, and decisive.
  const core::IkSelectionWeights weights[] = {{1.0, 1.0}, {1.0, 0.0}, {0.0, 1.0}, {1.0, 1e3}};
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (const core::IkSelectionWeights& w : weights) {
    const core::InverseKinematics ik(model_, w);
    for (int n = 0; n < 20000; ++n) {
      JointVector q, current;
      const double spread = n % 3 == 0 ? 0.01 : (n % 3 == 1 ? 0.5 : 3.0);
      for (int j = 0; j < 6; ++j) {
        const auto& l = model_.limits[static_cast<std::size_t>(j)];
        q[j] = 0.5 * (l.lower_rad + l.upper_rad) + 0.5 * (l.upper_rad - l.lower_rad) * u(rng);
        current[j] = q[j] + spread * u(rng);
      }
      if (n % 5 == 0) q[4] = 1e-9 * u(rng);
      const Eigen::Isometry3d target = ik.kinematics().base_T_tool(q);
      JointVector expected;
      JointVector got = JointVector::Constant(NAN);
      const bool any = exhaustive(ik, w, target, current, expected);
      const core::IkStatus status = ik.solve(target, current, got);
      ASSERT_EQ(status == core::IkStatus::kOk, any) << n;
      if (!any) continue;
      ++compared;
      ASSERT_LT((got - expected).cwiseAbs().maxCoeff(), kSameCandidate_rad)
          << n << ": " << got.transpose() << " against " << expected.transpose();
    }
  }
  EXPECT_GT(compared, 60000);  // most seeds have a candidate inside the limits
}

INSTANTIATE_TEST_SUITE_P(BothConfigurations, IkSelection, ::testing::Values(true, false),
                         [](const auto& param_info) {
                           return param_info.param ? "asymmetric" : "symmetric";
                         });

}  // namespace
