#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/app/runtime/fixed_rate_loop.hpp>

#include "../support/allocation_probe.hpp"

namespace teleop::app {
namespace {

// Records what the loop passes in; storage reserved up front so on_tick does not allocate.
class RecordingHandler : public TickHandler {
 public:
  explicit RecordingHandler(std::size_t capacity) {
    ticks.reserve(capacity);
    times.reserve(capacity);
  }
  TickAction on_tick(std::uint64_t tick, double time_s) noexcept override {
    test::t_allocation_probe_armed =
        arm_allocation_probe;  // from now on every loop-thread new is counted
    calls.fetch_add(1, std::memory_order_relaxed);
    if (ticks.size() < ticks.capacity()) {
      ticks.push_back(tick);
      times.push_back(time_s);
    }
    if (tick == sleep_at_tick) std::this_thread::sleep_for(sleep_for);
    return tick + 1 == stop_after ? TickAction::kStop : TickAction::kContinue;
  }

  std::vector<std::uint64_t> ticks;
  std::vector<double> times;
  std::atomic<std::uint64_t> calls{0};  // readable while the loop runs
  bool arm_allocation_probe{false};
  std::uint64_t stop_after{0};  // 0 = never ask to stop
  std::uint64_t sleep_at_tick{UINT64_MAX};
  std::chrono::microseconds sleep_for{0};
};

LoopOptions simulated(std::uint64_t max_ticks, double rate_hz = 1000.0) {
  LoopOptions options;
  options.rate_hz = rate_hz;
  options.simulated_time = true;
  options.max_ticks = max_ticks;
  return options;
}

TEST(FixedRateLoop, SimulatedTimeRunsExactlyMaxTicksWithNominalTime) {
  constexpr std::uint64_t kTicks = 10'000;
  constexpr double kRate = 4000.0;
  FixedRateLoop loop(simulated(kTicks, kRate));
  RecordingHandler handler(kTicks + 10);
  loop.start(handler);
  loop.join();
  const LoopStats& stats = loop.stats();
  EXPECT_EQ(stats.ticks, kTicks);
  EXPECT_EQ(stats.overruns, 0U);
  EXPECT_EQ(stats.skipped_periods, 0U);
  EXPECT_EQ(stats.compute.count(), kTicks);
  EXPECT_EQ(stats.wakeup_latency.count(), 0U);  // nothing slept, nothing to measure
  ASSERT_EQ(handler.ticks.size(), kTicks);
  for (std::uint64_t i = 0; i < kTicks; ++i) {
    ASSERT_EQ(handler.ticks[i], i);
    ASSERT_EQ(handler.times[i], static_cast<double>(i) / kRate);  // bit-exact formula
    ASSERT_NEAR(handler.times[i], static_cast<double>(i) * 250e-6, 1e-12);
  }
  EXPECT_TRUE(loop.warnings().empty());
}

TEST(FixedRateLoop, HandlerStopEndsTheLoopAfterThatTick) {
  FixedRateLoop loop(simulated(0));
  RecordingHandler handler(100);
  handler.stop_after = 42;
  loop.start(handler);
  loop.join();
  EXPECT_EQ(loop.stats().ticks, 42U);
  EXPECT_EQ(handler.ticks.back(), 41U);
}

TEST(FixedRateLoop, RequestStopEndsAnUnboundedRun) {
  FixedRateLoop loop(simulated(0));
  RecordingHandler handler(0);
  loop.start(handler);
  while (handler.calls.load() == 0) std::this_thread::yield();  // running
  loop.request_stop();
  loop.join();
  EXPECT_GT(loop.stats().ticks, 0U);
}

TEST(FixedRateLoop, RealTimeRunCountsTicksAndRecordsWakeupLatency) {
  constexpr std::uint64_t kTicks = 300;
  LoopOptions options;
  options.rate_hz = 1000.0;
  options.max_ticks = kTicks;
  FixedRateLoop loop(options);
  RecordingHandler handler(kTicks);
  loop.start(handler);
  loop.join();
  const LoopStats& stats = loop.stats();
  EXPECT_EQ(stats.ticks, kTicks);
  EXPECT_EQ(stats.compute.count(), kTicks);
  EXPECT_EQ(stats.wakeup_latency.count(), kTicks);
  EXPECT_EQ(stats.wakeup_latency.invalid_count(), 0U);  // an absolute sleep never wakes early
  EXPECT_FALSE(stats.realtime_applied);                 // kOff asks for nothing
  for (std::uint64_t i = 0; i < kTicks; ++i) ASSERT_EQ(handler.ticks[i], i);
  EXPECT_EQ(stats.last_release_ns - stats.first_release_ns,
            static_cast<std::int64_t>(kTicks - 1 + stats.skipped_periods) * loop.period_ns());
}

// A tick that sleeps 3.5 periods makes the next one start 2.5 periods late: one overrun (at
// least; a loaded machine may add more), at least two whole periods skipped, and every tick
// still released on the original grid.
TEST(FixedRateLoop, LateTickIsAnOverrunAndPhaseIsKept) {
  constexpr std::uint64_t kTicks = 20;
  LoopOptions options;
  options.rate_hz = 1000.0;
  options.max_ticks = kTicks;
  FixedRateLoop loop(options);
  RecordingHandler handler(kTicks);
  handler.sleep_at_tick = 5;
  handler.sleep_for = std::chrono::microseconds(3500);
  loop.start(handler);
  loop.join();
  const LoopStats& stats = loop.stats();
  EXPECT_EQ(stats.ticks, kTicks);
  EXPECT_GE(stats.overruns, 1U);
  EXPECT_GE(stats.skipped_periods, 2U);
  EXPECT_EQ(stats.last_release_ns - stats.first_release_ns,
            static_cast<std::int64_t>(kTicks - 1 + stats.skipped_periods) * loop.period_ns());
  for (std::uint64_t i = 0; i < kTicks; ++i) ASSERT_EQ(handler.ticks[i], i);  // no tick number lost
}

TEST(FixedRateLoop, LoopThreadDoesNotAllocate) {
  for (const bool simulated_time : {false, true}) {
    test::g_armed_allocations = 0;
    LoopOptions options;
    options.rate_hz = 2000.0;
    options.simulated_time = simulated_time;
    options.max_ticks = 200;
    FixedRateLoop loop(options);
    RecordingHandler handler(200);
    handler.arm_allocation_probe = true;
    handler.sleep_at_tick = 50;  // also exercise the overrun path
    handler.sleep_for = std::chrono::microseconds(simulated_time ? 0 : 2000);
    loop.start(handler);
    loop.join();
    EXPECT_EQ(loop.stats().ticks, 200U);
    EXPECT_EQ(test::g_armed_allocations.load(), 0U) << "simulated_time " << simulated_time;
  }
}

TEST(FixedRateLoop, ProbeDetectsAnAllocatingTick) {  // the probe itself works
  class Allocating : public TickHandler {
   public:
    TickAction on_tick(std::uint64_t, double) noexcept override {
      test::t_allocation_probe_armed = true;
      grown.push_back(1);  // an unreserved vector: allocates
      return TickAction::kStop;
    }
    std::vector<int> grown;
  } handler;
  test::g_armed_allocations = 0;
  FixedRateLoop loop(simulated(1));
  loop.start(handler);
  loop.join();
  EXPECT_GE(test::g_armed_allocations.load(), 1U);
}

TEST(FixedRateLoop, RejectsBadRate) {
  for (const double rate : {0.0, -1000.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    LoopOptions options;
    options.rate_hz = rate;
    EXPECT_THROW(FixedRateLoop{options}, std::invalid_argument) << rate;
  }
}

TEST(FixedRateLoop, StartTwiceThrows) {
  FixedRateLoop loop(simulated(1));
  RecordingHandler handler(1);
  loop.start(handler);
  EXPECT_THROW(loop.start(handler), std::logic_error);
  loop.join();
}

// Whether SCHED_FIFO is allowed depends on the machine (containers usually refuse it): kTry
// must run either way, and say why when it could not apply everything.
TEST(FixedRateLoop, TryRealtimeRunsWhetherOrNotItIsAllowed) {
  LoopOptions options;
  options.realtime = RealtimeMode::kTry;
  options.priority = 10;
  options.max_ticks = 20;
  FixedRateLoop loop(options);
  RecordingHandler handler(20);
  ASSERT_NO_THROW(loop.start(handler));
  loop.join();
  EXPECT_EQ(loop.stats().ticks, 20U);
  EXPECT_EQ(loop.stats().realtime_applied, loop.warnings().empty());
  for (const auto& warning : loop.warnings()) {
    EXPECT_FALSE(warning.empty());
    std::cout << "[ info     ] " << warning << '\n';  // what this machine refused, for the log
  }
}

TEST(FixedRateLoop, RequireRealtimeFailsWithTheReason) {
  LoopOptions options;
  options.realtime = RealtimeMode::kRequire;
  options.priority = 1000;  // outside SCHED_FIFO's range on every Linux: fails for certain
  options.max_ticks = 20;
  FixedRateLoop loop(options);
  RecordingHandler handler(20);
  try {
    loop.start(handler);
    FAIL() << "start() should have thrown";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("priority 1000"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(handler.ticks.empty());  // the loop never ran
}

TEST(FixedRateLoop, RequireRealtimeEitherAppliesOrThrows) {
  LoopOptions options;
  options.realtime = RealtimeMode::kRequire;
  options.priority = 10;
  options.max_ticks = 20;
  FixedRateLoop loop(options);
  RecordingHandler handler(20);
  try {
    loop.start(handler);
    loop.join();
    EXPECT_TRUE(loop.stats().realtime_applied);
    EXPECT_EQ(loop.stats().ticks, 20U);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_TRUE(what.find("SCHED_FIFO") != std::string::npos ||
                what.find("mlockall") != std::string::npos)
        << what;
    EXPECT_TRUE(handler.ticks.empty());
  }
}

TEST(FixedRateLoop, SimulatedTimeIgnoresRealtimeWithAWarning) {
  LoopOptions options = simulated(10);
  options.realtime = RealtimeMode::kRequire;
  FixedRateLoop loop(options);
  RecordingHandler handler(10);
  ASSERT_NO_THROW(loop.start(handler));
  loop.join();
  EXPECT_EQ(loop.stats().ticks, 10U);
  EXPECT_FALSE(loop.stats().realtime_applied);
  ASSERT_EQ(loop.warnings().size(), 1U);
}

}  // namespace
}  // namespace teleop::app
