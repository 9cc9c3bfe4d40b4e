#pragma once
// The fixed-rate loop: one dedicated thread that calls a TickHandler at absolute deadlines on
// CLOCK_MONOTONIC (clock_nanosleep with TIMER_ABSTIME), so the rate does not drift with the
// tick's own duration. Tick k is released at t0 + (k + skipped)·period. A tick that starts a
// whole period or more after its release has missed its deadline (the next release): it is an
// overrun, counted, and the loop skips the missed periods so later ticks stay on the t0 grid.
// Under simulated_time the loop does not sleep: it runs ticks back to back (the --fast mode).
// The loop itself allocates nothing, takes no lock and formats nothing once started.

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include <teleop/app/config/loop_options.hpp>
#include <teleop/core/latency_histogram.hpp>

namespace teleop::app {

enum class TickAction { kContinue, kStop };

class TickHandler {
 public:
  virtual ~TickHandler() = default;
  TickHandler() = default;
  TickHandler(const TickHandler&) = delete;
  TickHandler& operator=(const TickHandler&) = delete;
  TickHandler(TickHandler&&) = delete;
  TickHandler& operator=(TickHandler&&) = delete;

  /// Called once per tick on the loop thread. tick counts calls from 0; time_s = tick / rate_hz
  /// (the nominal tick time, simulated or not; after skipped periods it lags the wall clock by
  /// skipped_periods / rate_hz). Must not allocate, block or throw.
  virtual TickAction on_tick(std::uint64_t tick, double time_s) noexcept = 0;
};

struct LoopStats {
  std::uint64_t ticks{0};                 ///< on_tick calls made
  std::uint64_t overruns{0};              ///< ticks that started at or after their deadline
  std::uint64_t skipped_periods{0};       ///< whole periods skipped to keep phase after overruns
  core::LatencyHistogram compute;         ///< wake (or tick start) → end of on_tick [s]
  core::LatencyHistogram wakeup_latency;  ///< wake time − release time [s]; empty when simulated
  bool realtime_applied{false};           ///< every requested real-time setting took effect
  /// Release time of the first and of the last tick [ns, CLOCK_MONOTONIC]; 0 when simulated.
  /// Phase is kept exactly: last − first = (ticks − 1 + skipped_periods) × period_ns.
  std::int64_t first_release_ns{0};
  std::int64_t last_release_ns{0};  ///< see first_release_ns
};

class FixedRateLoop {
 public:
  /// Throws std::invalid_argument for a non-finite or non-positive rate.
  explicit FixedRateLoop(const LoopOptions& options);
  ~FixedRateLoop();  ///< requests a stop and joins a loop still running
  FixedRateLoop(const FixedRateLoop&) = delete;
  FixedRateLoop& operator=(const FixedRateLoop&) = delete;
  FixedRateLoop(FixedRateLoop&&) = delete;
  FixedRateLoop& operator=(FixedRateLoop&&) = delete;

  /// Starts the loop thread, which first applies the real-time settings; returns once they are
  /// applied (or have failed). kRequire failure: the loop does not run and this throws
  /// std::runtime_error with the reason. kTry failure: the reasons are in warnings().
  /// Throws std::logic_error when called twice.
  void start(TickHandler& handler);
  /// Asks the loop to end after the current tick. Async-signal-safe (one lock-free atomic store).
  void request_stop() noexcept;
  /// Waits for the loop thread to end. Safe to call when not started or already joined.
  void join();

  /// Valid after join().
  [[nodiscard]] const LoopStats& stats() const noexcept { return stats_; }
  /// Real-time set-up failures tolerated under kTry (empty otherwise). Valid after start().
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return warnings_; }
  [[nodiscard]] const LoopOptions& options() const noexcept { return options_; }
  /// The overrun count while the loop runs, for another thread (the DDS diagnostics).
  [[nodiscard]] const std::atomic<std::uint64_t>& live_overruns() const noexcept {
    return live_overruns_;
  }
  /// Period actually slept for [ns] (1e9 / rate_hz rounded to whole nanoseconds).
  [[nodiscard]] std::int64_t period_ns() const noexcept { return period_ns_; }

 private:
  void run_realtime(TickHandler& handler) noexcept;
  void run_simulated(TickHandler& handler) noexcept;

  LoopOptions options_;
  std::int64_t period_ns_{0};
  std::atomic<bool> stop_requested_{false};
  static_assert(std::atomic<bool>::is_always_lock_free, "request_stop() must be signal-safe");
  std::thread thread_;
  bool started_{false};
  LoopStats stats_;
  std::atomic<std::uint64_t> live_overruns_{0};  // stats_.overruns, published as it changes
  std::vector<std::string> warnings_;
};

}  // namespace teleop::app
