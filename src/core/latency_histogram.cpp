#include <algorithm>
#include <cmath>
#include <limits>

#include <teleop/core/latency_histogram.hpp>

namespace teleop::core {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

std::size_t LatencyHistogram::bin_of(double seconds) noexcept {
  const double x = seconds / kMinSeconds;  // in units of the first bin's lower edge
  if (x < 1.0) return kUnderflow;
  int exponent = 0;
  const double mantissa =
      std::frexp(x, &exponent);     // x = mantissa · 2^exponent, mantissa ∈ [0.5, 1)
  const int octave = exponent - 1;  // x ∈ [2^octave, 2^(octave+1))
  if (octave >= kOctaves) return kOverflow;
  // 2·mantissa − 1 ∈ [0, 1) is the position inside the octave.
  auto sub = static_cast<int>((2.0 * mantissa - 1.0) * kSubBins);
  sub = std::min(sub, kSubBins - 1);
  return 1U + static_cast<std::size_t>(octave * kSubBins + sub);
}

double LatencyHistogram::bin_centre(std::size_t bin) noexcept {
  const auto index = static_cast<int>(bin - 1U);
  const int octave = index / kSubBins;
  const int sub = index % kSubBins;
  const double lower = std::ldexp(1.0 + static_cast<double>(sub) / kSubBins, octave);
  const double width = std::ldexp(1.0 / kSubBins, octave);
  return (lower + 0.5 * width) * kMinSeconds;
}

void LatencyHistogram::record(double seconds) noexcept {
  if (!(seconds >= 0.0)) {  // negative or NaN
    ++invalid_;
    return;
  }
  if (count_ == 0) {
    min_ = seconds;
    max_ = seconds;
  } else {
    min_ = std::min(min_, seconds);
    max_ = std::max(max_, seconds);
  }
  ++count_;
  sum_ += seconds;
  ++bins_[bin_of(seconds)];
}

double LatencyHistogram::quantile(double q) const noexcept {
  if (count_ == 0) return kNaN;
  if (std::isnan(q)) return kNaN;
  q = std::clamp(q, 0.0, 1.0);
  if (q == 0.0) return min_;
  if (q == 1.0) return max_;
  // Nearest rank: the smallest sample with at least ceil(q·n) samples at or below it.
  const auto n = static_cast<double>(count_);
  auto rank = static_cast<std::uint64_t>(std::ceil(q * n));
  rank = std::clamp<std::uint64_t>(rank, 1, count_);
  std::uint64_t seen = 0;
  for (std::size_t bin = 0; bin < bins_.size(); ++bin) {
    seen += bins_[bin];
    if (seen < rank) continue;
    if (bin == kUnderflow) return min_;  // below resolution: the smallest sample is the best bound
    if (bin == kOverflow) return max_;
    return std::clamp(bin_centre(bin), min_, max_);
  }
  return max_;
}

double LatencyHistogram::max() const noexcept {
  return count_ == 0 ? kNaN : max_;
}

double LatencyHistogram::min() const noexcept {
  return count_ == 0 ? kNaN : min_;
}

double LatencyHistogram::mean() const noexcept {
  return count_ == 0 ? kNaN : sum_ / static_cast<double>(count_);
}

void LatencyHistogram::reset() noexcept {
  bins_.fill(0);
  count_ = 0;
  invalid_ = 0;
  min_ = 0.0;
  max_ = 0.0;
  sum_ = 0.0;
}

}  // namespace teleop::core
