#pragma once
// The telemetry log: the loop pushes one TelemetrySample per tick into a lock-free ring; a
// writer thread pops them, writes CSV rows (header from telemetry_columns.hpp) and hands each
// sample to an optional observer. In real time a full ring drops the sample and counts it: the
// loop never waits for the disk. Under simulated time (--fast) there is no deadline to keep, so
// the loop waits for room instead and the log keeps every tick.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include <teleop/core/spsc_ring.hpp>
#include <teleop/io/telemetry_sample.hpp>

namespace teleop::io {

class TelemetryLog {
 public:
  /// Ring size: 16.4 s of ticks at 1 kHz, 4.1 s at 4 kHz.
  static constexpr std::size_t kRingCapacity = 16384;
  /// Called on the writer thread for every sample, in tick order (may allocate, may be slow:
  /// a slow observer fills the ring and drops samples, it never stalls the loop).
  using Observer = std::function<void(const TelemetrySample&)>;
  /// What push() does when the ring is full.
  enum class Overflow {
    kDropAndCount,  ///< real time: drop the sample and count it; the loop never waits
    kWait,          ///< simulated time (--fast): yield until there is room; nothing is lost
  };

  /// Opens (truncates) path for writing; "" writes no file. Throws std::runtime_error naming
  /// the path when it cannot be opened.
  explicit TelemetryLog(const std::string& path);
  TelemetryLog(std::string path, Observer observer, Overflow overflow = Overflow::kDropAndCount);
  ~TelemetryLog();  ///< stop_and_flush() if still running
  TelemetryLog(const TelemetryLog&) = delete;
  TelemetryLog& operator=(const TelemetryLog&) = delete;
  TelemetryLog(TelemetryLog&&) = delete;
  TelemetryLog& operator=(TelemetryLog&&) = delete;

  /// Writes the header and starts the writer thread. Throws std::logic_error when called twice.
  void start();
  /// Loop side (one producer thread): copies the sample into the ring. When the ring is full,
  /// kDropAndCount returns false and counts the drop (wait-free); kWait yields until the writer
  /// makes room (it cannot hang: the writer drains the ring until stop_and_flush()). No
  /// allocation either way.
  bool push(const TelemetrySample& sample) noexcept;
  /// Writes everything still queued, joins the writer, flushes and closes the file. Throws
  /// std::runtime_error naming the path if a write failed. Idempotent.
  void stop_and_flush();

  /// Rows written (or handed to the observer when there is no file).
  [[nodiscard]] std::uint64_t samples_written() const noexcept {
    return written_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] std::uint64_t samples_dropped() const noexcept {
    return dropped_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  using Ring = core::SpscRing<TelemetrySample, kRingCapacity>;

  void writer_main() noexcept;
  void consume(const TelemetrySample& sample) noexcept;

  std::string path_;
  Observer observer_;
  Overflow overflow_;
  std::FILE* file_{nullptr};
  std::unique_ptr<Ring> ring_;  // ~6 MB: on the heap, allocated in the constructor
  std::thread writer_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> dropped_{0};
  bool write_failed_{false};  // writer-owned until joined
  bool started_{false};
  bool stopped_{false};
};

}  // namespace teleop::io
