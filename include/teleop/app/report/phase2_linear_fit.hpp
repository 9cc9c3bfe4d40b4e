#pragma once
// Fig. 7(e)'s phase-II slope read as the dental paper reads it: "after phase I (or V) the
// relation between measured and desired can be approximated as linear", i.e. the slope of the
// straight stretch that follows the dead zone on the rising half, not over a fixed window.
// Streaming, in fixed memory (kPhase2Bins bins), off the loop thread.
//
// The definition, step by step:
//   1. the rising samples (desired above the previous sample's) with −A ≤ desired ≤ A, A the
//      reference's amplitude, fall into kPhase2Bins equal bins of desired;
//   2. the rising curve is the bins' means (mean desired, mean measured), and its local slopes
//      are those between consecutive non-empty bins;
//   3. the dead zone ends after the last local slope in the lower half (both bins' desired
//      ≤ 0) that is below kDeadZoneSlopeShare × the median local slope of the upper half (both
//      bins' desired ≥ 0, where phase II runs to the top: a dead zone that fills more than half
//      the stroke, as the paper's phase V does, cannot make the median flat); if none is, it
//      ends at the bottom;
//   4. the slope is the least-squares slope of measured on desired over every rising sample
//      in the bins from there to the top; start_m is that first bin's lower edge.
// NaN when fewer than three bins hold samples or the upper half's median slope is not positive
// (a tool that never moves has no linear segment).

#include <array>
#include <cstddef>

namespace teleop::app {

inline constexpr std::size_t kPhase2Bins = 40;
inline constexpr double kDeadZoneSlopeShare = 0.5;

struct Phase2LinearSegment {
  double slope{0.0};    ///< measured over desired on the linear segment
  double start_m{0.0};  ///< desired where the segment starts (the dead zone's end) [m]
  std::size_t samples{0};
};

class Phase2LinearFit {
 public:
  /// amplitude_m: the reference's amplitude A (the bins span −A … A); 0 scores nothing.
  explicit Phase2LinearFit(double amplitude_m) noexcept : amplitude_m_(amplitude_m) {}

  /// One steady sample, both zeroed; rising: desired above the previous sample's. Allocates
  /// nothing.
  void add(double desired_m, double measured_m, bool rising) noexcept;

  [[nodiscard]] Phase2LinearSegment compute() const noexcept;

 private:
  struct Sums {
    double x{0.0}, y{0.0}, xx{0.0}, xy{0.0};
    std::size_t n{0};
  };
  double amplitude_m_;
  std::array<Sums, kPhase2Bins> bins_{};
};

}  // namespace teleop::app
