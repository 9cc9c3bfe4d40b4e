#include <algorithm>
#include <cmath>
#include <cstdio>

#include <teleop/app/report/joint_tracking_statistics.hpp>
#include <teleop/app/report/json_writer.hpp>

namespace teleop::app {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double p2p(const std::vector<double>& e, std::size_t i0, std::size_t i1) {
  if (i0 >= i1) return kNaN;
  const auto [lo, hi] =
      std::minmax_element(e.begin() + static_cast<long>(i0), e.begin() + static_cast<long>(i1));
  return *hi - *lo;
}

}  // namespace

void JointTrackingStatistics::add(double time_s, double reference_rad, double true_rad) {
  if (std::isnan(start_s_)) start_s_ = time_s;
  if (time_s - start_s_ < params_.settle_s) return;
  const double e = true_rad - reference_rad;
  if (!std::isfinite(e)) return;
  time_s_.push_back(time_s);
  error_rad_.push_back(e);
}

JointTrackingSummary JointTrackingStatistics::compute() const {
  JointTrackingSummary s;
  s.joint = params_.joint + 1;
  s.samples = error_rad_.size();
  if (error_rad_.empty()) {
    s.p2p_error_rad = s.mse_rad2 = s.max_abs_error_rad = kNaN;
    s.p2p_before_rad = s.p2p_after_rad = s.recovery_s = kNaN;
    return s;
  }
  double sum2 = 0.0;
  for (const double e : error_rad_) {
    sum2 += e * e;
    s.max_abs_error_rad = std::max(s.max_abs_error_rad, std::abs(e));
  }
  s.mse_rad2 = sum2 / static_cast<double>(error_rad_.size());
  s.p2p_error_rad = p2p(error_rad_, 0, error_rad_.size());

  const double change = params_.change_s;
  const auto at = [&](double t) {
    return static_cast<std::size_t>(std::lower_bound(time_s_.begin(), time_s_.end(), t) -
                                    time_s_.begin());
  };
  const std::size_t i_change = at(change);
  s.changed = std::isfinite(change) && i_change > 0 && i_change < error_rad_.size();
  if (!s.changed) {
    s.p2p_before_rad = s.p2p_after_rad = s.recovery_s = kNaN;
    return s;
  }
  s.p2p_before_rad = p2p(error_rad_, 0, i_change);
  s.p2p_after_rad = p2p(error_rad_, at(change + params_.recovery_window_s), error_rad_.size());
  // The tail's peak-to-peak only shrinks as its start moves on: walk back from the end and keep
  // the earliest start that is still within tolerance.
  const double limit = (1.0 + params_.recovery_tolerance) * s.p2p_before_rad;
  double lo = error_rad_.back();
  double hi = lo;
  s.recovery_s = kNaN;
  for (std::size_t i = error_rad_.size(); i-- > i_change;) {
    lo = std::min(lo, error_rad_[i]);
    hi = std::max(hi, error_rad_[i]);
    if (hi - lo > limit) break;
    s.recovery_s = time_s_[i] - change;
  }
  // A short tail holds only part of the master's cycle and is always "within tolerance".
  if (std::isfinite(s.recovery_s) &&
      time_s_.back() - (change + s.recovery_s) < params_.recovery_min_tail_s) {
    s.recovery_s = kNaN;
  }
  return s;
}

SummarySection joint_tracking_section(const JointTrackingSummary& s) {
  JsonWriter w;
  w.begin_object();
  w.key("joint").value(static_cast<std::int64_t>(s.joint));
  w.key("p2p_error_rad").value(s.p2p_error_rad);
  w.key("mse_rad2").value(s.mse_rad2);
  w.key("max_abs_error_rad").value(s.max_abs_error_rad);
  if (s.changed) {
    w.key("p2p_before_change_rad").value(s.p2p_before_rad);
    w.key("p2p_after_change_rad").value(s.p2p_after_rad);
    w.key("recovery_s").value(s.recovery_s);
  }
  w.key("samples").value(static_cast<std::uint64_t>(s.samples));
  w.end_object();

  char text[256];
  int n = std::snprintf(text, sizeof text,
                        "  joint_tracking: joint %d, p2p error %.4f rad, mse %.3g rad^2\n", s.joint,
                        s.p2p_error_rad, s.mse_rad2);
  if (s.changed && n > 0 && static_cast<std::size_t>(n) < sizeof text) {
    std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n),
                  "  joint_tracking: p2p %.4f rad before the bend change, %.4f rad after, back "
                  "within tolerance after %.2f s\n",
                  s.p2p_before_rad, s.p2p_after_rad, s.recovery_s);
  }
  return SummarySection{"joint_tracking", w.str(), text};
}

}  // namespace teleop::app
