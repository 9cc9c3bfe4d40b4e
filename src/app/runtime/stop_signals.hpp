#pragma once
// Every signal whose default action would end the process runs the stop sequence instead, or is
// ignored so that the write it reports fails with an error the daemon handles:
//   stop (counted; the tick ends the run): SIGINT SIGTERM SIGQUIT SIGUSR1 SIGUSR2 SIGALRM
//     SIGVTALRM SIGPROF SIGXCPU SIGPWR SIGSTKFLT SIGIO and SIGRTMIN … SIGRTMAX; also SIGSEGV
//     SIGBUS SIGFPE SIGILL SIGTRAP SIGSYS SIGABRT when another process sent them (kill);
//   reload (counted; a daemon thread re-reads the live keys): SIGHUP, as the `reload` command;
//   ignored: SIGPIPE (the write returns EPIPE), SIGXFSZ (the write returns EFBIG);
//   default: the same program-error signals raised by the process itself (a real crash: the
//     handler restores the default action and re-raises, so the core dump is kept).
// The handler only counts (one atomic increment) and keeps the first signal's number; a second
// stop signal exits at once with _exit(128 + signo).

#include <atomic>
#include <csignal>

namespace teleop::app::detail {

/// The stop signals received so far.
std::atomic<int>& stop_signal_count() noexcept;
/// The SIGHUPs received so far (each asks for a reload of the live keys).
std::atomic<int>& reload_request_count() noexcept;
/// The first stop signal received (0: none).
int first_stop_signal() noexcept;
/// "SIGHUP", "SIGRTMIN+3", …
const char* signal_name(int signo) noexcept;

/// Installs the handlers and the ignored dispositions (idempotent).
void install_stop_handlers();

/// Blocks the stop signals in this thread while alive, so threads started meanwhile (the loop, the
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
