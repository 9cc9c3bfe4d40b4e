#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <filesystem>
#include <poll.h>
#include <sstream>
#include <stdexcept>
#include <termios.h>
#include <unistd.h>

#include <teleop/hw/dynamixel/packet_codec.hpp>
#include <teleop/hw/dynamixel/serial_port.hpp>
#include <teleop/hw/rig_sim/rig_sim.hpp>

namespace teleop::hw::rigsim {

namespace dxl = hw::dynamixel;

RigSim::RigSim(const RigSimParams& params, RigPlant& plant, FaultSchedule& faults)
    : params_(params),
      plant_(plant),
      faults_(faults),
      chain_(params.chain, faults),
      ft_(params.ft, faults),
      rng_(params.seed) {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
    throw std::runtime_error(std::string("rig-sim: posix_openpt: ") + std::strerror(errno));
  }
  std::array<char, 128> name{};
  if (::ptsname_r(master_, name.data(), name.size()) != 0) {
    throw std::runtime_error("rig-sim: ptsname failed");
  }
  pty_path_ = name.data();
  slave_ = ::open(pty_path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  termios tio{};
  if (slave_ < 0 || ::tcgetattr(slave_, &tio) != 0) {
    throw std::runtime_error("rig-sim: cannot open " + pty_path_);
  }
  ::cfmakeraw(&tio);  // until the driver sets its own: no echo of a stray byte
  ::tcsetattr(slave_, TCSANOW, &tio);
  if (!params_.link_path.empty()) {
    std::error_code ec;
    std::filesystem::remove(params_.link_path, ec);
    std::filesystem::create_symlink(pty_path_, params_.link_path, ec);
    if (ec) {
      throw std::runtime_error("rig-sim: --link " + params_.link_path + ": " + ec.message());
    }
  }
  if (params_.latency_max_s < params_.latency_min_s || params_.latency_min_s < 0.0) {
    throw std::runtime_error("rig-sim: --latency: MIN:MAX with 0 <= MIN <= MAX");
  }
}

RigSim::~RigSim() {
  if (!params_.link_path.empty()) {
    std::error_code ec;
    std::filesystem::remove(params_.link_path, ec);
  }
  if (slave_ >= 0) ::close(slave_);
  if (master_ >= 0) ::close(master_);
}

void RigSim::receive_serial(double now_s) {
  std::array<std::uint8_t, 4096> buf{};
  for (;;) {
    const ssize_t n = ::read(master_, buf.data(), buf.size());
    if (n <= 0) break;
    rx_.insert(rx_.end(), buf.begin(), buf.begin() + n);
  }
  std::array<std::uint8_t, dxl::kMaxPacketBytes> scratch{};
  std::uniform_real_distribution<double> latency(params_.latency_min_s, params_.latency_max_s);
  for (;;) {
    dxl::Packet packet;
    const dxl::ParseOutcome o = dxl::parse_packet(rx_, scratch, packet);
    const auto packet_bytes = o.consumed - o.skipped;
    rx_.erase(rx_.begin(), rx_.begin() + static_cast<std::ptrdiff_t>(o.consumed));
    if (o.result == dxl::ParseResult::kNeedMore) break;
    if (o.result == dxl::ParseResult::kCrcError) chain_.count_crc_error();
    if (o.result != dxl::ParseResult::kPacket) continue;
    // The request occupies the wire after whatever is still on it.
    double t = std::max(now_s, wire_free_s_) + wire_s(packet_bytes);
    replies_.clear();
    chain_.handle(packet, now_s, replies_);
    double delivered = pending_.empty() ? 0.0 : pending_.back().due_s;
    for (Reply& r : replies_) {
      t += r.extra_delay_s + wire_s(r.bytes.size());
      // The USB side adds its latency on the way to the host, never reordering replies.
      delivered = std::max(delivered, t + latency(rng_));
      pending_.push_back({delivered, std::move(r.bytes)});
    }
    wire_free_s_ = t;
  }
}

void RigSim::run(const std::atomic<bool>& stop, double duration_s) {
  const double t0 = dxl::monotonic_s();
  double next_step = 0.0;
  hw::MotorState motors;
  std::uint32_t status = 0;
  Wrench wrench;
  plant_.motor_state(motors);  // the tables read where the motors rest before the first step
  chain_.update(motors, 0.0);
  while (!stop.load(std::memory_order_relaxed)) {
    double now = dxl::monotonic_s() - t0;
    if (duration_s > 0.0 && now >= duration_s) break;
    receive_serial(now);
    std::size_t sent = 0;
    while (sent < pending_.size() && pending_[sent].due_s <= now) {
      const auto& bytes = pending_[sent].bytes;
      if (::write(master_, bytes.data(), bytes.size()) < 0 && errno != EAGAIN) break;
      if (now - pending_[sent].due_s > 1e-3) ++late_deliveries_;
      ++sent;
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(sent));
    if (ft_.receive(now)) plant_.tare();
    while (now >= next_step) {
      plant_.command(chain_.command());
      plant_.step(params_.step_s);
      plant_.motor_state(motors);
      chain_.update(motors, now);
      wrench = plant_.wrench(status);
      next_step += params_.step_s;
    }
    ft_.stream(wrench, status, now);

    double wake = std::min(next_step, ft_.next_due_s());
    if (!pending_.empty()) wake = std::min(wake, pending_.front().due_s);
    now = dxl::monotonic_s() - t0;
    const double wait = std::clamp(wake - now, 0.0, 0.01);
    std::array<pollfd, 2> fds{{{master_, POLLIN, 0}, {ft_.fd(), POLLIN, 0}}};
    timespec ts{};
    ts.tv_nsec = static_cast<long>(wait * 1e9);
    ::ppoll(fds.data(), fds.size(), &ts, nullptr);
  }
  receive_serial(dxl::monotonic_s() - t0);  // what the host sent last (torque off) still counts
}

std::string RigSim::stats_json() const {
  const ChainCounters& m = chain_.counters();
  const NetFtCounters& f = ft_.counters();
  std::ostringstream out;
  out << "{\"motors\":{\"packets\":" << m.packets << ",\"crc_errors\":" << m.crc_errors
      << ",\"goal_writes\":" << m.goal_writes << ",\"profile_writes\":" << m.profile_writes
      << ",\"sync_reads\":" << m.sync_reads << ",\"fast_sync_reads\":" << m.fast_sync_reads
      << ",\"replies\":" << m.replies << ",\"dropped_replies\":" << m.dropped_replies
      << ",\"watchdog_trips\":" << m.watchdog_trips << ",\"late_deliveries\":" << late_deliveries_
      << "},\"ft\":{\"requests\":" << f.requests << ",\"malformed\":" << f.malformed
      << ",\"starts\":" << f.starts << ",\"stops\":" << f.stops << ",\"biases\":" << f.biases
      << ",\"records\":" << f.records << ",\"dropped\":" << f.dropped
      << ",\"duplicated\":" << f.duplicated << ",\"reordered\":" << f.reordered
      << ",\"reboots\":" << f.reboots << "},\"faults\":[";
  bool first = true;
  for (const Fault& fault : faults_.faults()) {
    out << (first ? "" : ",") << "{\"spec\":\"" << fault.spec << "\",\"applied\":" << fault.applied
        << "}";
    first = false;
  }
  out << "]}";
  return out.str();
}

}  // namespace teleop::hw::rigsim
