#include "realtime.hpp"

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <pthread.h>
#include <sched.h>
#include <string>
#include <sys/mman.h>
#include <system_error>

namespace teleop::app::detail {

namespace {

std::string os_reason(int error) {
  return std::error_code(error, std::generic_category()).message();
}

// Touches a stack region now so that page faults happen here, not in the first ticks.
void prefault_stack() noexcept {
  constexpr std::size_t kStackPrefaultBytes = std::size_t{256} * 1024;
  unsigned char stack[kStackPrefaultBytes];
  volatile unsigned char* const page = stack;  // volatile: the writes may not be optimised away
  for (std::size_t i = 0; i < kStackPrefaultBytes; i += 4096U) page[i] = 0;
}

}  // namespace

RealtimeSetup apply_realtime(const LoopOptions& options) {
  RealtimeSetup setup;
  if (options.realtime == RealtimeMode::kOff) return setup;

  // Memory first: a page fault in the loop costs more than any scheduler latency.
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    const int error = errno;
    setup.failures.push_back("mlockall(MCL_CURRENT|MCL_FUTURE) failed: " + os_reason(error) +
                             " (raise RLIMIT_MEMLOCK, e.g. ulimit -l unlimited, or grant "
                             "CAP_IPC_LOCK)");
  } else {
    prefault_stack();
  }

  const int min_priority = sched_get_priority_min(SCHED_FIFO);
  const int max_priority = sched_get_priority_max(SCHED_FIFO);
  if (options.priority < min_priority || options.priority > max_priority) {
    setup.failures.push_back("SCHED_FIFO priority " + std::to_string(options.priority) +
                             " is outside " + std::to_string(min_priority) + ".." +
                             std::to_string(max_priority));
  } else {
    sched_param param{};
    param.sched_priority = options.priority;
    if (const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); error != 0) {
      setup.failures.push_back("SCHED_FIFO at priority " + std::to_string(options.priority) +
                               " refused: " + os_reason(error) +
                               " (needs CAP_SYS_NICE or an rtprio limit, e.g. in "
                               "/etc/security/limits.conf; containers usually refuse it)");
    }
  }

  if (options.cpu >= 0) {
    if (options.cpu >= CPU_SETSIZE) {
      setup.failures.push_back("pin to CPU " + std::to_string(options.cpu) +
                               ": beyond CPU_SETSIZE");
    } else {
      cpu_set_t cpus;
      CPU_ZERO(&cpus);
      CPU_SET(static_cast<std::size_t>(options.cpu), &cpus);
      if (const int error = pthread_setaffinity_np(pthread_self(), sizeof(cpus), &cpus);
          error != 0) {
        setup.failures.push_back("pin to CPU " + std::to_string(options.cpu) +
                                 " refused: " + os_reason(error));
      }
    }
  }

  setup.applied = setup.failures.empty();
  return setup;
}

void undo_realtime() noexcept {
  munlockall();
}

}  // namespace teleop::app::detail
