#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <teleop/app/tracking_statistics.hpp>

namespace teleop::app {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

TrackingStatistics::TrackingStatistics(const Eigen::Vector3d& axis, double angular_frequency_rad_s,
                                       double motion_threshold_m)
    : axis_(axis.normalized()),
      period_s_(angular_frequency_rad_s > 0.0 ? 2.0 * std::numbers::pi / angular_frequency_rad_s
                                              : 0.0),
      threshold_m_(motion_threshold_m) {}

void TrackingStatistics::add(double time_s, double desired_m,
                             const Eigen::Vector3d& base_p_tool_true_m, bool following) {
  if (!following && !started_) return;
  if (!std::isfinite(desired_m) || !base_p_tool_true_m.allFinite()) return;
  if (!started_) {
    started_ = true;
    base_p_zero_ = base_p_tool_true_m;
    desired_zero_m_ = desired_m;
  }
  time_s_.push_back(time_s);
  desired_m_.push_back(desired_m - desired_zero_m_);
  measured_m_.push_back(axis_.dot(base_p_tool_true_m - base_p_zero_));
}

TrackingSummary TrackingStatistics::compute() const {
  TrackingSummary s;
  s.axis = axis_;
  s.peak_error_m = s.reversal_dead_input_m = kNaN;
  s.mean_abs_error_m = s.rms_error_m = s.max_abs_error_m = s.p2p_error_m = kNaN;
  const std::size_t n = time_s_.size();
  if (n < 3 || !(period_s_ > 0.0)) return s;
  const double t_steady = time_s_.front() + period_s_;
  std::size_t first = 0;
  while (first < n && time_s_[first] < t_steady) ++first;
  if (first + 2 >= n) return s;

  double sum_abs = 0.0;
  double sum_sq = 0.0;
  double e_min = std::numeric_limits<double>::infinity();
  double e_max = -e_min;
  for (std::size_t i = first; i < n; ++i) {
    const double e = desired_m_[i] - measured_m_[i];
    sum_abs += std::abs(e);
    sum_sq += e * e;
    e_min = std::min(e_min, e);
    e_max = std::max(e_max, e);
  }
  s.samples = n - first;
  const auto count = static_cast<double>(s.samples);
  s.mean_abs_error_m = sum_abs / count;
  s.rms_error_m = std::sqrt(sum_sq / count);
  s.max_abs_error_m = std::max(std::abs(e_min), std::abs(e_max));
  s.p2p_error_m = e_max - e_min;

  double peak_sum = 0.0;
  double dead_sum = 0.0;
  for (std::size_t i = first; i + 1 < n; ++i) {
    const double d = desired_m_[i];
    const bool top = d > desired_m_[i - 1] && d >= desired_m_[i + 1];
    const bool bottom = d < desired_m_[i - 1] && d <= desired_m_[i + 1];
    if (!top && !bottom) continue;
    peak_sum += std::abs(d - measured_m_[i]);
    ++s.extremes;
    if (!top) continue;
    // Phase III: the measured holds (or still creeps up) after the top; it has reversed once it
    // is threshold below its highest since the top. Scored only if that happens in this cycle.
    double m_peak = measured_m_[i];
    for (std::size_t j = i + 1; j < n && time_s_[j] < time_s_[i] + 0.5 * period_s_; ++j) {
      m_peak = std::max(m_peak, measured_m_[j]);
      if (measured_m_[j] < m_peak - threshold_m_) {
        dead_sum += d - desired_m_[j];
        ++s.reversals;
        break;
      }
    }
  }
  if (s.extremes > 0) s.peak_error_m = peak_sum / s.extremes;
  if (s.reversals > 0) s.reversal_dead_input_m = dead_sum / s.reversals;
  return s;
}

}  // namespace teleop::app
