#pragma once
// rig-sim's parts in-process on their own thread: the drivers under test talk to it over a real
// pseudo-terminal and a real UDP socket on 127.0.0.1.

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <teleop/hw/ati/net_ft_sensor.hpp>
#include <teleop/hw/dynamixel/dynamixel_motor_set.hpp>
#include <teleop/hw/rig_sim/rig_sim.hpp>

namespace teleop::test {

struct RigOptions {
  std::vector<std::string> faults;    ///< --fault specs
  double latency_min_s{0.0};          ///< USB latency lower bound [s]
  double latency_max_s{0.0};          ///< upper bound [s]
  bool fast_sync_read{true};          ///< firmware with 0x8A
  std::uint16_t model{1020};          ///< what the motors answer with
  hw::rigsim::ScriptParams script{};  ///< the scripted plant
  int baud{4000000};                  ///< emulated [bit/s]
};

class RigThread {
 public:
  explicit RigThread(const RigOptions& options = {}) {
    for (const auto& f : options.faults) faults_.add(f);
    hw::rigsim::RigSimParams p;
    p.chain.model = options.model;
    p.chain.fast_sync_read = options.fast_sync_read;
    p.latency_min_s = options.latency_min_s;
    p.latency_max_s = options.latency_max_s;
    p.baud = options.baud;
    p.ft.port = 0;  // any free port on 127.0.0.1
    plant_ = std::make_unique<hw::rigsim::ScriptedPlant>(options.script);
    sim_ = std::make_unique<hw::rigsim::RigSim>(p, *plant_, faults_);
    thread_ = std::thread([this] { sim_->run(stop_); });
  }
  ~RigThread() { stop(); }
  RigThread(const RigThread&) = delete;
  RigThread& operator=(const RigThread&) = delete;
  RigThread(RigThread&&) = delete;
  RigThread& operator=(RigThread&&) = delete;

  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  /// Driver parameters that reach this rig.
  [[nodiscard]] hw::dynamixel::DynamixelMotorsParams motor_params() const {
    hw::dynamixel::DynamixelMotorsParams p;
    p.port.path = sim_->pty_path();
    p.port.baud = 4000000;
    p.latency_s = 0.5e-3;
    // CI shares two cores among many jobs: a generous margin, so a test of behaviour does not
    // fail on a scheduling delay (the bench keeps the 1 ms default; teleop-bench measures).
    p.reply_margin_s = 0.05;
    p.max_state_age_s = 0.2;
    p.max_consecutive_errors = 5;
    return p;
  }
  [[nodiscard]] hw::ati::NetFtParams ft_params() const {
    hw::ati::NetFtParams p;
    p.address = "127.0.0.1";
    p.port = sim_->ft_port();
    p.answer_timeout_s = 0.5;
    return p;
  }
  /// Counters are read after stop() (the rig thread owns them while running).
  [[nodiscard]] const hw::rigsim::RigSim& sim() const { return *sim_; }

 private:
  hw::rigsim::FaultSchedule faults_;
  std::unique_ptr<hw::rigsim::ScriptedPlant> plant_;
  std::unique_ptr<hw::rigsim::RigSim> sim_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace teleop::test
