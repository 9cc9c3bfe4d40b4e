#include "stop_signals.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <pthread.h>
#include <system_error>
#include <unistd.h>

namespace teleop::app::detail {

namespace {

std::atomic<int> g_stop_signals{0};
std::atomic<int> g_first_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free atomic");

std::atomic<int> g_reload_requests{0};
constexpr std::array kStopSignals{SIGINT,    SIGTERM, SIGQUIT, SIGUSR1, SIGUSR2,   SIGALRM,
                                  SIGVTALRM, SIGPROF, SIGXCPU, SIGPWR,  SIGSTKFLT, SIGIO};
// A crash when the kernel or the process itself raised them; a stop request when sent by another.
constexpr std::array kProgramErrorSignals{SIGSEGV, SIGBUS, SIGFPE, SIGILL,
                                          SIGTRAP, SIGSYS, SIGABRT};
constexpr std::array kIgnoredSignals{SIGPIPE, SIGXFSZ};

// A second stop signal arrives while the stop sequence runs (an operator pressing Ctrl-C again):
// ending the process then would leave the motors holding with torque on, so the sequence goes on
// (it is bounded: the log's stop budget). Only a third ends the process at once.
constexpr int kSignalsToExitAtOnce = 3;

void count_stop(int signo) noexcept {
  int none = 0;
  g_first_signal.compare_exchange_strong(none, signo);
  if (g_stop_signals.fetch_add(1) + 1 >= kSignalsToExitAtOnce) _exit(128 + signo);
}

extern "C" void on_stop_signal(int signo) {
  count_stop(signo);
}

extern "C" void on_reload_signal(int /*signo*/) {
  g_reload_requests.fetch_add(1);
}

extern "C" void on_program_error_signal(int signo, siginfo_t* info, void* /*context*/) {
  const bool sent_by_another = info != nullptr && info->si_code <= 0 && info->si_pid != getpid();
  if (sent_by_another) {
    count_stop(signo);
    return;
  }
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  sigaction(signo, &fallback, nullptr);
  // A fault re-executes the faulting instruction on return; a raise() from the process
  // (abort()) must be sent again.
  if (info == nullptr || info->si_code <= 0) raise(signo);
}

void install(int signo, const struct sigaction& action) {
  if (sigaction(signo, &action, nullptr) != 0) {
    throw std::system_error(errno, std::generic_category(), "sigaction");
  }
}

sigset_t stop_set() noexcept {
  sigset_t set;
  sigemptyset(&set);
  for (const int signo : kStopSignals) sigaddset(&set, signo);
  sigaddset(&set, SIGHUP);
  for (int signo = SIGRTMIN; signo <= SIGRTMAX; ++signo) sigaddset(&set, signo);
  return set;
}

}  // namespace

std::atomic<int>& stop_signal_count() noexcept {
  return g_stop_signals;
}

std::atomic<int>& reload_request_count() noexcept {
  return g_reload_requests;
}

int first_stop_signal() noexcept {
  return g_first_signal.load();
}

const char* signal_name(int signo) noexcept {
  static thread_local std::array<char, 32> buf{};
  if (signo >= SIGRTMIN && signo <= SIGRTMAX) {
    std::snprintf(buf.data(), buf.size(), "SIGRTMIN+%d", signo - SIGRTMIN);
    return buf.data();
  }
  const char* abbrev = signo == SIGIO ? "IO" : sigabbrev_np(signo);  // not its alias SIGPOLL
  if (abbrev == nullptr) {
    std::snprintf(buf.data(), buf.size(), "signal %d", signo);
    return buf.data();
  }
  std::snprintf(buf.data(), buf.size(), "SIG%s", abbrev);
  return buf.data();
}

void install_stop_handlers() {
  struct sigaction stop {};
  stop.sa_handler = on_stop_signal;
  sigemptyset(&stop.sa_mask);
  stop.sa_flags = SA_RESTART;
  for (const int signo : kStopSignals) install(signo, stop);
  for (int signo = SIGRTMIN; signo <= SIGRTMAX; ++signo) {
    // A real-time signal the runtime keeps for itself (valgrind takes the highest) is refused
    // with EINVAL: nobody else can send it to us, so there is nothing to stop on.
    if (sigaction(signo, &stop, nullptr) != 0 && errno != EINVAL) {
      throw std::system_error(errno, std::generic_category(), "sigaction");
    }
  }

  struct sigaction reload {};
  reload.sa_handler = on_reload_signal;
  sigemptyset(&reload.sa_mask);
  reload.sa_flags = SA_RESTART;
  install(SIGHUP, reload);

  struct sigaction error {};
  error.sa_sigaction = on_program_error_signal;
  sigemptyset(&error.sa_mask);
  error.sa_flags = SA_RESTART | SA_SIGINFO;
  for (const int signo : kProgramErrorSignals) install(signo, error);

  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  for (const int signo : kIgnoredSignals) install(signo, ignore);
}

ScopedSignalBlock::ScopedSignalBlock() noexcept {
  const sigset_t set = stop_set();
  pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

ScopedSignalBlock::~ScopedSignalBlock() {
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

}  // namespace teleop::app::detail
