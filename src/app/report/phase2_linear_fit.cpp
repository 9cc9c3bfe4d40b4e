#include <algorithm>
#include <cmath>
#include <limits>

#include <teleop/app/report/phase2_linear_fit.hpp>

namespace teleop::app {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMinBins = 3;  // two local slopes: a median and a segment
}  // namespace

void Phase2LinearFit::add(double desired_m, double measured_m, bool rising) noexcept {
  if (!rising || !(amplitude_m_ > 0.0) || !std::isfinite(desired_m) || !std::isfinite(measured_m) ||
      std::abs(desired_m) > amplitude_m_) {
    return;
  }
  const double share = (desired_m + amplitude_m_) / (2.0 * amplitude_m_);
  const auto k = std::min(static_cast<std::size_t>(share * kPhase2Bins), kPhase2Bins - 1);
  Sums& b = bins_[k];
  b.x += desired_m;
  b.y += measured_m;
  b.xx += desired_m * desired_m;
  b.xy += desired_m * measured_m;
  ++b.n;
}

Phase2LinearSegment Phase2LinearFit::compute() const noexcept {
  Phase2LinearSegment s{kNaN, kNaN, 0};
  // The rising curve: the non-empty bins' means, in order of desired.
  std::array<std::size_t, kPhase2Bins> used{};
  std::size_t count = 0;
  for (std::size_t k = 0; k < kPhase2Bins; ++k) {
    if (bins_[k].n > 0) used[count++] = k;
  }
  if (count < kMinBins) return s;
  const auto mean_x = [&](std::size_t k) { return bins_[k].x / static_cast<double>(bins_[k].n); };
  const auto mean_y = [&](std::size_t k) { return bins_[k].y / static_cast<double>(bins_[k].n); };
  std::array<double, kPhase2Bins> local{};
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const std::size_t a = used[i], b = used[i + 1];
    const double dx = mean_x(b) - mean_x(a);
    local[i] = dx > 0.0 ? (mean_y(b) - mean_y(a)) / dx : 0.0;
  }
  // The scale a flat slope is measured against: the upper half's, where phase II runs.
  std::array<double, kPhase2Bins> sorted{};
  std::size_t slopes = 0;
  for (std::size_t i = 0; i + 1 < count; ++i) {
    if (mean_x(used[i]) >= 0.0) sorted[slopes++] = local[i];
  }
  if (slopes == 0) return s;
  std::sort(sorted.begin(), sorted.begin() + static_cast<long>(slopes));
  const double median =
      slopes % 2 == 1 ? sorted[slopes / 2] : 0.5 * (sorted[slopes / 2 - 1] + sorted[slopes / 2]);
  if (!(median > 0.0)) return s;
  // The dead zone: the last flat local slope in the lower half ends it.
  std::size_t first = 0;
  for (std::size_t i = 0; i + 1 < count; ++i) {
    if (mean_x(used[i + 1]) > 0.0) break;
    if (local[i] < kDeadZoneSlopeShare * median) first = i + 1;
  }
  Sums fit;
  for (std::size_t i = first; i < count; ++i) {
    const Sums& b = bins_[used[i]];
    fit.x += b.x;
    fit.y += b.y;
    fit.xx += b.xx;
    fit.xy += b.xy;
    fit.n += b.n;
  }
  const auto n = static_cast<double>(fit.n);
  const double den = n * fit.xx - fit.x * fit.x;
  if (fit.n < 2 || !(den > 0.0)) return s;
  s.slope = (n * fit.xy - fit.x * fit.y) / den;
  s.start_m = -amplitude_m_ + 2.0 * amplitude_m_ * static_cast<double>(used[first]) /
                                  static_cast<double>(kPhase2Bins);
  s.samples = fit.n;
  return s;
}

}  // namespace teleop::app
