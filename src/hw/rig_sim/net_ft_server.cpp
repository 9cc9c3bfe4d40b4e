#include <arpa/inet.h>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <unistd.h>

#include <teleop/hw/rig_sim/net_ft_server.hpp>

namespace teleop::hw::rigsim {

namespace ati = hw::ati;

NetFtServer::NetFtServer(const NetFtServerParams& params, FaultSchedule& faults)
    : params_(params), faults_(faults) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("rig-sim: socket: ") + std::strerror(errno));
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // loopback only: a simulator, not a box
  local.sin_port = htons(params_.port);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int e = errno;
    ::close(fd_);
    throw std::runtime_error("rig-sim: --ft-port " + std::to_string(params_.port) +
                             ": cannot bind 127.0.0.1: " + std::strerror(e));
  }
  socklen_t len = sizeof local;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &len);
  port_ = ntohs(local.sin_port);
}

NetFtServer::~NetFtServer() {
  if (fd_ >= 0) ::close(fd_);
}

bool NetFtServer::receive(double now_s) {
  bool bias = false;
  std::array<std::uint8_t, 64> buf{};
  for (;;) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd_, buf.data(), buf.size(), MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) break;
    ati::RdtRequest request;
    if (static_cast<std::size_t>(n) > buf.size() ||
        !ati::parse_request(std::span(buf).first(static_cast<std::size_t>(n)), request)) {
      ++counters_.malformed;
      continue;
    }
    ++counters_.requests;
    if (rebooting(now_s)) continue;  // nobody listens while it starts
    switch (request.command) {
      case ati::RdtCommand::kStartRealtime:
      case ati::RdtCommand::kStartBuffered:
        ++counters_.starts;
        if (faults_.peek(FaultKind::kStopStreaming, 0, now_s) != nullptr) break;  // deaf
        client_ = from;
        if (!streaming_) next_s_ = now_s;
        streaming_ = true;
        remaining_ = request.sample_count;
        break;
      case ati::RdtCommand::kStop:
        ++counters_.stops;
        streaming_ = false;
        break;
      case ati::RdtCommand::kSetBias:
        ++counters_.biases;
        bias = true;
        break;
    }
  }
  return bias;
}

double NetFtServer::next_due_s() const noexcept {
  return streaming_ ? next_s_ : std::numeric_limits<double>::infinity();
}

void NetFtServer::send(const ati::RdtRecord& record) {
  std::array<std::uint8_t, ati::kRdtRecordBytes> buf{};
  ati::encode_record(record, buf);
  if (::sendto(fd_, buf.data(), buf.size(), 0, reinterpret_cast<const sockaddr*>(&client_),
               sizeof client_) == static_cast<ssize_t>(buf.size())) {
    ++counters_.records;
  }
}

bool NetFtServer::rebooting(double now_s) {
  if (faults_.peek(FaultKind::kFtReboot, 0, now_s) != nullptr) {
    if (!rebooting_) ++counters_.reboots;
    rebooting_ = true;
    streaming_ = false;
    held_.reset();
    return true;
  }
  if (rebooting_) {
    rebooting_ = false;
    rdt_sequence_ = 0;  // the first record after the reboot is number 1
    ft_sequence_ = 0;
  }
  return false;
}

void NetFtServer::stream(const Wrench& wrench, std::uint32_t device_status, double now_s) {
  if (rebooting(now_s) || !streaming_ || now_s < next_s_) return;
  next_s_ += 1.0 / params_.rate_hz;
  if (next_s_ < now_s) next_s_ = now_s;  // fell behind: no burst
  if (faults_.peek(FaultKind::kStopStreaming, 0, now_s) != nullptr) {
    streaming_ = false;
    return;
  }
  ati::RdtRecord r;
  r.rdt_sequence = ++rdt_sequence_;
  if (faults_.take(FaultKind::kSkipSequence, 0, now_s) != nullptr) r.rdt_sequence += 1000000U;
  r.ft_sequence = (ft_sequence_ += 7);  // the box samples faster than it sends
  r.status = device_status;
  if (const Fault* f = faults_.take(FaultKind::kStatusBits, 0, now_s)) r.status |= f->bits;
  const auto counts = [](double v, double per) {
    return static_cast<std::int32_t>(std::clamp(std::lround(v * per), -2147483647L, 2147483647L));
  };
  for (int k = 0; k < 3; ++k) {
    r.counts[static_cast<std::size_t>(k)] = counts(wrench.force_N[k], params_.counts_per_force);
    r.counts[static_cast<std::size_t>(k + 3)] =
        counts(wrench.torque_Nm[k], params_.counts_per_torque);
  }
  if (remaining_ > 0 && --remaining_ == 0) streaming_ = false;
  if (faults_.take(FaultKind::kDropRecord, 0, now_s) != nullptr) {
    ++counters_.dropped;
    return;
  }
  if (held_) {
    send(r);
    send(*held_);  // the older one arrives second
    held_.reset();
    ++counters_.reordered;
    return;
  }
  if (faults_.take(FaultKind::kReorderRecords, 0, now_s) != nullptr) {
    held_ = r;
    return;
  }
  send(r);
  if (faults_.take(FaultKind::kDuplicateRecord, 0, now_s) != nullptr) {
    send(r);
    ++counters_.duplicated;
  }
}

}  // namespace teleop::hw::rigsim
