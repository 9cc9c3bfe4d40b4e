// issue 18's UDP master holes through the real daemon over 127.0.0.1, each judged in the run
// summary's master section and the telemetry log: two senders at once, a clock offset that
// locked wrong, a refused datagram that moved the sequence, a reordered one counted twice, the
// kernel's drops counted nowhere, a live scale that did not reach the jump check.

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

#include <gtest/gtest.h>

#include <teleop/core/controller_status.hpp>

#include "udp_daemon.hpp"

namespace teleop::e2e {
namespace {

constexpr double kOk = static_cast<double>(core::Progress::kOk);

class UdpMasterHoles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir(); }
  void TearDown() override {
    // The figures behind a failure (or, with TELEOP_E2E_SHOW_SUMMARY set, always).
    if (HasFailure() || std::getenv("TELEOP_E2E_SHOW_SUMMARY") != nullptr) {
      std::cout << "summary: " << read_file(dir_ + "/s.json") << "\n";
    }
    std::filesystem::remove_all(dir_);
  }
  std::string dir_;
};

// Was: 716 sessions in 1.5 s, all accepted, the target reversing 433 times; a datagram of the
// old session stamped 1 s old accepted as the pose. Now the first sender keeps the arm, the
// second is refused (other_session) until the first is silent, then takes over re-anchored
// (the target does not move by the 10 mm between them), and the first is retired.
TEST_F(UdpMasterHoles, TwoSendersAtOnceAndATakeover) {
  UdpDaemon daemon(dir_);
  DatagramSender a(daemon.port(), 1001);
  DatagramSender b(daemon.port(), 2002);
  paced(1.5, [&] {
    a.send(0.0);
    b.send(0.010);
  });
  paced(1.0, [&] { b.send(0.010); });  // a stopped: b takes over once a is silent
  a.send(0.0, -1.0);                   // a's, late and stamped 1 s old
  pause_s(0.3);
  const Json m = daemon.stop();
  EXPECT_EQ(m["sessions"].number, 2.0);
  EXPECT_GE(m["rejected_by_reason"]["other_session"].number, 0.8 * static_cast<double>(a.sent()));
  EXPECT_EQ(m["rejected_by_reason"]["old_session"].number, 1.0);
  EXPECT_EQ(m["datagrams"].number, static_cast<double>(a.sent() + b.sent()));
  EXPECT_FALSE(m["warnings"].items.empty());
  const Csv csv = read_csv(dir_ + "/run.csv");
  const std::size_t status = csv.column("controller_status");
  const auto is_ok = [&](const auto& row) { return row[status] == kOk; };
  const auto first = std::find_if(csv.rows.begin(), csv.rows.end(), is_ok);
  const auto last = std::find_if(csv.rows.rbegin(), csv.rows.rend(), is_ok);
  ASSERT_NE(first, csv.rows.end());
  const auto from = static_cast<std::size_t>(first - csv.rows.begin());
  const auto to = static_cast<std::size_t>(csv.rows.rend() - last);
  EXPECT_LT(peak_to_peak(csv, csv.column("tool_target_x"), from, to), 1e-4)
      << "the target moved toward the other sender";
  const auto following = std::count_if(csv.rows.begin(), csv.rows.end(), is_ok);
  EXPECT_GT(following, 1500) << "followed a, then b";
}

// Was: a refused first datagram set the offset (every good one after it stale); a first one 60 ms
// late locked the session out (future); one accepted +45 ms narrowed the window for minutes.
// Now: the refused one says nothing of the clock, three futures in a row re-base it, and the
// +45 ms one is forgotten with its one-second window.
TEST_F(UdpMasterHoles, NoSingleDatagramLocksTheClockWrong) {
  UdpDaemon daemon(dir_);
  DatagramSender x(daemon.port(), 11);  // first: a NaN stamped 1 s ahead
  x.send(std::numeric_limits<double>::quiet_NaN(), 1.0);
  paced(0.5, [&] { x.send(0.0); });
  pause_s(0.3);
  DatagramSender y(daemon.port(), 12);  // first: 60 ms late
  y.send(0.0, -0.060);
  paced(0.5, [&] { y.send(0.0); });
  pause_s(0.3);
  DatagramSender z(daemon.port(), 13);
  paced(0.2, [&] { z.send(0.0); });
  z.send(0.0, 0.045);                        // stamped 45 ms ahead: accepted
  paced(1.8, [&] { z.send(0.0, -0.010); });  // then each 10 ms on the way
  const Json m = daemon.stop();
  const Json& r = m["rejected_by_reason"];
  EXPECT_EQ(r["non_finite"].number, 1.0);
  // y's: three at most before the clock re-bases (fewer if one of them came late enough not to
  // look ahead: then it set the floor itself).
  EXPECT_LE(r["future"].number, 3.0);
  EXPECT_LE(m["clock_rebased"].number, 1.0);
  // z's late ones are stale for the window after the +45 ms one (about 250), no longer.
  EXPECT_LE(r["stale"].number, 300.0);
  EXPECT_GE(m["accepted"].number, static_cast<double>(x.sent() - 1 + y.sent() - 3));
  // The run ends following z: after the window its datagrams are accepted again.
  const Csv csv = read_csv(dir_ + "/run.csv");
  const std::size_t status = csv.column("controller_status");
  std::size_t end = csv.rows.size();
  while (end > 0 && csv.rows[end - 1][status] != kOk) --end;
  std::size_t begin = end;
  while (begin > 0 && csv.rows[begin - 1][status] == kOk) --begin;
  EXPECT_GT(end - begin, 400U) << "ticks following z at the end";
}

// Was: a stale datagram 96 ahead made the next 95 good ones replayed; a reordered one counted
// lost and replayed both; the kernel's drops (the daemon stopped, its socket's buffer full)
// were counted nowhere.
TEST_F(UdpMasterHoles, TheSequenceCountsEachDatagramOnce) {
  UdpDaemon daemon(dir_);
  DatagramSender s(daemon.port(), 21);
  paced(0.3, [&] { s.send(0.0); });
  const std::uint32_t next = s.sequence() + 1;
  s.send_numbered(next + 95, 0.0, io::udp::monotonic_now_s() - 1.0);  // stale, 96 ahead
  paced(0.6, [&] { s.send(0.0); });  // next, next + 1, ... past the stale one's number
  const std::uint32_t n = s.sequence();
  s.send_numbered(n + 2, 0.0, io::udp::monotonic_now_s());  // n + 2 before n + 1
  s.send_numbered(n + 1, 0.0, io::udp::monotonic_now_s());
  s.resume_after(n + 2);
  paced(0.3, [&] { s.send(0.0); });
  daemon.process().signal(SIGSTOP);  // its socket fills: the kernel drops the rest
  for (int i = 0; i < 3000; ++i) s.send(0.0);
  pause_s(0.1);
  daemon.process().signal(SIGCONT);
  paced(0.5, [&] { s.send(0.0); });
  const Json m = daemon.stop();
  const Json& r = m["rejected_by_reason"];
  EXPECT_EQ(r["replayed_sequence"].number, 0.0);
  EXPECT_EQ(r["reordered"].number, 1.0);
  EXPECT_GT(m["kernel_dropped"].number, 0.0);
  EXPECT_EQ(m["datagrams"].number + m["kernel_dropped"].number, static_cast<double>(s.sent()));
  EXPECT_EQ(m["accepted"].number + m["rejected"].number, m["datagrams"].number);
}

// Was: the jump check kept the start's scale. 0.5 mm in 1 ms moves the slave 0.5 mm a tick at
// s_p = 1 (legal) and 5 mm at s_p = 10 (a jump: 2 mm is the limit). A reload changes the scale
// live, and the check follows it, both ways.
std::uint64_t jumps_after_live_scale(const std::string& dir, const std::string& from,
                                     const std::string& to) {
  const std::string layer = dir + "/scale.yaml";
  std::ofstream(layer) << "mapping:\n  scale_position: " << from << "\n";
  UdpDaemon daemon(dir, {"--config", layer});
  DatagramSender s(daemon.port(), 31);
  paced(0.2, [&] { s.send(0.0); });
  std::ofstream(layer) << "mapping:\n  scale_position: " << to << "\n";
  daemon.process().signal(SIGHUP);
  for (int i = 0; i < 300; ++i) {  // the reload's reply on stderr (at most 30 s)
    if (read_file(daemon.process().stderr_path()).find("applied mapping.scale_position") !=
        std::string::npos) {
      break;
    }
    pause_s(0.1);
  }
  pause_s(0.1);  // the loop applies it at its next tick; the receive thread at its next datagram
  s.send(0.0);
  const double t0 = io::udp::monotonic_now_s();
  const std::uint32_t base = s.sequence();
  for (std::uint32_t i = 1; i <= 10; ++i) {
    s.send_numbered(base + i, (i % 2) * 0.0005, t0 + 0.001 * i);
  }
  pause_s(0.2);
  const Json m = daemon.stop();
  EXPECT_NE(daemon.result().err.find("applied mapping.scale_position"), std::string::npos)
      << daemon.result().err;
  return static_cast<std::uint64_t>(m["rejected_by_reason"]["jump"].number);
}

TEST_F(UdpMasterHoles, ALiveScaleReachesTheJumpCheck) {
  EXPECT_EQ(jumps_after_live_scale(dir_, "1", "10"), 5U) << "every other 0.5 mm step";
  EXPECT_EQ(jumps_after_live_scale(dir_, "10", "1"), 0U);
}

}  // namespace
}  // namespace teleop::e2e
