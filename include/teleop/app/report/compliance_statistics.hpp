#pragma once
// Scores an impedance run (the dental paper's Fig. 7(e-f)) off the loop thread, from the same
// samples as the tracking statistics plus the contact force along the axis (the environment's
// push, from the plant's ground truth). Over the cycles after the first:
//   displacement_per_force_m_per_n  least-squares slope of (desired − measured) against the
//                                   force: the compliance of Fig. 7(f)
//   phase2_slope                    least-squares slope of measured against desired on the rising
//                                   half with 0.2·A ≤ desired ≤ 0.8·A (A its largest value):
//                                   phase II of Fig. 7(e), past phase I's slack
// NaN when there is nothing to fit.

#include <cstddef>
#include <vector>

#include <teleop/app/report/run_summary.hpp>
#include <teleop/core/types.hpp>

namespace teleop::app {

struct ComplianceSummary {
  double displacement_per_force_m_per_n{0.0};  ///< slope of (desired − measured) over F [m/N]
  double phase2_slope{0.0};                    ///< slope of measured over desired in phase II
  double max_force_N{0.0};                     ///< largest contact force scored [N]
  std::size_t samples{0};                      ///< samples scored
};

class ComplianceStatistics {
 public:
  /// axis: the reference's direction in base_link; angular_frequency_rad_s: its ω.
  ComplianceStatistics(const Eigen::Vector3d& axis, double angular_frequency_rad_s);

  /// One sample while following: the desired displacement [m], the tool's true position [m] and
  /// the environment's force on it [N], both in base_link; the first sets the zeros.
  void add(double time_s, double desired_m, const Eigen::Vector3d& base_p_tool_true_m,
           const Eigen::Vector3d& base_f_environment_N);
  [[nodiscard]] ComplianceSummary compute() const;

 private:
  Eigen::Vector3d axis_;
  double period_s_;
  bool started_{false};
  Eigen::Vector3d base_p_zero_{Eigen::Vector3d::Zero()};
  std::vector<double> time_s_;
  std::vector<double> desired_m_;
  std::vector<double> measured_m_;
  std::vector<double> force_N_;
};

[[nodiscard]] SummarySection compliance_section(const ComplianceSummary& s);

}  // namespace teleop::app
