// Solution selection of the dental paper's Fig. 3: reject candidates outside the joint limits
// (each joint first unwrapped by 2π toward the current value), then pick the smallest
// w_mu·μ_i + w_nu·ν_i.
//   μ_i = sqrt(mean_j ((q_ij − q_j) / range_j)²)   joint distance, as a fraction of the range
//   ν_i = e_p / kIkSelectionPoseUnit_m + e_R / kIkSelectionPoseUnit_rad   pose error, ≤ 2e-3
//         for any candidate that passed the FK check (exact solutions have ν ≈ 1e-9 and the
//         joint distance decides, while a numerically poorer candidate is penalised).
//
// The answer is the exhaustive one (every candidate checked by FK, the first of the smallest
// cost), reached with less work: ν ≥ 0, so w_mu·μ over the joints known so far bounds a
// candidate's cost from below, and a candidate (or an arm branch, before its wrist is solved)
// whose bound already exceeds the best cost found is skipped. The candidates are visited nearest
// first, so the FK check usually runs once.
#include <algorithm>
#include <cmath>
#include <limits>

#include <teleop/core/ik_tolerances.hpp>
#include <teleop/core/inverse_kinematics.hpp>

#include "ik_candidates.hpp"

namespace teleop::core {
namespace {

/// Σ_j ((q_j − current_j) / range_j)² over the first `joints` joints, summed in joint order (so
/// the sum over all of them is μ's, to the bit).
double distance_sum(const KinematicModel& m, const JointVector& q, const JointVector& current,
                    int joints) noexcept {
  double sum = 0.0;
  for (int j = 0; j < joints; ++j) {
    const JointLimits& lim = m.limits[static_cast<std::size_t>(j)];
    const double d = (q[j] - current[j]) / (lim.upper_rad - lim.lower_rad);
    sum += d * d;
  }
  return sum;
}

/// Indices 0..n−1 ordered by key, ties in index order.
template <std::size_t N>
std::array<int, N> nearest_first(const std::array<double, N>& key, int n) noexcept {
  std::array<int, N> order{};
  for (int i = 0; i < n; ++i) {
    int k = i;
    for (; k > 0 && key[static_cast<std::size_t>(order[static_cast<std::size_t>(k - 1)])] >
                        key[static_cast<std::size_t>(i)];
         --k) {
      order[static_cast<std::size_t>(k)] = order[static_cast<std::size_t>(k - 1)];
    }
    order[static_cast<std::size_t>(k)] = i;
  }
  return order;
}

class Selection {
 public:
  Selection(const KinematicModel& m, const IkSelectionWeights& w)
      : m_(m),
        w_(w),
        // With a negative (or NaN) weight, ν ≥ 0 bounds nothing: every candidate is checked.
        prunes_(w.joint_distance >= 0.0 && w.pose_error >= 0.0) {}

  /// Whether a candidate whose first joints sum to `partial` can still beat the best.
  [[nodiscard]] bool may_win(double partial) const noexcept {
    return !prunes_ || !(w_.joint_distance * std::sqrt(partial / kJointCount) > best_cost_);
  }

  /// A candidate of enumeration order `order`, with its distance sum over all joints.
  void offer(const JointVector& q, double sum, const closed_form::ArmPose& arm,
             const Eigen::Isometry3d& base_T_tool, int order) noexcept {
    double e_p = 0.0, e_r = 0.0;
    if (!detail::passes_fk_check(m_, arm, q, base_T_tool, e_p, e_r)) return;
    passed_ = true;
    const double mu = std::sqrt(sum / kJointCount);
    const double nu = e_p / kIkSelectionPoseUnit_m + e_r / kIkSelectionPoseUnit_rad;
    const double cost = w_.joint_distance * mu + w_.pose_error * nu;
    if (cost < best_cost_ || (best_order_ >= 0 && cost == best_cost_ && order < best_order_)) {
      best_cost_ = cost;
      best_order_ = order;
      best_ = q;
    }
  }

  [[nodiscard]] bool passed() const noexcept { return passed_; }
  [[nodiscard]] bool found() const noexcept { return best_order_ >= 0; }
  [[nodiscard]] const JointVector& best() const noexcept { return best_; }

 private:
  const KinematicModel& m_;
  const IkSelectionWeights& w_;
  bool prunes_;
  bool passed_{false};
  double best_cost_{std::numeric_limits<double>::infinity()};
  int best_order_{-1};
  JointVector best_{JointVector::Zero()};
};

}  // namespace

IkStatus InverseKinematics::solve(const Eigen::Isometry3d& base_T_tool,
                                  const JointVector& q_current, JointVector& q_out) const noexcept {
  if (!q_current.allFinite()) return IkStatus::kInvalidTarget;
  const KinematicModel& m = kinematics_.model();
  detail::ArmSolutions arms;
  const IkStatus status =
      detail::arm_solutions(m, elbow_phi_rad_, base_T_tool, q_current, &q_current, arms);
  if (status != IkStatus::kOk) return status;

  Selection selection(m, weights_);
  std::array<double, detail::kMaxArmSolutions> arm_sum{};
  for (int a = 0; a < arms.count; ++a) {
    arm_sum[static_cast<std::size_t>(a)] =
        distance_sum(m, arms.arm[static_cast<std::size_t>(a)].q, q_current, 3);
  }
  const auto arm_order = nearest_first(arm_sum, arms.count);
  for (int i = 0; i < arms.count; ++i) {
    const auto a = static_cast<std::size_t>(arm_order[static_cast<std::size_t>(i)]);
    if (!selection.may_win(arm_sum[a])) break;  // the later arms are further still
    const detail::ArmCandidate& arm = arms.arm[a];
    detail::WristSolutions wrist;
    const int n = detail::wrist_solutions(m, arm, &q_current, arms, wrist);
    std::array<double, 2> sum5{};  // over joints 1–5: a bound before joint 6's atan2
    for (int w = 0; w < n; ++w) {
      sum5[static_cast<std::size_t>(w)] =
          distance_sum(m, wrist.q[static_cast<std::size_t>(w)], q_current, kJointCount - 1);
    }
    const auto wrist_order = nearest_first(sum5, n);
    closed_form::ArmPose arm_pose;  // the arm part of FK, shared by both wrist branches
    bool have_arm_pose = false;
    for (int k = 0; k < n; ++k) {
      const int w = wrist_order[static_cast<std::size_t>(k)];
      const JointVector& q = wrist.q[static_cast<std::size_t>(w)];
      if (!selection.may_win(sum5[static_cast<std::size_t>(w)])) break;
      if (!detail::complete_wrist(m, &q_current, arms, wrist, w)) continue;
      const double sum = distance_sum(m, q, q_current, kJointCount);
      if (!selection.may_win(sum)) continue;
      if (!have_arm_pose) arm_pose = detail::arm_of(m, arm.q);
      have_arm_pose = true;
      selection.offer(q, sum, arm_pose, base_T_tool, 2 * arm.order + w);
    }
  }
  if (!selection.passed()) {
    return arms.rejected_by_limits ? IkStatus::kOutsideLimits : IkStatus::kUnreachable;
  }
  if (!selection.found()) return IkStatus::kOutsideLimits;
  q_out = selection.best();
  return IkStatus::kOk;
}

}  // namespace teleop::core
