#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <teleop/app/report/compliance_statistics.hpp>
#include <teleop/app/report/json_writer.hpp>

namespace teleop::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPhase2Low = 0.2;   // share of the amplitude where phase II is taken to start
constexpr double kPhase2High = 0.8;  // and end (before the top's reversal)

// Least-squares slope of y on x; NaN with fewer than two distinct x.
struct Fit {
  double sx{0.0}, sy{0.0}, sxx{0.0}, sxy{0.0};
  std::size_t n{0};
  void add(double x, double y) {
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++n;
  }
  [[nodiscard]] double slope() const {
    const double den = static_cast<double>(n) * sxx - sx * sx;
    return n >= 2 && den > 0.0 ? (static_cast<double>(n) * sxy - sx * sy) / den : kNaN;
  }
};

}  // namespace

ComplianceStatistics::ComplianceStatistics(const Eigen::Vector3d& axis,
                                           double angular_frequency_rad_s)
    : axis_(axis.normalized()),
      period_s_(angular_frequency_rad_s > 0.0 ? 2.0 * std::numbers::pi / angular_frequency_rad_s
                                              : 0.0) {}

void ComplianceStatistics::add(double time_s, double desired_m,
                               const Eigen::Vector3d& base_p_tool_true_m,
                               const Eigen::Vector3d& base_f_environment_N) {
  if (!std::isfinite(desired_m) || !base_p_tool_true_m.allFinite() ||
      !base_f_environment_N.allFinite()) {
    return;
  }
  if (!started_) {
    started_ = true;
    base_p_zero_ = base_p_tool_true_m;
  }
  time_s_.push_back(time_s);
  desired_m_.push_back(desired_m);
  measured_m_.push_back(axis_.dot(base_p_tool_true_m - base_p_zero_));
  force_N_.push_back(-axis_.dot(base_f_environment_N));  // the push back, against the axis
}

ComplianceSummary ComplianceStatistics::compute() const {
  ComplianceSummary s;
  s.displacement_per_force_m_per_n = s.phase2_slope = kNaN;
  const std::size_t n = time_s_.size();
  if (n < 3 || !(period_s_ > 0.0)) return s;
  std::size_t first = 0;
  while (first < n && time_s_[first] < time_s_.front() + period_s_) ++first;
  if (first + 2 >= n) return s;
  const double amplitude =
      *std::max_element(desired_m_.begin() + static_cast<long>(first), desired_m_.end());
  Fit compliance;
  Fit phase2;
  for (std::size_t i = first; i < n; ++i) {
    const double d = desired_m_[i];
    compliance.add(force_N_[i], d - measured_m_[i]);
    s.max_force_N = std::max(s.max_force_N, force_N_[i]);
    const bool rising = d > desired_m_[i - 1];
    if (rising && d >= kPhase2Low * amplitude && d <= kPhase2High * amplitude) {
      phase2.add(d, measured_m_[i]);
    }
  }
  s.samples = n - first;
  s.displacement_per_force_m_per_n = compliance.slope();
  s.phase2_slope = phase2.slope();
  return s;
}

SummarySection compliance_section(const ComplianceSummary& s) {
  JsonWriter w;
  w.begin_object();
  w.key("displacement_per_force_m_per_n").value(s.displacement_per_force_m_per_n);
  w.key("phase2_slope").value(s.phase2_slope);
  w.key("max_force_N").value(s.max_force_N);
  w.key("samples").value(static_cast<std::uint64_t>(s.samples));
  w.end_object();
  char text[192];
  std::snprintf(text, sizeof text,
                "  compliance: %.3f mm/N (desired - measured over force), phase-II slope %.3f, "
                "max force %.2f N\n",
                s.displacement_per_force_m_per_n * 1e3, s.phase2_slope, s.max_force_N);
  return SummarySection{"compliance", w.str(), text};
}

}  // namespace teleop::app
