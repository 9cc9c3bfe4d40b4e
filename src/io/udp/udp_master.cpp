#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <netinet/in.h>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <system_error>
#include <unistd.h>

#include <teleop/io/udp/udp_master.hpp>

namespace teleop::io::udp {
namespace {

// The datagram's button bits are every master's (the check reads the enable bit from them).
static_assert(kButtonClutch == core::kMasterButtonClutch &&
              kButtonEnable == core::kMasterButtonEnable);

// How often the receive thread looks at the stop flag while the socket is quiet.
constexpr int kPollTimeoutMs = 50;
// Room for any datagram up to a typical MTU; MSG_TRUNC reports a longer one's true size.
constexpr std::size_t kReceiveBufferBytes = 2048;

std::runtime_error bind_error(const UdpMasterParams& p, const char* what, int error) {
  return std::runtime_error("UDP master " + p.address + ":" + std::to_string(p.port) + ": " + what +
                            (error != 0 ? ": " + std::system_category().message(error) : ""));
}

}  // namespace

bool is_ipv4_address(const std::string& text) noexcept {
  in_addr address{};
  return inet_pton(AF_INET, text.c_str(), &address) == 1;
}

double monotonic_now_s() noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

UdpMaster::UdpMaster(const UdpMasterParams& params) : params_(params), check_(params.check) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(params.port);
  if (inet_pton(AF_INET, params.address.c_str(), &addr.sin_addr) != 1) {
    throw bind_error(params, "not an IPv4 address", 0);
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw bind_error(params, "cannot open a socket", errno);
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): the sockets API's own cast
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const int error = errno;
    ::close(fd_);
    throw bind_error(params, "cannot bind", error);
  }
  socklen_t length = sizeof addr;
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): as above
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &length);
  port_ = ntohs(addr.sin_port);
  thread_ = std::thread([this] { receive_loop(); });
}

UdpMaster::~UdpMaster() {
  stop_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
  ::close(fd_);
}

void UdpMaster::read(double time_s, core::MasterSample& sample) noexcept {
  if (newest_.read(latest_)) has_sample_ = true;
  if (!has_sample_) {
    sample.valid = false;
    return;
  }
  sample = latest_;
  // The same instant in the caller's time: its age is what the watchdog judges.
  sample.stamp_s = time_s - (monotonic_now_s() - latest_.stamp_s);
}

UdpMasterCounts UdpMaster::counts() const {
  const std::lock_guard lock(counts_mutex_);
  return published_counts_;
}

void UdpMaster::receive_loop() noexcept {
  std::array<std::uint8_t, kReceiveBufferBytes> buffer{};
  while (!stop_.load(std::memory_order_acquire)) {
    pollfd p{.fd = fd_, .events = POLLIN, .revents = 0};
    if (::poll(&p, 1, kPollTimeoutMs) <= 0) continue;
    // Drain: every datagram is judged and counted; the newest accepted one is what read() sees.
    for (;;) {
      const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC);
      if (n < 0) {
        if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++working_.receive_errors;
        break;
      }
      const auto size = std::min(static_cast<std::size_t>(n), buffer.size());
      handle(std::span<const std::uint8_t>(buffer.data(), size), monotonic_now_s());
    }
    working_.lost = sequence_.lost();
    working_.sessions = sequence_.sessions();
    working_.check = check_.counts();
    const std::lock_guard lock(counts_mutex_);
    published_counts_ = working_;
  }
}

void UdpMaster::handle(std::span<const std::uint8_t> bytes, double receive_s) noexcept {
  ++working_.datagrams;
  MasterDatagram d;
  const DatagramReject malformed = decode(bytes, d);
  if (malformed != DatagramReject::kOk) {
    ++working_.malformed[static_cast<std::size_t>(malformed)];
    return;
  }
  const SequenceResult order = sequence_.update(d.session, d.sequence);
  if (order == SequenceResult::kReplayed) {
    ++working_.replayed;
    return;
  }
  if (order == SequenceResult::kNewSession) {  // a restarted sender: a new clock, no history
    clock_.reset();
    check_.reset();
  }
  // The check runs on the sender's clock, so order and time steps are the sender's own (the
  // mapping's offset moves, which would reorder close samples); only the age comes from it.
  const double stamp_here_s = clock_.to_receiver(d.stamp_s, receive_s);
  core::RawMasterSample raw;
  raw.stamp_s = d.stamp_s;
  raw.position_m = d.position_m;
  raw.quaternion_xyzw = d.quaternion_xyzw;
  raw.clutch = (d.buttons & kButtonClutch) != 0;
  raw.buttons = d.buttons;
  core::MasterSample sample;
  const double receive_there_s = d.stamp_s + (receive_s - stamp_here_s);
  if (check_.update(raw, receive_there_s, sample) != core::MasterReject::kNone) return;
  clock_.accepted(d.stamp_s, receive_s);
  sample.stamp_s = stamp_here_s;
  newest_.publish(sample);
}

}  // namespace teleop::io::udp
