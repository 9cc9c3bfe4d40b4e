#pragma once
// The far side of teleopd's topics for tests: a participant on a domain of the test's own (from
// its pid, so parallel tests do not hear each other) with the shipped loopback config, and
// typed writers of the master's topics.

#include <array>
#include <chrono>
#include <fcntl.h>
#include <functional>
#include <optional>
#include <string>
#include <sys/file.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include <dds/dds.h>

#include <teleop/io/dds/client/topic_echo.hpp>
#include <teleop/io/dds/participant.hpp>

#include "geometry_msgs.h"
#include "sensor_msgs.h"

namespace teleop::test {

/// A domain for this test process alone: 1..230, starting from the pid (0 is left to people).
/// Two test processes whose pids agree modulo 230 would otherwise share a domain and hear each
/// other's masters (a daemon following another test's poses), so each domain is claimed with an
/// exclusive lock on a file in /tmp, held until the process ends; a taken one moves to the next.
inline std::uint32_t test_domain() {
  static const std::uint32_t domain = [] {
    constexpr std::uint32_t kDomains = 230;
    const auto start = static_cast<std::uint32_t>(::getpid()) % kDomains;
    for (std::uint32_t i = 0; i < kDomains; ++i) {
      const std::uint32_t d = 1U + (start + i) % kDomains;
      const std::string lock = "/tmp/teleop-test-dds-domain-" + std::to_string(d) + ".lock";
      const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the claim lasts
      ::close(fd);
    }
    return 1U + start;  // every domain claimed: share one rather than fail
  }();
  return domain;
}

inline std::string loopback_config() {
  return std::string(TELEOP_SOURCE_DIR) + "/config/cyclonedds-loopback.xml";
}

inline io::dds::DdsOptions test_options() {
  return {test_domain(), loopback_config()};
}

/// teleopd's arguments for a run on the test's domain as the DDS master's follower (sim.yaml, no
/// real-time scheduling, telemetry at 100 Hz).
inline std::vector<std::string> dds_daemon_args() {
  return {"--config",   std::string(TELEOP_SOURCE_DIR) + "/config/sim.yaml",
          "--set",      "master.source=dds",
          "--set",      "dds.domain=" + std::to_string(test_domain()),
          "--set",      "dds.config_file=" + loopback_config(),
          "--set",      "loop.realtime=off",
          "--set",      "master.max_age_s=0.5",
          "--set",      "dds.telemetry_rate_hz=100",
          "--duration", "120"};
}

/// teleopctl's arguments on the test's domain and config, then args.
inline std::vector<std::string> teleopctl_args(const std::vector<std::string>& args,
                                               double timeout_s) {
  std::vector<std::string> full{"--domain",     std::to_string(test_domain()),
                                "--dds-config", loopback_config(),
                                "--timeout",    std::to_string(timeout_s)};
  full.insert(full.end(), args.begin(), args.end());
  return full;
}

inline std::string teleopctl_path() {
  return std::string(TELEOP_BINARY_DIR) + "/teleopctl";
}

/// The position [m] in the newest message of a PoseStamped topic (rt/teleop/target_pose) that
/// arrives within 200 ms; std::nullopt when none does.
inline std::optional<std::array<double, 3>> newest_position(io::dds::TopicEcho& poses) {
  using namespace std::chrono_literals;
  const auto lines = poses.take(200ms);
  if (lines.empty()) return std::nullopt;
  std::array<double, 3> p{};
  const char* keys[] = {R"("x":)", R"("y":)", R"("z":)"};
  std::size_t at = lines.back().find(R"("position":{)");
  for (std::size_t i = 0; i < 3; ++i) {
    at = lines.back().find(keys[i], at);
    p[i] = std::stod(lines.back().substr(at + 4));
  }
  return p;
}

/// Polls until pred() holds or timeout passes; returns pred()'s last value.
inline bool wait_until(const std::function<bool()>& pred,
                       std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() >= deadline) return pred();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

/// The newest diagnostics from reader that satisfy pred, within the timeout (nullopt: none did).
inline std::optional<io::dds::DiagnosticsSnapshot> status_when(
    io::dds::DiagnosticsReader& reader,
    const std::function<bool(const io::dds::DiagnosticsSnapshot&)>& pred,
    std::chrono::milliseconds timeout = std::chrono::seconds(30)) {
  std::optional<io::dds::DiagnosticsSnapshot> last;
  wait_until(
      [&] {
        auto s = reader.next(std::chrono::milliseconds(200));
        if (s) last = s;
        return last && pred(*last);
      },
      timeout);
  if (last && pred(*last)) return last;
  return std::nullopt;
}

inline double wall_now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// A writer of one topic, with ROS's default QoS (reliable, keep last 10).
class Writer {
 public:
  Writer(const io::dds::Participant& p, const dds_topic_descriptor_t* desc, const char* topic) {
    const dds_entity_t t = dds_create_topic(p.handle(), desc, topic, nullptr, nullptr);
    dds_qos_t* qos = dds_create_qos();
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
    writer_ = dds_create_writer(p.handle(), t, qos, nullptr);
    dds_delete_qos(qos);
  }
  ~Writer() { (void)dds_delete(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  Writer(Writer&&) = delete;
  Writer& operator=(Writer&&) = delete;

  [[nodiscard]] bool matched() const {
    dds_publication_matched_status_t s{};
    return dds_get_publication_matched_status(writer_, &s) == DDS_RETCODE_OK && s.current_count > 0;
  }
  [[nodiscard]] dds_entity_t get() const { return writer_; }

 private:
  dds_entity_t writer_{0};
};

/// Publishes master poses and buttons as a master station would.
class MasterPeer {
 public:
  explicit MasterPeer(const io::dds::Participant& p)
      : pose_(p, &geometry_msgs_msg_dds__PoseStamped__desc, "rt/teleop/master_pose"),
        joy_(p, &sensor_msgs_msg_dds__Joy__desc, "rt/teleop/master_buttons") {}

  [[nodiscard]] bool matched() const { return pose_.matched() && joy_.matched(); }

  /// A pose at position p, quaternion q (x y z w), stamped stamp_s (ROS time).
  void pose(const std::array<double, 3>& p, const std::array<double, 4>& q, double stamp_s) {
    geometry_msgs_msg_dds__PoseStamped_ m{};
    m.header.stamp.sec = static_cast<int32_t>(stamp_s);
    m.header.stamp.nanosec =
        static_cast<uint32_t>((stamp_s - static_cast<double>(m.header.stamp.sec)) * 1e9);
    m.header.frame_id = const_cast<char*>("master");
    m.pose.position = {p[0], p[1], p[2]};
    m.pose.orientation = {q[0], q[1], q[2], q[3]};
    (void)dds_write(pose_.get(), &m);
  }
  void pose_now(const std::array<double, 3>& p) { pose(p, {0.0, 0.0, 0.0, 1.0}, wall_now_s()); }

  /// buttons[i] as given (an empty list is malformed for teleopd).
  void buttons(std::vector<int32_t> b) {
    sensor_msgs_msg_dds__Joy_ m{};
    m.header.frame_id = const_cast<char*>("");
    const auto n = static_cast<uint32_t>(b.size());
    m.buttons = {n, n, b.data(), false};
    (void)dds_write(joy_.get(), &m);
  }

 private:
  Writer pose_;
  Writer joy_;
};

}  // namespace teleop::test
