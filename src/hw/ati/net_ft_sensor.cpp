#include <arpa/inet.h>
#include <array>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>
#include <utility>

#include <teleop/hw/ati/net_ft_sensor.hpp>
#include <teleop/hw/hardware_error.hpp>

namespace teleop::hw::ati {

namespace {

double now_s() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

std::string endpoint(const NetFtParams& p) {
  return p.address + ":" + std::to_string(p.port);
}

}  // namespace

NetFtSensor::NetFtSensor(NetFtParams params) : params_(std::move(params)) {}

NetFtSensor::~NetFtSensor() {
  deactivate();
  if (fd_ >= 0) ::close(fd_);
}

void NetFtSensor::configure() {
  sockaddr_in remote{};
  remote.sin_family = AF_INET;
  remote.sin_port = htons(params_.port);
  if (inet_pton(AF_INET, params_.address.c_str(), &remote.sin_addr) != 1) {
    throw HardwareError("hardware.ft.address: not an IPv4 address (got " + params_.address + ")");
  }
  if (params_.counts_per_force <= 0.0 || params_.counts_per_torque <= 0.0) {
    throw HardwareError("hardware.ft: counts_per_force and counts_per_torque must be > 0");
  }
  if (fd_ < 0) fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw HardwareError(std::string("hardware.ft: socket: ") + std::strerror(errno));
  if ((ntohl(remote.sin_addr.s_addr) >> 24) == 127) {
    // A box on loopback (the simulator): stay on loopback.
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
      throw HardwareError(std::string("hardware.ft: bind 127.0.0.1: ") + std::strerror(errno));
    }
  }
  // Connected: only the box's datagrams are received, and send() needs no address.
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&remote), sizeof remote) != 0) {
    throw HardwareError("hardware.ft: connect " + endpoint(params_) + ": " + std::strerror(errno));
  }
  // The box must answer before the motors get torque.
  const bool answered = await_record();
  send(RdtCommand::kStop);
  if (!answered) {
    throw HardwareError("hardware.ft: no RDT record from the Net F/T at " + endpoint(params_) +
                        " within " + std::to_string(params_.answer_timeout_s) +
                        " s (expected 36-byte records after a start request)");
  }
  stats_ = {};
  sequence_ = {};
}

void NetFtSensor::activate() {
  sequence_.restart();
  behind_run_ = 0;
  fault_seen_ = false;
  last_record_s_ = now_s();  // the silence timer starts now
  if (!send(RdtCommand::kStartRealtime)) {
    throw HardwareError("hardware.ft: cannot send the start request to " + endpoint(params_));
  }
  last_request_s_ = last_record_s_;
  active_ = true;
}

void NetFtSensor::deactivate() noexcept {
  if (!active_) return;
  active_ = false;
  send(RdtCommand::kStop);
}

bool NetFtSensor::send(RdtCommand command) noexcept {
  if (fd_ < 0) return false;
  std::array<std::uint8_t, kRdtRequestBytes> buf{};
  encode_request({command, 0}, buf);
  return ::send(fd_, buf.data(), buf.size(), MSG_DONTWAIT) == static_cast<ssize_t>(buf.size());
}

bool NetFtSensor::await_record() noexcept {
  const double deadline = now_s() + params_.answer_timeout_s;
  RdtRecord record;
  bool answered = false;
  while (!answered && now_s() < deadline) {
    send(RdtCommand::kStartRealtime);
    pollfd pfd{fd_, POLLIN, 0};
    ::poll(&pfd, 1, static_cast<int>(params_.resend_interval_s * 1000.0) + 1);
    answered = drain(record);
  }
  return answered;
}

bool NetFtSensor::drain(RdtRecord& record) noexcept {
  bool taken = false;
  std::array<std::uint8_t, 64> buf{};
  for (;;) {
    const ssize_t n = ::recv(fd_, buf.data(), buf.size(), MSG_DONTWAIT | MSG_TRUNC);
    if (n < 0) break;  // EAGAIN: drained (or ECONNREFUSED: nobody there yet)
    RdtRecord r;
    if (static_cast<std::size_t>(n) > buf.size() ||
        !parse_record(std::span(buf).first(static_cast<std::size_t>(n)), r)) {
      ++stats_.malformed;
      continue;
    }
    if (sequence_.started()) {
      const std::int32_t d = sequence_.distance(r.rdt_sequence);
      if (d <= 0) {
        // A reordered record (one counted lost, arriving late) is counted once, as reordered,
        // and dropped: the newer record is already taken, and an older wrench must not replace
        // it. A duplicate is dropped; anything else behind is stale, or the start of a new count.
        const core::SequenceOrder order = sequence_.judge(r.rdt_sequence);
        if (order == core::SequenceOrder::kReordered) continue;
        if (d == 0) {
          ++stats_.duplicates;
          continue;
        }
        const bool rising =
            behind_run_ == 0 || sequence_difference(r.rdt_sequence, behind_last_) > 0;
        behind_run_ = rising ? behind_run_ + 1 : 1;
        behind_last_ = r.rdt_sequence;
        if (behind_run_ < kRestartRecords) {
          ++stats_.stale;
          continue;
        }
        ++stats_.restarts;  // a new count: taken up from this record
        sequence_.restart();
      } else if (d > kMaxGap) {
        ++stats_.restarts;
        sequence_.restart();
      }
    }
    behind_run_ = 0;
    sequence_.take(r.rdt_sequence);
    ++stats_.records;
    record = r;
    taken = true;
  }
  stats_.lost = sequence_.lost();
  stats_.reordered = sequence_.reordered();
  return taken;
}

HwResult NetFtSensor::read(FtReading& reading) noexcept {
  if (!active_) return HwResult::kNotActive;
  const double now = now_s();
  RdtRecord record;
  if (!drain(record)) {
    reading.fresh = false;
    if (now - last_record_s_ < params_.silence_timeout_s) return HwResult::kOk;
    if (now - last_request_s_ >= params_.resend_interval_s) {
      send(RdtCommand::kStartRealtime);  // the box may have lost the request, or rebooted
      sequence_.restart();               // a new stream counts from 1 again
      last_request_s_ = now;
      ++stats_.resends;
    }
    fault_seen_ = true;
    return HwResult::kTimeout;
  }
  last_record_s_ = now;
  const auto& c = record.counts;
  reading.sensor_W.force_N = Eigen::Vector3d(c[0], c[1], c[2]) / params_.counts_per_force;
  reading.sensor_W.torque_Nm = Eigen::Vector3d(c[3], c[4], c[5]) / params_.counts_per_torque;
  reading.stamp_s = now;
  reading.status = record.status;
  reading.sequence = record.rdt_sequence;
  reading.fresh = true;
  if ((record.status & params_.fault_status_mask) != 0) {
    ++stats_.status_faults;
    fault_seen_ = true;
    return HwResult::kDeviceError;
  }
  return HwResult::kOk;
}

RecoverResult NetFtSensor::recover() noexcept {
  if (!active_) return RecoverResult::kNothingToRecover;
  if (!fault_seen_) return RecoverResult::kNothingToRecover;
  sequence_.restart();
  behind_run_ = 0;
  const bool answered = await_record();
  last_request_s_ = now_s();
  if (!answered) return RecoverResult::kFailed;
  // The record is not handed out: the loop's next read() takes the newest as usual, and a
  // record whose status is still a fault faults again there.
  sequence_.restart();  // this stream's next record is accepted whatever its number
  last_record_s_ = now_s();
  fault_seen_ = false;
  return RecoverResult::kRecovered;
}

HwResult NetFtSensor::bias() noexcept {
  if (!active_) return HwResult::kNotActive;
  return send(RdtCommand::kSetBias) ? HwResult::kOk : HwResult::kCommError;
}

}  // namespace teleop::hw::ati
