#pragma once
// A latest-value mailbox between one writer thread and one reader thread: the reader always
// gets the newest complete value and never sees a torn one; older unread values are simply
// overwritten. A triple buffer: the writer fills its own slot and swaps it with the shared
// middle slot in one atomic exchange; the reader swaps the middle slot for its own when a new
// one is flagged. Both sides are wait-free, copy one T and never allocate, and there is no data
// race (each slot is only touched by the side that owns it), so T need not be trivially copyable.

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

#include <teleop/core/spsc_ring.hpp>

namespace teleop::core {

template <class T>
class LatestValue {
  // T is copied on the loop thread: its copy must not allocate or throw (Eigen fixed-size
  // types qualify but do not declare noexcept, so only copyability is checked).
  static_assert(std::is_copy_assignable_v<T>, "T is copied in and out");
  static_assert(std::is_default_constructible_v<T>, "slots are built up front");

 public:
  /// Writer only. Makes value the latest; never waits for the reader.
  void publish(const T& value) noexcept {
    slots_[writer_slot_].value = value;
    const std::uint8_t previous = middle_.exchange(static_cast<std::uint8_t>(writer_slot_ | kFresh),
                                                   std::memory_order_acq_rel);
    writer_slot_ = static_cast<std::uint8_t>(previous & kIndexMask);
  }

  /// Reader only. True when a value newer than the last read() was copied into out; false
  /// (out untouched) when nothing new was published since.
  bool read(T& out) noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    // Only the writer can change middle_ now, and it always sets kFresh, so this takes a new one.
    const std::uint8_t previous = middle_.exchange(reader_slot_, std::memory_order_acq_rel);
    reader_slot_ = static_cast<std::uint8_t>(previous & kIndexMask);
    out = slots_[reader_slot_].value;
    return true;
  }

 private:
  static constexpr std::uint8_t kFresh = 0x4;
  static constexpr std::uint8_t kIndexMask = 0x3;

  struct alignas(kCacheLineBytes) Slot {
    T value{};
  };

  std::array<Slot, 3> slots_{};
  alignas(kCacheLineBytes) std::uint8_t writer_slot_{0};          // writer-owned
  alignas(kCacheLineBytes) std::atomic<std::uint8_t> middle_{1};  // shared: index | kFresh
  alignas(kCacheLineBytes) std::uint8_t reader_slot_{2};          // reader-owned
};

}  // namespace teleop::core
