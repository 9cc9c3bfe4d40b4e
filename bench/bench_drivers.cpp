// The hardware drivers' cost per tick: bytes on the wire for six motors against the minimum of
// the protocol, and the drivers' own CPU time over a real pty (against rig-sim's motor chain,
// which emulates the wire time at the baud and, optionally, the U2D2's USB latency) and a real
// UDP socket on 127.0.0.1. Wall time of the bus benchmark = one bus cycle; its CPU time is the
// bus thread's alone (rig-sim runs on another thread).

#include <array>
#include <atomic>
#include <chrono>
#include <memory>
#include <pthread.h>
#include <thread>

#include <benchmark/benchmark.h>

#include <teleop/hw/ati/net_ft_sensor.hpp>
#include <teleop/hw/dynamixel/dynamixel_bus.hpp>
#include <teleop/hw/rig_sim/rig_sim.hpp>

namespace {

namespace dxl = teleop::hw::dynamixel;
namespace rs = teleop::hw::rigsim;

constexpr std::array<std::uint8_t, 6> kIds{1, 2, 3, 4, 5, 6};

// What one cycle puts on the wire, both directions.
void BM_WireBytesPerTick(benchmark::State& state) {
  std::array<std::uint8_t, dxl::kMaxPacketBytes> buf{};
  std::array<std::uint8_t, 4 * 6> goals{};
  std::size_t write = 0;
  std::size_t request = 0;
  for (auto _ : state) {
    write = dxl::encode_sync_write(buf, dxl::address::kGoalPosition, 4, kIds, goals);
    request = dxl::encode_sync_read(buf, dxl::kStateAddress, dxl::kStateBytes, kIds, true);
    benchmark::DoNotOptimize(buf);
  }
  const auto fast_reply = [](std::size_t bytes) { return dxl::kHeaderBytes + 1 + 6 * (bytes + 4); };
  const auto sync_replies = [](std::size_t bytes) { return 6 * (dxl::kHeaderBytes + 4 + bytes); };
  const std::size_t fast = write + request + fast_reply(dxl::kStateBytes);
  const std::size_t sync = write + request + sync_replies(dxl::kStateBytes);
  // The minimum: goal positions out, present positions back in one fast reply (4 bytes each).
  const std::size_t minimum = write + request + fast_reply(4);
  state.counters["bytes_fast"] = static_cast<double>(fast);
  state.counters["bytes_sync"] = static_cast<double>(sync);
  state.counters["bytes_minimum"] = static_cast<double>(minimum);
  state.counters["wire_us_fast_4M"] = static_cast<double>(fast) * 10.0 / 4.0;
  state.counters["wire_us_fast_1M"] = static_cast<double>(fast) * 10.0;
}
BENCHMARK(BM_WireBytesPerTick);

// The bench PC runs the bus and its peers under SCHED_FIFO; where allowed, so does this
// benchmark, or a loaded machine's scheduler would be measured rather than the bus.
bool make_fifo(pthread_t thread, int priority) {
  sched_param sp{};
  sp.sched_priority = priority;
  return pthread_setschedparam(thread, SCHED_FIFO, &sp) == 0;
}

class ScopedFifo {
 public:
  explicit ScopedFifo(int priority) {
    pthread_getschedparam(pthread_self(), &policy_, &param_);
    applied_ = make_fifo(pthread_self(), priority);
  }
  ~ScopedFifo() { pthread_setschedparam(pthread_self(), policy_, &param_); }
  ScopedFifo(const ScopedFifo&) = delete;
  ScopedFifo& operator=(const ScopedFifo&) = delete;
  ScopedFifo(ScopedFifo&&) = delete;
  ScopedFifo& operator=(ScopedFifo&&) = delete;
  [[nodiscard]] bool applied() const { return applied_; }

 private:
  int policy_{SCHED_OTHER};
  sched_param param_{};
  bool applied_{false};
};

struct Rig {
  explicit Rig(int baud, double latency_max_s, bool fast) {
    rs::RigSimParams p;
    p.baud = baud;
    p.latency_min_s = latency_max_s > 0.0 ? 0.2e-3 : 0.0;
    p.latency_max_s = latency_max_s;
    p.chain.fast_sync_read = fast;
    p.ft.port = 0;
    sim = std::make_unique<rs::RigSim>(p, plant, faults);
    thread = std::thread([this] { sim->run(stop); });
    fifo = make_fifo(thread.native_handle(), 70);
  }
  ~Rig() {
    stop = true;
    thread.join();
  }
  Rig(const Rig&) = delete;
  Rig& operator=(const Rig&) = delete;
  Rig(Rig&&) = delete;
  Rig& operator=(Rig&&) = delete;

  rs::ScriptedPlant plant{rs::ScriptParams{}};
  rs::FaultSchedule faults;
  std::unique_ptr<rs::RigSim> sim;
  std::atomic<bool> stop{false};
  std::thread thread;
  bool fifo{false};
};

// One bus cycle as the bus thread runs it: sync write of goals, (fast) sync read of the state.
// Args: baud, U2D2 latency upper bound [µs] (0: none), fast sync read (1) or sync read (0).
void BM_DynamixelBusCycle(benchmark::State& state) {
  const int baud = static_cast<int>(state.range(0));
  const bool fast = state.range(2) != 0;
  Rig rig(baud, static_cast<double>(state.range(1)) * 1e-6, fast);
  const ScopedFifo fifo(80);
  dxl::SerialPort port({rig.sim->pty_path(), baud, "/sys"});
  dxl::BusTiming timing;
  timing.baud = baud;
  timing.latency_s = 2e-3;
  timing.margin_s = 20e-3;  // a shared CI machine: a failed cycle is counted, not hidden
  dxl::DynamixelBus bus(port, timing);
  std::array<std::uint8_t, 4 * 6> goals{};
  std::array<std::uint8_t, dxl::kStateBytes * 6> data{};
  std::array<std::uint8_t, 6> errors{};
  std::array<dxl::BusResult, 6> results{};
  std::uint64_t failed = 0;
  for (auto _ : state) {
    bus.sync_write(dxl::address::kGoalPosition, 4, kIds, goals);
    if (bus.sync_read(dxl::kStateAddress, dxl::kStateBytes, kIds, data, errors, results, fast) !=
        dxl::BusResult::kOk) {
      ++failed;
    }
  }
  state.counters["failed_cycles"] = static_cast<double>(failed);
  state.counters["fifo"] = fifo.applied() && rig.fifo ? 1.0 : 0.0;
  state.counters["tx_bytes_per_cycle"] =
      static_cast<double>(bus.counters().tx_bytes) / static_cast<double>(state.iterations());
  state.counters["rx_bytes_per_cycle"] =
      static_cast<double>(bus.counters().rx_bytes) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DynamixelBusCycle)
    ->ArgNames({"baud", "latency_us", "fast"})
    ->Args({1000000, 0, 1})
    ->Args({4000000, 0, 1})
    ->Args({4000000, 0, 0})
    ->Args({1000000, 1500, 1})
    ->Args({4000000, 1500, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

// One loop tick of the Net F/T driver: drain the socket (one record a millisecond arrives).
void BM_NetFtRead(benchmark::State& state) {
  Rig rig(4000000, 0.0, true);
  const ScopedFifo fifo(80);
  teleop::hw::ati::NetFtParams p;
  p.address = "127.0.0.1";
  p.port = rig.sim->ft_port();
  teleop::hw::ati::NetFtSensor ft(p);
  ft.configure();
  ft.activate();
  teleop::hw::FtReading reading;
  std::uint64_t fresh = 0;
  for (auto _ : state) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));  // a tick's worth of records
    benchmark::DoNotOptimize(ft.read(reading));
    fresh += reading.fresh ? 1 : 0;
  }
  state.counters["fresh_fraction"] =
      static_cast<double>(fresh) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_NetFtRead)->Unit(benchmark::kMicrosecond);

}  // namespace
