#pragma once
// The sequence numbers of one stream (a UDP master's datagrams, the Net F/T's RDT records) as a
// window around the newest one taken: a number ahead of it is newer; the newest again, or a
// number already received or older than the window, is a duplicate or an old one; a number
// inside the window that was never received is a reordered one arriving late. A gap is counted
// lost when the newest moves past it, and a reordered number takes its loss back, so a record
// that comes late is counted once, as reordered, never as lost and as late both.
//
// Only take() moves the newest: a caller that refuses a newer number downstream (a stale sample)
// calls mark() instead, so that number is not counted lost and the numbers after it are still
// newer. Numbers are 32-bit and wrap: distances are signed.

#include <array>
#include <cstdint>

namespace teleop::core {

enum class SequenceOrder : std::uint8_t {
  kNewer,      ///< ahead of the newest taken (or the first of the stream)
  kDuplicate,  ///< the newest taken, or one received already
  kReordered,  ///< inside the window, never received: late; its loss is taken back
  kOld,        ///< behind the window: too old to tell
};

class SequenceWindow {
 public:
  /// Numbers ahead of the newest whose marks are kept; kWindow − 1 behind it are remembered.
  static constexpr std::int32_t kWindow = 64;

  /// Judges one number against the newest taken; a kReordered one is recorded as received.
  SequenceOrder judge(std::uint32_t sequence) noexcept;
  /// sequence (kNewer) becomes the newest; the numbers skipped and not marked count as lost.
  void take(std::uint32_t sequence) noexcept;
  /// sequence (kNewer) was received but not taken: it will not count as lost.
  void mark(std::uint32_t sequence) noexcept;
  /// A new stream (a new session, a box that restarted its count): the next number is kNewer
  /// whatever it is. The counts stay.
  void restart() noexcept { started_ = false; }

  /// sequence − the newest taken, signed (0 before the first).
  [[nodiscard]] std::int32_t distance(std::uint32_t sequence) const noexcept {
    return started_ ? static_cast<std::int32_t>(sequence - newest_) : 0;
  }
  [[nodiscard]] bool started() const noexcept { return started_; }
  [[nodiscard]] std::uint64_t lost() const noexcept { return lost_; }            ///< never came
  [[nodiscard]] std::uint64_t reordered() const noexcept { return reordered_; }  ///< came late

 private:
  static constexpr std::size_t kSlots = 2 * kWindow;  // [newest − 63, newest + 64], mod 128
  [[nodiscard]] static std::size_t slot(std::uint32_t sequence) noexcept {
    return sequence % kSlots;
  }

  bool started_{false};
  std::uint32_t first_{0};  // the stream's first number: anything before it is kOld
  std::uint32_t newest_{0};
  std::array<bool, kSlots> received_{};  // by slot(number): received (taken, marked or late)
  std::uint64_t beyond_marked_{0};       // marked further ahead than kWindow (a long refused run)
  std::uint32_t beyond_newest_{0};       // the furthest of them
  std::uint64_t lost_{0};
  std::uint64_t reordered_{0};
};

}  // namespace teleop::core
