#pragma once
// What the fixed-rate loop is built from (FixedRateLoop, runtime/fixed_rate_loop.hpp): a plain
// struct here, in the config layer, so the schema's loop section can take its defaults and
// domain_params.hpp can fill it without the config including the runtime.

#include <cstdint>

namespace teleop::app {

/// How hard the loop thread asks the OS for real-time scheduling.
enum class RealtimeMode {
  kOff,      ///< ordinary scheduling, no pinning, no memory locking
  kTry,      ///< SCHED_FIFO, pinning and mlockall; a failure is a warning
  kRequire,  ///< as kTry, but a failure ends start() with std::runtime_error
};

struct LoopOptions {
  double rate_hz{1000.0};                     ///< tick rate [Hz], finite and > 0
  RealtimeMode realtime{RealtimeMode::kOff};  ///< real-time scheduling request
  int priority{80};                           ///< SCHED_FIFO priority (try/require), 1..99 on Linux
  int cpu{-1};                 ///< CPU to pin the loop thread to (try/require); -1 = no pinning
  bool simulated_time{false};  ///< --fast: no sleeping, time_s = tick × period
  std::uint64_t max_ticks{0};  ///< ticks to run; 0 = until stopped
};

}  // namespace teleop::app
