#pragma once
// SIGINT/SIGTERM: the handler only counts (one atomic increment); the tick reads the count and
// ends the run after finishing its tick. A second signal exits at once with _exit(128 + signo).

#include <atomic>
#include <csignal>

namespace teleop::app::detail {

/// The signals received so far (SIGINT, SIGTERM).
std::atomic<int>& stop_signal_count() noexcept;

/// Installs the handlers (idempotent).
void install_stop_handlers();

/// Blocks SIGINT/SIGTERM in this thread while alive, so threads started meanwhile (the loop, the
/// log writer) inherit the mask and the signals land on the main thread.
class ScopedSignalBlock {
 public:
  ScopedSignalBlock() noexcept;
  ~ScopedSignalBlock();
  ScopedSignalBlock(const ScopedSignalBlock&) = delete;
  ScopedSignalBlock& operator=(const ScopedSignalBlock&) = delete;
  ScopedSignalBlock(ScopedSignalBlock&&) = delete;
  ScopedSignalBlock& operator=(ScopedSignalBlock&&) = delete;

 private:
  sigset_t previous_{};
};

}  // namespace teleop::app::detail
