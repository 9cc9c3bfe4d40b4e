#pragma once
// A command thread's wait for the loop: polls done() until it holds or timeout_s has passed.
// Never on the loop thread.

#include <chrono>
#include <thread>

namespace teleop::app::detail {

/// The polling interval: short against a tick, long enough not to spin a shared core.
inline constexpr std::chrono::microseconds kPollInterval{200};

template <class Done>
bool wait_until(Done done, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline) return done();
    std::this_thread::sleep_for(kPollInterval);
  }
  return true;
}

}  // namespace teleop::app::detail
