#pragma once
// A fixed-size latency histogram for the loop thread: log-linear bins from 10 ns to ~10.7 s,
// 64 linear sub-bins per octave, so a quantile is within 1/128 (0.8 %) of a sample's value.
// Everything lives in the object (std::array); record() is O(1), allocation- and lock-free.
// Not thread-safe: one thread records, others read only after it has stopped (e.g. after join()).

#include <array>
#include <cstddef>
#include <cstdint>

namespace teleop::core {

class LatencyHistogram {
 public:
  static constexpr double kMinSeconds = 10e-9;  ///< lower edge of the first log bin [s]
  static constexpr int kOctaves = 30;           ///< 10 ns · 2^30 ≈ 10.7 s upper edge
  static constexpr int kSubBins = 64;           ///< linear bins per octave (1/64 relative width)
  static constexpr std::size_t kBinCount =
      static_cast<std::size_t>(kOctaves) * static_cast<std::size_t>(kSubBins);
  /// Largest relative error of quantile() against the true sample quantile (half a bin width).
  static constexpr double kRelativeResolution = 1.0 / (2.0 * kSubBins);

  LatencyHistogram() noexcept { reset(); }

  /// Adds one duration [s]. Negative or NaN values go to invalid_count() only.
  void record(double seconds) noexcept;

  /// Number of valid samples recorded.
  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  /// Number of rejected (negative or NaN) samples.
  [[nodiscard]] std::uint64_t invalid_count() const noexcept { return invalid_; }
  /// Nearest-rank quantile [s] for q in [0, 1] (q clamped): the sample of rank ceil(q·n),
  /// to within kRelativeResolution; q = 0 gives min(), q = 1 gives max() exactly. NaN when empty.
  [[nodiscard]] double quantile(double q) const noexcept;
  /// Exact largest sample [s]; NaN when empty.
  [[nodiscard]] double max() const noexcept;
  /// Exact smallest sample [s]; NaN when empty.
  [[nodiscard]] double min() const noexcept;
  /// Arithmetic mean of the samples [s] (exact sum); NaN when empty.
  [[nodiscard]] double mean() const noexcept;
  void reset() noexcept;

 private:
  // Bin index layout: [0] below 10 ns, [1 .. kBinCount] log-linear bins, [kBinCount + 1] above.
  static constexpr std::size_t kUnderflow = 0;
  static constexpr std::size_t kOverflow = kBinCount + 1;

  [[nodiscard]] static std::size_t bin_of(double seconds) noexcept;
  [[nodiscard]] static double bin_centre(std::size_t bin) noexcept;

  std::array<std::uint64_t, kBinCount + 2> bins_{};
  std::uint64_t count_{0};
  std::uint64_t invalid_{0};
  double min_{0.0};
  double max_{0.0};
  double sum_{0.0};
};

}  // namespace teleop::core
