#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <mutex>
#include <pthread.h>
#include <stdexcept>
#include <string>
#include <utility>

#include <teleop/app/runtime/fixed_rate_loop.hpp>

#include "realtime.hpp"

namespace teleop::app {

namespace {

constexpr std::int64_t kNanosPerSecond = 1'000'000'000;
constexpr double kSecondsPerNano = 1e-9;

std::int64_t monotonic_now_ns() noexcept {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * kNanosPerSecond + now.tv_nsec;
}

void sleep_until_ns(std::int64_t deadline_ns) noexcept {
  timespec deadline{};
  deadline.tv_sec = static_cast<time_t>(deadline_ns / kNanosPerSecond);
  deadline.tv_nsec = static_cast<long>(deadline_ns % kNanosPerSecond);
  // A signal handler interrupting the sleep must not shorten the period: sleep again.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string joined;
  for (const auto& line : lines) {
    if (!joined.empty()) joined += "; ";
    joined += line;
  }
  return joined;
}

}  // namespace

FixedRateLoop::FixedRateLoop(const LoopOptions& options) : options_(options) {
  if (!std::isfinite(options.rate_hz) || options.rate_hz <= 0.0) {
    throw std::invalid_argument("loop rate must be finite and > 0 Hz (got " +
                                std::to_string(options.rate_hz) + ")");
  }
  period_ns_ = std::llround(1e9 / options.rate_hz);
  if (period_ns_ < 1) throw std::invalid_argument("loop rate above 1 GHz");
}

FixedRateLoop::~FixedRateLoop() {
  request_stop();
  join();
}

void FixedRateLoop::start(TickHandler& handler) {
  if (started_) throw std::logic_error("FixedRateLoop::start() called twice");
  started_ = true;
  stop_requested_.store(false);
  stats_ = LoopStats{};
  warnings_.clear();

  // The thread applies the real-time settings to itself, then reports before the first tick.
  std::mutex mutex;
  std::condition_variable set_up_done;
  bool reported = false;
  bool may_run = false;
  std::vector<std::string> failures;

  thread_ = std::thread([&, this]() {
    pthread_setname_np(pthread_self(), "teleop-loop");
    bool run = true;
    detail::RealtimeSetup setup;
    if (!options_.simulated_time) {
      setup = detail::apply_realtime(options_);
      if (options_.realtime == RealtimeMode::kRequire && !setup.applied) {
        detail::undo_realtime();
        run = false;
      }
    }
    {
      const std::lock_guard lock(mutex);
      failures = std::move(setup.failures);
      stats_.realtime_applied = setup.applied;
      may_run = run;
      reported = true;
      // Notify under the lock: start() may return and destroy these locals once it has it.
      set_up_done.notify_one();
    }
    // From here on, start()'s locals are gone; only members are used.
    if (!run) return;
    if (options_.simulated_time) {
      run_simulated(handler);
    } else {
      run_realtime(handler);
    }
  });

  std::unique_lock lock(mutex);
  set_up_done.wait(lock, [&] { return reported; });
  if (!may_run) {
    lock.unlock();
    thread_.join();
    throw std::runtime_error("loop.realtime is require, but real-time set-up failed: " +
                             join_lines(failures));
  }
  if (options_.simulated_time && options_.realtime != RealtimeMode::kOff) {
    warnings_.emplace_back(
        "loop.realtime ignored under simulated time: ticks run back to back, nothing to schedule");
  }
  for (auto& failure : failures) {
    warnings_.push_back("real-time set-up incomplete, running without it: " + failure);
  }
}

void FixedRateLoop::request_stop() noexcept {
  stop_requested_.store(true, std::memory_order_release);
}

void FixedRateLoop::join() {
  if (thread_.joinable()) thread_.join();
}

void FixedRateLoop::run_realtime(TickHandler& handler) noexcept {
  const std::int64_t period = period_ns_;
  std::int64_t release_ns = monotonic_now_ns() + period;
  stats_.first_release_ns = release_ns;
  for (std::uint64_t tick = 0;; ++tick) {
    if (stop_requested_.load(std::memory_order_acquire)) break;
    if (options_.max_ticks != 0 && tick >= options_.max_ticks) break;

    sleep_until_ns(release_ns);
    const std::int64_t wake_ns = monotonic_now_ns();
    const std::int64_t late_ns = wake_ns - release_ns;
    stats_.wakeup_latency.record(static_cast<double>(late_ns) * kSecondsPerNano);
    if (late_ns >= period) {
      // Started at or after the next release: skip the missed periods, stay on the grid.
      const std::int64_t missed = late_ns / period;
      ++stats_.overruns;
      live_overruns_.store(stats_.overruns, std::memory_order_relaxed);
      stats_.skipped_periods += static_cast<std::uint64_t>(missed);
      release_ns += missed * period;
    }
    stats_.last_release_ns = release_ns;

    const TickAction action = handler.on_tick(tick, static_cast<double>(tick) / options_.rate_hz);
    stats_.compute.record(static_cast<double>(monotonic_now_ns() - wake_ns) * kSecondsPerNano);
    stats_.ticks = tick + 1;
    release_ns += period;
    if (action == TickAction::kStop) break;
  }
}

void FixedRateLoop::run_simulated(TickHandler& handler) noexcept {
  for (std::uint64_t tick = 0;; ++tick) {
    if (stop_requested_.load(std::memory_order_acquire)) break;
    if (options_.max_ticks != 0 && tick >= options_.max_ticks) break;
    const std::int64_t start_ns = monotonic_now_ns();
    const TickAction action = handler.on_tick(tick, static_cast<double>(tick) / options_.rate_hz);
    stats_.compute.record(static_cast<double>(monotonic_now_ns() - start_ns) * kSecondsPerNano);
    stats_.ticks = tick + 1;
    if (action == TickAction::kStop) break;
  }
}

}  // namespace teleop::app
