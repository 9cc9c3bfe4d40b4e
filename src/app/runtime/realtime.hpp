#pragma once
// Real-time set-up of the calling thread: mlockall, SCHED_FIFO, CPU pinning. Runs once on the
// loop thread before its first tick; may allocate (it is set-up, not the loop).

#include <string>
#include <vector>

#include <teleop/app/runtime/fixed_rate_loop.hpp>

namespace teleop::app::detail {

struct RealtimeSetup {
  bool applied{false};                ///< every requested setting took effect
  std::vector<std::string> failures;  ///< one line per setting that failed, with the OS reason
};

/// Applies options.realtime to the calling thread (nothing for kOff). Never throws for an OS
/// refusal: it is reported in failures, and the caller decides (warn or fail).
RealtimeSetup apply_realtime(const LoopOptions& options);

/// Undoes the process-wide part (munlockall) after a kRequire failure.
void undo_realtime() noexcept;

}  // namespace teleop::app::detail
