#pragma once
// A simulated ATI Net F/T box on a UDP port of 127.0.0.1: RDT start (real-time and buffered),
// stop and bias, records at a fixed rate to whoever asked, with injected faults (drop,
// duplicate, reorder, status bits, stop streaming, a reboot that restarts the sequence, a record
// far ahead).

#include <array>
#include <cstdint>
#include <netinet/in.h>
#include <optional>

#include <teleop/core/types.hpp>
#include <teleop/hw/ati/rdt_codec.hpp>
#include <teleop/hw/rig_sim/fault_schedule.hpp>

namespace teleop::hw::rigsim {

struct NetFtServerParams {
  std::uint16_t port{hw::ati::kRdtPort};  ///< on 127.0.0.1; 0 = any free port
  double rate_hz{1000.0};                 ///< records per second while streaming
  double counts_per_force{1e6};           ///< [counts/N]
  double counts_per_torque{1e6};          ///< [counts/(N·m)]
};

struct NetFtCounters {
  std::uint64_t requests{0};    ///< valid requests received
  std::uint64_t malformed{0};   ///< datagrams that were not a request
  std::uint64_t starts{0};      ///< start requests
  std::uint64_t stops{0};       ///< stop requests
  std::uint64_t biases{0};      ///< bias commands
  std::uint64_t records{0};     ///< records sent
  std::uint64_t dropped{0};     ///< records a fault held back
  std::uint64_t duplicated{0};  ///< records sent twice
  std::uint64_t reordered{0};   ///< record pairs swapped
  std::uint64_t reboots{0};     ///< ft-reboot faults begun
};

class NetFtServer {
 public:
  NetFtServer(const NetFtServerParams& params, FaultSchedule& faults);
  ~NetFtServer();
  NetFtServer(const NetFtServer&) = delete;
  NetFtServer& operator=(const NetFtServer&) = delete;
  NetFtServer(NetFtServer&&) = delete;
  NetFtServer& operator=(NetFtServer&&) = delete;

  [[nodiscard]] int fd() const noexcept { return fd_; }
  [[nodiscard]] std::uint16_t port() const noexcept { return port_; }
  /// Reads the pending requests; true when a bias command came (the caller tares).
  bool receive(double now_s);
  /// Sends the record due at now_s, if streaming; the wrench is in the sensor frame.
  void stream(const Wrench& wrench, std::uint32_t device_status, double now_s);
  /// When the next record is due [s] (∞ when not streaming).
  [[nodiscard]] double next_due_s() const noexcept;
  [[nodiscard]] const NetFtCounters& counters() const noexcept { return counters_; }

 private:
  void send(const hw::ati::RdtRecord& record);
  /// True while an ft-reboot fault holds the box; when it ends, the counts start again at 1
  /// and the box waits for a start request, as a Net F/T does after a power cycle.
  bool rebooting(double now_s);

  NetFtServerParams params_;
  FaultSchedule& faults_;
  int fd_{-1};
  std::uint16_t port_{0};
  sockaddr_in client_{};
  bool streaming_{false};
  std::uint32_t remaining_{0};  // 0: until stopped
  double next_s_{0.0};
  std::uint32_t rdt_sequence_{0};
  std::uint32_t ft_sequence_{0};
  std::optional<hw::ati::RdtRecord> held_;  // the first of a reordered pair
  bool rebooting_{false};
  NetFtCounters counters_{};
};

}  // namespace teleop::hw::rigsim
