#pragma once
// A sender on 127.0.0.1 for the UDP master's tests, and what they wait for.

#include <arpa/inet.h>
#include <chrono>
#include <netinet/in.h>
#include <span>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include <teleop/io/udp/udp_master.hpp>

namespace teleop::io::udp {

// Only so a broken receiver fails instead of hanging; nothing here measures time.
inline constexpr auto kGiveUpAfter = std::chrono::seconds(10);

class Sender {
 public:
  explicit Sender(std::uint16_t port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    to_.sin_family = AF_INET;
    to_.sin_port = htons(port);
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~Sender() { ::close(fd_); }
  Sender(const Sender&) = delete;
  Sender& operator=(const Sender&) = delete;
  Sender(Sender&&) = delete;
  Sender& operator=(Sender&&) = delete;

  void send(std::span<const std::uint8_t> bytes) {
    // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): the sockets API's own cast
    const auto* to = reinterpret_cast<const sockaddr*>(&to_);
    ASSERT_EQ(::sendto(fd_, bytes.data(), bytes.size(), 0, to, sizeof to_),
              static_cast<ssize_t>(bytes.size()));
  }
  void send(const MasterDatagram& d) {
    std::array<std::uint8_t, kMasterDatagramBytes> bytes{};
    encode(d, bytes);
    send(bytes);
  }

 private:
  int fd_;
  sockaddr_in to_{};
};

// A pose at x on the sender's clock now, the sequence given.
inline MasterDatagram datagram(std::uint32_t sequence, double x) {
  MasterDatagram d;
  d.session = 42;
  d.sequence = sequence;
  d.stamp_s = monotonic_now_s();
  d.position_m = {x, 0.0, 0.0};
  return d;
}

inline UdpMasterCounts wait_for_datagrams(const UdpMaster& master, std::uint64_t n) {
  const auto give_up = std::chrono::steady_clock::now() + kGiveUpAfter;
  UdpMasterCounts c = master.counts();
  while (c.datagrams < n && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    c = master.counts();
  }
  return c;
}

/// The counts once done(counts) holds, or after kGiveUpAfter: for a test that waits for one
/// verdict, which a datagram count cannot promise (a stray datagram from another test's sender to
/// a reused ephemeral port counts too, as malformed).
template <class Done>
UdpMasterCounts wait_for_counts(const UdpMaster& master, Done&& done) {
  const auto give_up = std::chrono::steady_clock::now() + kGiveUpAfter;
  UdpMasterCounts c = master.counts();
  while (!done(c) && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    c = master.counts();
  }
  return c;
}

inline UdpMasterParams loopback_any_port() {
  UdpMasterParams p;
  p.port = 0;
  return p;
}

inline std::size_t at(DatagramReject r) {
  return static_cast<std::size_t>(r);
}
inline std::size_t at(core::MasterReject r) {
  return static_cast<std::size_t>(r);
}

}  // namespace teleop::io::udp
