#include "master.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include <teleop/app/config/replay_file.hpp>
#include <teleop/io/dds/master_publisher.hpp>

#include "status.hpp"

namespace teleop::tools {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::uint32_t kClutchBit = 1U << 0U;
constexpr std::uint32_t kEnableBit = 1U << 1U;
constexpr std::uint32_t kButtonCount = 2;  // clutch and enable; a replay's mask may use more
constexpr double kButtonRepeatS = 0.5;     // buttons again, so a teleopd started later hears them
constexpr auto kLateBy = std::chrono::milliseconds(20);  // a lag beyond scheduling jitter

double wall_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::uint32_t button_count(std::uint32_t bits) {
  std::uint32_t n = kButtonCount;
  while (n < 32 && (bits >> n) != 0) ++n;
  return n;
}

// One pose to send at time_s after the start.
struct Step {
  double time_s;
  std::array<double, 3> position_m;
  std::array<double, 4> quaternion_xyzw;
  std::uint32_t buttons;
};

std::vector<Step> replay_steps(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot open the file");
  std::vector<Step> steps;
  for (const core::MasterSample& s : app::read_replay_csv(file, path)) {
    const Eigen::Quaterniond q(s.pose.rotation());
    const Eigen::Vector3d p = s.pose.translation();
    steps.push_back({s.stamp_s,
                     {p.x(), p.y(), p.z()},
                     {q.x(), q.y(), q.z(), q.w()},
                     s.buttons | (s.clutch ? kClutchBit : 0U)});
  }
  if (steps.empty()) throw std::runtime_error(path + ": no samples");
  return steps;
}

Step sine_step(const MasterOptions& o, double t_s, std::uint32_t buttons) {
  Step s{t_s, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 1.0}, buttons};
  s.position_m[static_cast<std::size_t>(o.axis - 'x')] =
      o.amplitude_m * std::sin(2.0 * std::numbers::pi * o.frequency_hz * t_s);
  return s;
}

}  // namespace

int run_master(io::dds::Participant& participant, const MasterOptions& o,
               std::chrono::milliseconds timeout, const std::atomic<bool>& stop) {
  std::vector<Step> replay;
  try {
    if (!o.replay.empty()) replay = replay_steps(o.replay);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleopctl: %s\n", e.what());
    return kExitUsage;
  }
  io::dds::MasterPublisher publisher(participant);
  const auto deadline = Clock::now() + timeout;
  while (!publisher.matched()) {
    if (stop.load() || Clock::now() >= deadline) {
      std::fprintf(stderr,
                   "teleopctl: no teleopd reads rt/teleop/master_pose on domain %u within %.3g s "
                   "(master.source: dds?)\n",
                   participant.options().domain, std::chrono::duration<double>(timeout).count());
      return kNoAnswer;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const std::uint32_t held = (o.clutch ? kClutchBit : 0U) | (o.enable ? kEnableBit : 0U);
  const bool send_buttons = !replay.empty() || held != 0;
  const double period_s = 1.0 / o.rate_hz;
  std::uint64_t sent = 0;
  std::uint64_t failed = 0;
  std::size_t index = 0;  // the replay's next row
  double next_buttons_s = 0.0;
  std::uint32_t last_buttons = ~0U;
  if (send_buttons) {
    // The buttons before the first pose, so that with --clutch not even the first one moves the
    // slave. A reader that has not yet matched this writer drops a sample yet acknowledges it
    // once it has: sent twice, each time until acknowledged, the second one surely arrived.
    last_buttons = replay.empty() ? held : replay.front().buttons | held;
    for (int i = 0; i < 2; ++i) {
      if (!publisher.publish_buttons(last_buttons, button_count(last_buttons), wall_s()) ||
          !publisher.flush(timeout)) {
        std::fprintf(stderr, "teleopctl: the buttons were not acknowledged within %.3g s\n",
                     std::chrono::duration<double>(timeout).count());
        return kNoAnswer;
      }
    }
    next_buttons_s = kButtonRepeatS;
  }
  std::fprintf(stderr, "teleopctl: publishing on rt/teleop/master_pose at %.4g Hz\n", o.rate_hz);
  auto start = Clock::now();
  for (std::uint64_t k = 0; !stop.load(); ++k) {
    Step step{};
    if (replay.empty()) {
      step = sine_step(o, static_cast<double>(k) * period_s, held);
    } else {
      if (index == replay.size()) break;
      step = replay[index++];  // rows at their own times, not at the rate
      step.buttons |= held;
    }
    const double t_s = step.time_s;
    if (o.duration_s > 0.0 && t_s > o.duration_s) break;
    const auto due =
        start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_s));
    // Late (this process was not scheduled): the motion resumes where it paused instead of
    // catching up in a burst, which teleopd would take as one step of the whole lag.
    const auto now_steady = Clock::now();
    if (now_steady > due + kLateBy) start += now_steady - due;
    std::this_thread::sleep_until(std::max(due, now_steady));
    const double now = wall_s();
    if (send_buttons && (step.buttons != last_buttons || t_s >= next_buttons_s)) {
      if (!publisher.publish_buttons(step.buttons, button_count(step.buttons), now)) ++failed;
      last_buttons = step.buttons;
      next_buttons_s = t_s + kButtonRepeatS;
    }
    if (publisher.publish_pose(step.position_m, step.quaternion_xyzw, now)) {
      ++sent;
    } else {
      ++failed;
    }
  }
  if (send_buttons && last_buttons != 0) {
    // Released on the way out: teleopd keeps the last buttons it heard, and a clutch left
    // pressed would hold the slave for the next master too.
    if (!publisher.publish_buttons(0, kButtonCount, wall_s()) || !publisher.flush(timeout)) {
      ++failed;
    }
  }
  std::printf("sent %llu poses, %llu failed writes\n", static_cast<unsigned long long>(sent),
              static_cast<unsigned long long>(failed));
  return failed == 0 ? kExitAccepted : kExitUsage;
}

}  // namespace teleop::tools
