#pragma once
// rig-sim's event loop: the motor chain on a pseudo-terminal and the Net F/T on UDP loopback,
// both fed by one plant stepped at a fixed rate. A pty has no baud rate: replies are held back
// by the wire time they would take at the configured baud, plus the U2D2's USB latency drawn
// uniformly from [latency_min_s, latency_max_s].

#include <atomic>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <teleop/hw/rig_sim/fault_schedule.hpp>
#include <teleop/hw/rig_sim/motor_chain.hpp>
#include <teleop/hw/rig_sim/net_ft_server.hpp>
#include <teleop/hw/rig_sim/rig_plant.hpp>

namespace teleop::hw::rigsim {

struct RigSimParams {
  MotorChainParams chain;        ///< the motors
  NetFtServerParams ft;          ///< the F/T box
  int baud{4000000};             ///< emulated bus speed [bit/s]
  double latency_min_s{0.2e-3};  ///< USB latency, lower bound [s]
  double latency_max_s{1.5e-3};  ///< USB latency, upper bound [s]
  double step_s{1e-3};           ///< plant step [s]
  std::string link_path;         ///< a symlink to the pty ("" = none)
  std::uint64_t seed{1};         ///< latency jitter seed
};

class RigSim {
 public:
  /// Opens the pty and binds the UDP port; throws std::runtime_error.
  RigSim(const RigSimParams& params, RigPlant& plant, FaultSchedule& faults);
  ~RigSim();
  RigSim(const RigSim&) = delete;
  RigSim& operator=(const RigSim&) = delete;
  RigSim(RigSim&&) = delete;
  RigSim& operator=(RigSim&&) = delete;

  [[nodiscard]] const std::string& pty_path() const noexcept { return pty_path_; }
  [[nodiscard]] std::uint16_t ft_port() const noexcept { return ft_.port(); }
  /// Serves until stop is set or duration_s passes (≤ 0: no limit).
  void run(const std::atomic<bool>& stop, double duration_s = 0.0);

  [[nodiscard]] const ChainCounters& motor_counters() const noexcept { return chain_.counters(); }
  [[nodiscard]] const NetFtCounters& ft_counters() const noexcept { return ft_.counters(); }
  [[nodiscard]] const MotorChain& chain() const noexcept { return chain_; }
  /// What each motor received (MotorChainParams::record_wire).
  [[nodiscard]] const std::vector<WireEvent>& wire() const noexcept { return chain_.wire(); }
  /// Every counter and fault as one JSON object.
  [[nodiscard]] std::string stats_json() const;

 private:
  struct Pending {
    double due_s;
    std::vector<std::uint8_t> bytes;
  };
  void receive_serial(double now_s);
  double wire_s(std::size_t bytes) const noexcept {
    return static_cast<double>(bytes) * 10.0 / params_.baud;
  }

  RigSimParams params_;
  RigPlant& plant_;
  FaultSchedule& faults_;
  MotorChain chain_;
  NetFtServer ft_;
  int master_{-1};
  int slave_{-1};  // held open so the master never sees a hang-up between clients
  std::string pty_path_;
  std::vector<std::uint8_t> rx_;
  std::vector<Pending> pending_;
  std::vector<Reply> replies_;
  double wire_free_s_{0.0};
  std::mt19937_64 rng_;
  std::uint64_t late_deliveries_{0};
};

}  // namespace teleop::hw::rigsim
