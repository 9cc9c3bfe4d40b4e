#pragma once
// UDP on 127.0.0.1 for the tests that send datagrams to a teleopd (the UDP master's e2e tests,
// the fault matrix's master rows): a free port, and the address to send to.

#include <arpa/inet.h>
#include <cstdint>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace teleop::e2e {

/// 127.0.0.1:port.
inline sockaddr_in loopback_address(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  return a;
}

/// A UDP port nothing on 127.0.0.1 uses now (the system's pick, released for teleopd).
inline int free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a = loopback_address(0);
  socklen_t n = sizeof a;
  // NOLINTBEGIN(cppcoreguidelines-pro-type-reinterpret-cast): the sockets API's own casts
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  // NOLINTEND(cppcoreguidelines-pro-type-reinterpret-cast)
  ::close(fd);
  return ntohs(a.sin_port);
}

}  // namespace teleop::e2e
