#pragma once
// A bounded lock-free ring for exactly one producer thread and one consumer thread (e.g. the
// loop pushing telemetry, a writer thread popping it). Storage is inline; push and pop are
// wait-free, copy one T and never allocate. A full ring refuses the push: the caller counts
// the drop instead of waiting.

#include <array>
#include <atomic>
#include <cstddef>
#include <new>
#include <type_traits>

namespace teleop::core {

/// Cache-line size used to keep the producer's and consumer's indices apart.
inline constexpr std::size_t kCacheLineBytes = 64;

template <class T, std::size_t Capacity>
class SpscRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0,
                "Capacity must be a power of two (index wrap is a mask)");
  // T is copied on the loop thread: its copy must not allocate or throw (Eigen fixed-size
  // types qualify but do not declare noexcept, so only copyability is checked).
  static_assert(std::is_copy_assignable_v<T>, "T is copied in and out");
  static_assert(std::is_default_constructible_v<T>, "slots are built up front");

 public:
  static constexpr std::size_t kCapacity = Capacity;

  /// Producer only. Copies value in; false when the ring is full (nothing is written).
  bool try_push(const T& value) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_cache_ == Capacity) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head - tail_cache_ == Capacity) return false;
    }
    slots_[head & kMask] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Consumer only. Copies the oldest value out; false when the ring is empty (out untouched).
  bool try_pop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_cache_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail == head_cache_) return false;
    }
    out = slots_[tail & kMask];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  /// Number of queued values; exact from either side when the other is idle, otherwise a snapshot.
  [[nodiscard]] std::size_t size_approx() const noexcept {
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    const std::size_t head = head_.load(std::memory_order_acquire);
    return head - tail;  // indices only grow; unsigned wrap keeps the difference right
  }

  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return Capacity; }

 private:
  static constexpr std::size_t kMask = Capacity - 1;

  // Producer's line: its index and its cached view of the consumer's.
  alignas(kCacheLineBytes) std::atomic<std::size_t> head_{0};
  std::size_t tail_cache_{0};
  // Consumer's line.
  alignas(kCacheLineBytes) std::atomic<std::size_t> tail_{0};
  std::size_t head_cache_{0};
  alignas(kCacheLineBytes) std::array<T, Capacity> slots_{};
};

}  // namespace teleop::core
