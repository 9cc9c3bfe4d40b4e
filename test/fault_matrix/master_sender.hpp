#pragma once
// A UDP master for the fault matrix's master rows: datagrams (io/udp/master_datagram.hpp) to
// teleopd on 127.0.0.1, each pose from a script of the time since the first, stamped with this
// machine's monotonic clock as a bridge stamps them.

#include <arpa/inet.h>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <netinet/in.h>
#include <optional>
#include <sys/socket.h>
#include <thread>
#include <time.h>
#include <unistd.h>

#include <teleop/io/udp/master_datagram.hpp>

#include "loopback_udp.hpp"

namespace teleop::e2e {

/// One datagram the script sends at time t [s]; nullopt: nothing at this t.
struct MasterPose {
  std::uint32_t session{1};
  std::array<double, 3> position_m{};
};
using MasterScript = std::function<std::optional<MasterPose>(double t_s, long n)>;

/// Sends the script at rate_hz for duration_s (blocking), each session its own sequence.
inline void send_master(int port, double rate_hz, double duration_s, const MasterScript& script) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  const sockaddr_in to = loopback_address(port);
  std::array<std::uint32_t, 4> sequence{};
  const auto start = std::chrono::steady_clock::now();
  for (long n = 0;; ++n) {
    const auto due = start + std::chrono::duration<double>(static_cast<double>(n) / rate_hz);
    std::this_thread::sleep_until(due);
    const double t = static_cast<double>(n) / rate_hz;
    if (t >= duration_s) break;
    const std::optional<MasterPose> pose = script(t, n);
    if (!pose) continue;
    io::udp::MasterDatagram d;
    d.session = pose->session;
    d.sequence = sequence[pose->session % sequence.size()]++;
    timespec now{};
    ::clock_gettime(CLOCK_MONOTONIC, &now);
    d.stamp_s = static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
    d.position_m = pose->position_m;
    d.buttons = io::udp::kButtonEnable;
    std::array<std::uint8_t, io::udp::kMasterDatagramBytes> bytes{};
    io::udp::encode(d, bytes);
    ::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  }
  ::close(fd);
}

/// The slow sine the master rows follow: 3 mm along x at 0.2 Hz (3.8 mm/s at most).
inline std::array<double, 3> master_sine(double t_s) {
  return {0.003 * std::sin(2.0 * 3.14159265358979323846 * 0.2 * t_s), 0.0, 0.0};
}

}  // namespace teleop::e2e
