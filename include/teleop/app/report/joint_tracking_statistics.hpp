#pragma once
// Scores a joint-space run (the cable-conduit paper's single-joint test, Sec. 3, Table 1) off the
// loop thread: the error e = q − y_r of the driven joint, q its true output (the plant's ground
// truth), y_r the joint reference before the adaptive law. From settle_s after following began:
//   p2p_error_rad   max e − min e (the paper's peak-to-peak error)
//   mse_rad2        mean e² (Table 1's mean squared error)
// With a bend change at change_s (plant time), also:
//   p2p_before_rad  max e − min e over [settle, change)
//   p2p_after_rad   max e − min e over [change + recovery_window_s, end)
//   recovery_s      the shortest time r after the change from which the error's peak-to-peak over
//                   [change + r, end) is within tolerance of p2p_before (NaN: never, or only
//                   on a tail shorter than recovery_min_tail_s)
// Samples are kept (one double a tick): the recovery needs the whole tail.

#include <cstddef>
#include <limits>
#include <vector>

#include <teleop/app/report/run_summary.hpp>

namespace teleop::app {

struct JointTrackingParams {
  int joint{0};           ///< the driven joint, from 0
  double settle_s{10.0};  ///< scored from this long after following began [s]
  double change_s{std::numeric_limits<double>::infinity()};  ///< the bend change [s] (∞: none)
  double recovery_window_s{5.0};     ///< p2p_after starts this long after the change [s]
  double recovery_tolerance{0.20};   ///< "back" means within this share of p2p_before [-]
  double recovery_min_tail_s{10.0};  ///< the shortest tail recovery_s is scored on [s]
};

struct JointTrackingSummary {
  int joint{0};                   ///< the driven joint, from 1
  double p2p_error_rad{0.0};      ///< max e − min e from settle_s [rad]
  double mse_rad2{0.0};           ///< mean e² from settle_s [rad²]
  double max_abs_error_rad{0.0};  ///< max |e| from settle_s [rad]
  bool changed{false};            ///< the run had a bend change inside the scored window
  double p2p_before_rad{0.0};     ///< before the change [rad]
  double p2p_after_rad{0.0};      ///< from recovery_window_s after it [rad]
  double recovery_s{0.0};         ///< time after the change to be back within tolerance [s]
  std::size_t samples{0};         ///< samples scored
};

class JointTrackingStatistics {
 public:
  explicit JointTrackingStatistics(const JointTrackingParams& params) : params_(params) {}

  /// One sample while following: time [s], the joint's reference y_r and true output q [rad].
  void add(double time_s, double reference_rad, double true_rad);
  [[nodiscard]] JointTrackingSummary compute() const;

 private:
  JointTrackingParams params_;
  double start_s_{std::numeric_limits<double>::quiet_NaN()};
  std::vector<double> time_s_;
  std::vector<double> error_rad_;
};

[[nodiscard]] SummarySection joint_tracking_section(const JointTrackingSummary& s);

}  // namespace teleop::app
