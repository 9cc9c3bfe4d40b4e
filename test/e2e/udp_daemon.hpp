#pragma once
// A real-time teleopd with master.source: udp on 127.0.0.1, and a sender that crafts datagrams
// for it (io::udp::encode: the wire format is tested in test/io), for the tests that judge what
// the daemon does with what arrives.

#include <arpa/inet.h>
#include <chrono>
#include <csignal>
#include <memory>
#include <netinet/in.h>
#include <string>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/io/udp/master_datagram.hpp>
#include <teleop/io/udp/udp_master.hpp>

#include "loopback_udp.hpp"
#include "mini_json.hpp"
#include "output_checks.hpp"
#include "run_teleopd.hpp"
#include "telemetry_csv.hpp"

namespace teleop::e2e {

/// One sender session: datagrams numbered from 1, stamped on this machine's monotonic clock
/// (the daemon's too, but it shares nothing with the sender: only the stamps' differences count).
class DatagramSender {
 public:
  DatagramSender(int port, std::uint32_t session)
      : fd_(::socket(AF_INET, SOCK_DGRAM, 0)), session_(session) {
    to_ = loopback_address(port);
  }
  ~DatagramSender() { ::close(fd_); }
  DatagramSender(const DatagramSender&) = delete;
  DatagramSender& operator=(const DatagramSender&) = delete;

  /// The next datagram of the session at x [m], stamped now + stamp_offset_s.
  void send(double x, double stamp_offset_s = 0.0) {
    send_numbered(++sequence_, x, io::udp::monotonic_now_s() + stamp_offset_s);
  }
  /// A datagram with the number and stamp given (the session's count stays where it is).
  void send_numbered(std::uint32_t sequence, double x, double stamp_s) {
    io::udp::MasterDatagram d;
    d.session = session_;
    d.sequence = sequence;
    d.stamp_s = stamp_s;
    d.position_m = {x, 0.0, 0.0};
    d.buttons = io::udp::kButtonEnable;
    std::array<std::uint8_t, io::udp::kMasterDatagramBytes> bytes{};
    io::udp::encode(d, bytes);
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): the sockets API's own cast
    const auto* to = reinterpret_cast<const sockaddr*>(&to_);
    ASSERT_EQ(::sendto(fd_, bytes.data(), bytes.size(), 0, to, sizeof to_),
              static_cast<ssize_t>(bytes.size()));
    ++sent_;
  }
  /// The next send() is numbered sequence + 1.
  void resume_after(std::uint32_t sequence) noexcept { sequence_ = sequence; }
  [[nodiscard]] std::uint32_t sequence() const noexcept { return sequence_; }
  [[nodiscard]] std::uint64_t sent() const noexcept { return sent_; }

 private:
  int fd_;
  sockaddr_in to_{};
  std::uint32_t session_;
  std::uint32_t sequence_{0};
  std::uint64_t sent_{0};
};

/// Datagrams at about rate_hz for duration_s (a pace, not a measurement: nothing asserts it).
template <class Send>
void paced(double duration_s, Send&& send, double rate_hz = 250.0) {
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
  for (auto next = std::chrono::steady_clock::now(); next < end;) {
    send();
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
}

/// max − min of column col over the rows [from, to).
inline double peak_to_peak(const Csv& csv, std::size_t col, std::size_t from, std::size_t to) {
  const auto [lo, hi] =
      std::minmax_element(csv.rows.begin() + static_cast<std::ptrdiff_t>(from),
                          csv.rows.begin() + static_cast<std::ptrdiff_t>(to),
                          [col](const auto& a, const auto& b) { return a[col] < b[col]; });
  return (*hi)[col] - (*lo)[col];
}

inline void pause_s(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

/// teleopd on sim.yaml (more: further arguments) with a UDP master on a free port, its log and
/// summary in dir; started and waited for until it logs.
class UdpDaemon {
 public:
  UdpDaemon(const std::string& dir, const std::vector<std::string>& more = {})
      : dir_(dir), port_(free_udp_port()) {
    std::vector<std::string> args{
        "--config",       std::string(TELEOP_SOURCE_DIR) + "/config/sim.yaml",
        "--duration",     "0",
        "--set",          "loop.realtime=off",
        "--set",          "master.source=udp",
        "--set",          "master.udp.port=" + std::to_string(port_),
        "--log",          dir + "/run.csv",
        "--summary-json", dir + "/s.json"};
    args.insert(args.end(), more.begin(), more.end());
    process_ = std::make_unique<Process>(args);
    EXPECT_TRUE(wait_for_first_row(dir + "/run.csv"));
  }
  [[nodiscard]] int port() const noexcept { return port_; }
  [[nodiscard]] Process& process() { return *process_; }
  /// SIGTERM, then the summary's master section (the whole summary in summary()).
  Json stop() {
    process_->signal(SIGTERM);
    result_ = process_->wait(30.0);
    EXPECT_EQ(result_.exit_code, 0) << result_.err;
    summary_ = parse_json(read_file(dir_ + "/s.json"));
    return summary_["master"];
  }
  [[nodiscard]] const Json& summary() const noexcept { return summary_; }
  [[nodiscard]] const RunResult& result() const noexcept { return result_; }

 private:
  std::string dir_;
  int port_;
  std::unique_ptr<Process> process_;
  RunResult result_;
  Json summary_;
};

}  // namespace teleop::e2e
