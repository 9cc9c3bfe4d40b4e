// Fuzzes the operator's side over DDS past Cyclone's deserialiser: the master's pose and Joy
// messages as dds_master_source reads them (master_message.hpp), the sample check every pose
// passes (core::MasterSampleCheck), and the command decoding of command_server
// (parse_command_kind). The input is a run of messages, each a tag byte and its fields: a pose
// as raw bits, a pose a small step from the last one (so that the order, age and jump checks
// are reached), a Joy, a command. Invariants: an accepted pose is finite, unit, newer than the
// last, within the step limit and the age; a refused one leaves the output and the check's
// state as they were (a copy taken before answers every probe alike); a command's name parses
// to the kind whose name it is, and nothing else parses.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>

#include <teleop/core/master_sample_check.hpp>
#include <teleop/io/operator_command.hpp>

#include "fuzz_support.hpp"
#include "master_message.hpp"

namespace core = teleop::core;
namespace io = teleop::io;
namespace dds = teleop::io::dds::detail;
using teleop::fuzz::ByteReader;

namespace {

struct Session {
  explicit Session(const core::MasterCheckParams& p) : check(p) {}
  core::MasterSampleCheck check;
  core::MasterSample buttons;  // the Joy state last taken, as dds_master_source keeps it
  // The last pose sent (the base of a small step) and the last accepted one.
  std::int32_t sec{1700000000};
  std::uint32_t nanosec{0};
  std::array<double, 3> position{0.1, 0.0, 0.2};
  std::array<double, 4> quaternion{0.0, 0.0, 0.0, 1.0};
  bool has_accepted{false};
  core::MasterSample accepted;
};

bool same_sample(const core::MasterSample& a, const core::MasterSample& b) {
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  bool same = bits(a.stamp_s) == bits(b.stamp_s) && a.clutch == b.clutch &&
              a.enabled == b.enabled && a.buttons == b.buttons && a.valid == b.valid;
  for (int i = 0; i < 16; ++i) same = same && bits(a.pose.data()[i]) == bits(b.pose.data()[i]);
  return same;
}

core::MasterSample poisoned() {
  core::MasterSample s;
  s.stamp_s = -99.0;
  s.pose.translation() = Eigen::Vector3d(7.0, 8.0, 9.0);
  s.clutch = true;
  s.enabled = false;
  s.buttons = 0xDEADBEEFU;
  s.valid = false;
  return s;
}

// Samples a check is asked after a refusal: the check and a copy taken before the refusal
// must answer each alike, or the refused sample changed what the check remembers.
std::array<core::RawMasterSample, 3> probes(const Session& s, const core::MasterCheckParams& p) {
  core::RawMasterSample base;
  if (s.has_accepted) {
    base.stamp_s = s.accepted.stamp_s;
    const Eigen::Vector3d t = s.accepted.pose.translation();
    base.position_m = {t.x(), t.y(), t.z()};
    const Eigen::Quaterniond q(s.accepted.pose.linear());
    base.quaternion_xyzw = {q.x(), q.y(), q.z(), q.w()};
  }
  std::array<core::RawMasterSample, 3> out{base, base, base};
  out[0].stamp_s += p.tick_s;  // the next tick, no motion
  out[1].stamp_s += p.tick_s;  // the next tick, moved a little more than a tick's step
  out[1].position_m[0] += 1.5 * p.max_translation_step_m / std::max(p.scale_position, 1e-9);
  out[2].stamp_s -= p.tick_s;  // older than the last
  return out;
}

void check_unchanged(const core::MasterSampleCheck& now, const core::MasterSampleCheck& before,
                     const Session& s) {
  for (const core::RawMasterSample& probe : probes(s, now.params())) {
    core::MasterSampleCheck a = now;
    core::MasterSampleCheck b = before;
    core::MasterSample out_a = poisoned();
    core::MasterSample out_b = poisoned();
    FUZZ_CHECK(a.update(probe, probe.stamp_s, out_a) == b.update(probe, probe.stamp_s, out_b));
    FUZZ_CHECK(same_sample(out_a, out_b));
  }
}

void judge_pose(Session& s, const core::RawMasterSample& raw, double receive_s) {
  const core::MasterSampleCheck before = s.check;
  core::MasterSample out = poisoned();
  const core::MasterReject reason = s.check.update(raw, receive_s, out);
  const auto index = static_cast<std::size_t>(reason);
  FUZZ_CHECK(index < core::kMasterRejectCount);
  FUZZ_CHECK(std::strcmp(core::name_of(reason), "unknown") != 0);
  const core::MasterCheckParams& p = s.check.params();
  if (reason != core::MasterReject::kNone) {
    FUZZ_CHECK(same_sample(out, poisoned()));
    FUZZ_CHECK(s.check.counts().accepted == before.counts().accepted);
    FUZZ_CHECK(s.check.counts().rejected[index] == before.counts().rejected[index] + 1);
    check_unchanged(s.check, before, s);
    return;
  }
  FUZZ_CHECK(s.check.counts().accepted == before.counts().accepted + 1);
  FUZZ_CHECK(out.valid && out.stamp_s == raw.stamp_s && out.clutch == raw.clutch &&
             out.buttons == raw.buttons &&
             out.enabled == ((raw.buttons & core::kMasterButtonEnable) != 0));
  FUZZ_CHECK(std::isfinite(receive_s) && std::abs(receive_s - raw.stamp_s) <= p.max_age_s);
  const Eigen::Matrix3d r = out.pose.linear();
  FUZZ_CHECK(out.pose.matrix().allFinite());
  FUZZ_CHECK((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-9);
  FUZZ_CHECK(std::abs(r.determinant() - 1.0) < 1e-9);
  for (int i = 0; i < 3; ++i) {
    FUZZ_CHECK(out.pose.translation()[i] == raw.position_m[static_cast<std::size_t>(i)]);
  }
  if (s.has_accepted) {
    const double dt = raw.stamp_s - s.accepted.stamp_s;
    FUZZ_CHECK(dt > 0.0);
    const double ticks = std::max(dt, p.tick_s) / p.tick_s;
    const double moved = (out.pose.translation() - s.accepted.pose.translation()).norm();
    FUZZ_CHECK(p.scale_position * moved <= p.max_translation_step_m * ticks * (1 + 1e-12));
  }
  s.has_accepted = true;
  s.accepted = out;
}

void raw_pose(Session& s, ByteReader& r) {
  const auto sec = r.value<std::int32_t>();
  const auto nanosec = r.value<std::uint32_t>();
  std::array<double, 3> position{};
  std::array<double, 4> quaternion{};
  for (double& x : position) x = r.value<double>();
  for (double& x : quaternion) x = r.value<double>();
  const auto raw = dds::raw_master_pose(sec, nanosec, position, quaternion, s.buttons);
  FUZZ_CHECK(std::isfinite(raw.stamp_s));  // any ROS time is a finite number of seconds
  judge_pose(s, raw, raw.stamp_s + r.value<double>());
}

// A pose a small step from the last one sent: time on by 0 to 65 ms, each coordinate by at
// most ±1.27 cm, each quaternion component by at most ±0.127 (renormalised or not).
void step_pose(Session& s, ByteReader& r) {
  const std::uint64_t ns = s.nanosec + std::uint64_t{r.value<std::uint16_t>()} * 1000U;
  s.sec += static_cast<std::int32_t>(ns / 1000000000U);
  s.nanosec = static_cast<std::uint32_t>(ns % 1000000000U);
  for (double& x : s.position) x += r.value<std::int8_t>() * 1e-4;
  const std::uint8_t turn = r.u8();
  if (turn != 0) {
    for (double& x : s.quaternion) x += r.value<std::int8_t>() * 1e-3;
    if ((turn & 1U) != 0) {
      const double n = std::hypot(std::hypot(s.quaternion[0], s.quaternion[1]),
                                  std::hypot(s.quaternion[2], s.quaternion[3]));
      if (n > 0.0) {
        for (double& x : s.quaternion) x /= n;
      }
    }
  }
  const auto raw = dds::raw_master_pose(s.sec, s.nanosec, s.position, s.quaternion, s.buttons);
  judge_pose(s, raw, raw.stamp_s + r.value<std::int16_t>() * 1e-4);
}

void joy(Session& s, ByteReader& r) {
  const std::size_t n = r.u8() % (dds::kMaxJoyButtons + 8);
  std::array<std::int32_t, dds::kMaxJoyButtons + 8> buttons{};
  for (std::size_t i = 0; i < n; ++i) buttons[i] = r.value<std::int8_t>();
  std::uint32_t bits = 0xA5A5A5A5U;
  const bool ok = dds::joy_button_bits(std::span(buttons).first(n), bits);
  FUZZ_CHECK(ok == (n >= 1 && n <= dds::kMaxJoyButtons));
  if (!ok) {
    FUZZ_CHECK(bits == 0xA5A5A5A5U);
    return;
  }
  for (std::size_t i = 0; i < 32; ++i) {
    FUZZ_CHECK(((bits >> i) & 1U) == (i < n && buttons[i] != 0 ? 1U : 0U));
  }
  s.buttons.clutch = (bits & core::kMasterButtonClutch) != 0;
  s.buttons.enabled = (bits & core::kMasterButtonEnable) != 0;
  s.buttons.buttons = bits;
}

void command(ByteReader& r) {
  const auto text = [&r] {
    const auto bytes = r.bytes(r.u8() % 24);
    return std::string(bytes.begin(), bytes.end());
  };
  const std::string name = text();
  io::CommandKind kind = io::CommandKind::kReload;
  const bool known = io::parse_command_kind(name, kind);
  bool named = false;
  for (std::size_t i = 0; i < io::kCommandKindCount; ++i) {
    const auto k = static_cast<io::CommandKind>(i);
    io::CommandKind back = io::CommandKind::kHold;
    FUZZ_CHECK(io::parse_command_kind(io::to_string(k), back) && back == k);
    named = named || name == io::to_string(k);
  }
  FUZZ_CHECK(known == named);
  if (known) {
    FUZZ_CHECK(name == io::to_string(kind));
  } else {
    FUZZ_CHECK(kind == io::CommandKind::kReload);  // untouched
  }
}

core::MasterCheckParams params(ByteReader& r) {
  // The shipped configs' mapping (scale 1, 2 mm and 0.02 rad a tick at 1 kHz, 50 ms) and a
  // few others the config admits.
  core::MasterCheckParams p;
  const std::uint8_t pick = r.u8();
  constexpr std::array<double, 4> kScales{1.0, 0.5, 2.0, 10.0};
  constexpr std::array<double, 4> kTicks{0.001, 0.002, 0.0005, 0.004};
  p.scale_position = kScales[pick & 3U];
  p.scale_rotation = kScales[(pick >> 2U) & 3U];
  p.tick_s = kTicks[(pick >> 4U) & 3U];
  p.max_age_s = (pick & 0x40U) != 0 ? 0.2 : 0.05;
  return p;
}

void seeds(const teleop::fuzz::SeedSink& sink) {
  using teleop::fuzz::Bytes;
  const auto put = [](Bytes& b, auto v) {
    std::array<std::uint8_t, sizeof v> raw{};
    std::memcpy(raw.data(), &v, sizeof v);
    b.insert(b.end(), raw.begin(), raw.end());
  };
  // The operator enables (Joy [0, 1]) and moves 0.1 mm a millisecond for 20 ms.
  Bytes follow{0};
  follow.insert(follow.end(), {2, 2, 0, 1});
  for (int i = 0; i < 20; ++i) follow.insert(follow.end(), {1, 0xE8, 0x03, 1, 0, 0, 0, 5, 0});
  sink("enabled_small_steps", follow);
  // A pose as a ROS master sends it (raw), the same again (out of order), a NaN one.
  Bytes raw{0, 0};
  const auto pose = [&](Bytes& b, double x, double w, double delay) {
    b.push_back(0);
    put(b, std::int32_t{1700000000});
    put(b, std::uint32_t{500000000});
    for (const double v : {x, 0.0, 0.2, 0.0, 0.0, 0.0, w}) put(b, v);
    put(b, delay);
  };
  pose(raw, 0.1, 1.0, 0.002);
  pose(raw, 0.1, 1.0, 0.003);
  pose(raw, std::numeric_limits<double>::quiet_NaN(), 1.0, 0.002);
  pose(raw, 0.1, 0.9, 0.002);  // not a unit quaternion
  pose(raw, 0.1, 1.0, 0.5);    // stale
  pose(raw, 0.1, 1.0, -0.5);   // from the future
  sink("raw_poses", raw);
  // A jump: one step of 12.7 mm in 1 ms, then a Joy with 33 buttons (refused), then commands.
  Bytes jump{0x10, 1, 0xE8, 0x03, 127, 0, 0, 0, 0, 0, 2, 33};
  for (int i = 0; i < 33; ++i) jump.push_back(1);
  const auto cmd = [&](Bytes& b, std::string_view name, std::string_view key,
                       std::string_view value) {
    b.push_back(3);
    for (const std::string_view s : {name, key, value}) {
      b.push_back(static_cast<std::uint8_t>(s.size()));
      b.insert(b.end(), s.begin(), s.end());
    }
  };
  cmd(jump, "set", "impedance.stiffness", "[1000]");
  cmd(jump, "start", "", "");
  cmd(jump, "Start", "", "");
  cmd(jump, "reduced_speed_off", "", "");
  sink("jump_joy_commands", jump);
}

}  // namespace

TELEOP_FUZZ_SEEDS(seeds)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ByteReader r(std::span(data, size));
  Session s(params(r));
  while (!r.empty()) {
    switch (r.u8() % 4) {
      case 0:
        raw_pose(s, r);
        break;
      case 1:
        step_pose(s, r);
        break;
      case 2:
        joy(s, r);
        break;
      default:
        command(r);
        break;
    }
  }
  return 0;
}
