#pragma once
// A remote sender's timestamps on the receiver's clock, when the two clocks share nothing (a
// haptic bridge on another machine): the offset is the fastest delivery (receive − stamp) seen
// within the last window_s, so a mapped stamp's age is how much later than that a sample came.
//
// Why a window and not the fastest delivery ever: no single sample may set the clock for good.
// A sample stamped ahead (a sender's clock glitch) lowers the offset, and every later sample then
// looks old by that much; a first sample that came late raises it, and every later one looks as
// if from the future. With a window the first is forgotten once window_s has passed, and
// samples refused as from the future in a row (kRebaseRun) show that the offset is wrong: the
// window starts again from them. Drift between the clocks needs nothing: the window follows it.
// Which samples are observed is the caller's choice (sender_clock.cpp's users: the content of a
// sample refused as malformed says nothing of the clock).

#include <array>
#include <cstdint>

namespace teleop::core {

/// 1 s: at a bridge's 100–1000 Hz hundreds of deliveries, the fastest of them a fair floor; a
/// wrong offset holds the arm (master_stale) for no longer than that.
inline constexpr double kSenderClockWindow = 1.0;

class SenderClock {
 public:
  /// Samples refused as from the future in a row that re-base the clock on them.
  static constexpr int kRebaseRun = 3;

  explicit SenderClock(double window_s = kSenderClockWindow) noexcept
      : bucket_s_(window_s / kBuckets) {}

  /// sender_stamp_s on the receiver's clock, for a sample received at receive_s: stamp plus the
  /// window's offset, or the sample's own delivery when the window is empty. NaN if not finite.
  [[nodiscard]] double to_receiver(double sender_stamp_s, double receive_s) const noexcept;
  /// The sample's delivery enters the window (and ends a run of future ones).
  void observe(double sender_stamp_s, double receive_s) noexcept;
  /// The sample was refused as from the future. The kRebaseRun-th in a row empties the window
  /// and observes it: true when that happened.
  bool refused_future(double sender_stamp_s, double receive_s) noexcept;
  /// Forgets everything (a new sender session).
  void reset() noexcept;

 private:
  static constexpr std::size_t kBuckets = 8;
  struct Bucket {
    std::int64_t index{0};  // floor(receive / bucket_s)
    double fastest_s{0.0};  // the smallest receive − stamp in it
    bool used{false};
  };
  [[nodiscard]] std::int64_t index_of(double receive_s) const noexcept;

  double bucket_s_;
  std::array<Bucket, kBuckets> buckets_{};
  int future_run_{0};
};

}  // namespace teleop::core
