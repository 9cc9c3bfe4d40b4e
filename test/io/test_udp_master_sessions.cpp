// The UDP master against the holes issue 18 found, over a real socket on 127.0.0.1: one sender
// session at a time, a clock offset no single datagram can lock wrong, a sequence only accepted
// datagrams move, a reordered datagram counted once, the kernel's drops counted, and the jump
// check at the mapping's live scale.

#include <chrono>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "udp_sender.hpp"

namespace teleop::io::udp {
namespace {

using core::MasterReject;

MasterDatagram of_session(std::uint32_t session, std::uint32_t sequence, double x) {
  MasterDatagram d = datagram(sequence, x);
  d.session = session;
  return d;
}

core::MasterSample newest(UdpMaster& master) {
  core::MasterSample s;
  master.read(0.0, s);
  return s;
}

// issue 18: two senders interleaved (x = 0 and 10 mm) were 716 sessions in 1.5 s, all accepted,
// the pose flipping between them. The first keeps the arm; the other is refused and counted.
TEST(UdpMasterSessions, TwoSendersAtOnceNeverTakeTurns) {
  UdpMaster master(loopback_any_port());
  Sender sender(master.port());
  for (std::uint32_t i = 1; i <= 200; ++i) {
    sender.send(of_session(7, i, 0.0));
    sender.send(of_session(8, i, 0.010));
    // In bursts the receive buffer takes (a default one holds a few hundred).
    if (i % 50 == 0) wait_for_datagrams(master, 2 * i);
  }
  const UdpMasterCounts c = wait_for_datagrams(master, 400);
  EXPECT_EQ(c.sessions, 1U);
  EXPECT_EQ(c.check.accepted, 200U);
  EXPECT_EQ(c.other_session, 200U);
  EXPECT_EQ(c.check.rejected_total(), 0U);
  const core::MasterSample s = newest(master);
  EXPECT_EQ(s.pose.translation().x(), 0.0);
  EXPECT_EQ(s.session, 1U);
}

// A new session takes over once the one in force has been silent for the takeover time; the
// one before is retired, and its datagram stamped 1 s old (accepted and the pose, before) is
// refused.
TEST(UdpMasterSessions, ATakeoverRetiresTheSessionBefore) {
  UdpMasterParams p = loopback_any_port();
  p.session_takeover_s = 0.02;
  UdpMaster master(p);
  Sender sender(master.port());
  for (std::uint32_t i = 1; i <= 10; ++i) sender.send(of_session(7, i, 0.0));
  ASSERT_EQ(wait_for_datagrams(master, 10).check.accepted, 10U);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // silent beyond the takeover
  for (std::uint32_t i = 1; i <= 10; ++i) sender.send(of_session(8, i, 0.010));
  ASSERT_EQ(wait_for_datagrams(master, 20).check.accepted, 20U);
  EXPECT_EQ(newest(master).session, 2U);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // 8 silent too: 7 still retired
  MasterDatagram old = of_session(7, 11, 0.0);
  old.stamp_s -= 1.0;
  sender.send(old);
  // Waited for by its verdict: CI's fresh clone once saw the 21st datagram counted with
  // old_session still 0 (a stray datagram to the reused port is the one explanation that fits the
  // other counts); a datagram judged anything else still fails here, after the wait.
  const UdpMasterCounts c = wait_for_counts(
      master, [](const UdpMasterCounts& n) { return n.old_session + n.other_session >= 1; });
  EXPECT_EQ(c.old_session, 1U) << "other_session " << c.other_session << ", datagrams "
                               << c.datagrams;
  EXPECT_EQ(c.sessions, 2U);
  EXPECT_EQ(newest(master).pose.translation().x(), 0.010);
}

// issue 18: a refused first datagram (a NaN, stamped 1 s ahead) set the offset, and all the good
// datagrams after it were stale.
TEST(UdpMasterSessions, ARefusedFirstDatagramDoesNotSetTheClock) {
  UdpMaster master(loopback_any_port());
  Sender sender(master.port());
  MasterDatagram bad = datagram(1, std::numeric_limits<double>::quiet_NaN());
  bad.stamp_s += 1.0;
  sender.send(bad);
  for (std::uint32_t i = 2; i <= 51; ++i) sender.send(datagram(i, 0.0));
  const UdpMasterCounts c = wait_for_datagrams(master, 51);
  EXPECT_EQ(c.check.rejected[at(MasterReject::kNonFinite)], 1U);
  EXPECT_EQ(c.check.rejected[at(MasterReject::kStale)], 0U);
  EXPECT_EQ(c.check.accepted, 50U);
}

// issue 18: a first datagram 60 ms late made every later one look 60 ms ahead: refused as
// future for good. Three in a row re-base the clock.
TEST(UdpMasterSessions, ALateFirstDatagramDoesNotLockTheSessionOut) {
  UdpMaster master(loopback_any_port());
  Sender sender(master.port());
  MasterDatagram late = datagram(1, 0.0);
  late.stamp_s -= 0.060;
  sender.send(late);
  for (std::uint32_t i = 2; i <= 51; ++i) sender.send(datagram(i, 0.0));
  const UdpMasterCounts c = wait_for_datagrams(master, 51);
  // kRebaseRun of them at most (fewer if one came late enough not to look ahead: a receive
  // thread held off for 10 ms; then it set the floor itself).
  EXPECT_LE(c.check.rejected[at(MasterReject::kFuture)],
            static_cast<std::uint64_t>(core::SenderClock::kRebaseRun));
  EXPECT_LE(c.clock_rebased, 1U);
  EXPECT_EQ(c.check.accepted + c.check.rejected[at(MasterReject::kFuture)], 51U);
}

// issue 18: a CRC-valid datagram refused as stale still moved the sequence: the next 95 good
// ones were counted replayed. Only an accepted datagram moves it now.
TEST(UdpMasterSessions, ARefusedDatagramDoesNotMoveTheSequence) {
  UdpMaster master(loopback_any_port());
  Sender sender(master.port());
  sender.send(datagram(1, 0.0));
  MasterDatagram stale = datagram(97, 0.0);
  stale.stamp_s -= 1.0;
  sender.send(stale);
  for (std::uint32_t i = 2; i <= 96; ++i) sender.send(datagram(i, 0.0));
  const UdpMasterCounts c = wait_for_datagrams(master, 97);
  EXPECT_EQ(c.check.rejected[at(MasterReject::kStale)], 1U);
  EXPECT_EQ(c.replayed, 0U);
  EXPECT_EQ(c.check.accepted, 96U);
  EXPECT_EQ(c.lost, 0U);
}

// issue 18: a reordered datagram counted in lost and replayed_sequence both; now once, as
// reordered (refused: the newer pose is already in force).
TEST(UdpMasterSessions, AReorderedDatagramCountsOnce) {
  UdpMaster master(loopback_any_port());
  Sender sender(master.port());
  const MasterDatagram second = datagram(2, 0.0001);
  sender.send(datagram(1, 0.0));
  sender.send(datagram(3, 0.0002));
  sender.send(second);
  sender.send(datagram(4, 0.0003));
  const UdpMasterCounts c = wait_for_datagrams(master, 4);
  EXPECT_EQ(c.reordered, 1U);
  EXPECT_EQ(c.lost, 0U);
  EXPECT_EQ(c.replayed, 0U);
  EXPECT_EQ(c.check.accepted, 3U);
  EXPECT_EQ(newest(master).pose.translation().x(), 0.0003);
}

// issue 18: the kernel's drops were counted nowhere. With a receive buffer of a few datagrams and
// a burst, every datagram sent is either received or counted dropped.
TEST(UdpMasterSessions, TheKernelsDropsAreCounted) {
  UdpMasterParams p = loopback_any_port();
  p.receive_buffer_bytes = 1;  // the kernel's minimum: a few datagrams
  UdpMaster master(p);
  Sender sender(master.port());
  std::uint32_t sent = 0;
  for (; sent < 20000; ++sent) sender.send(datagram(sent + 1, 0.0));
  // The count comes with the next datagram received: send one now and then until all add up.
  const auto give_up = std::chrono::steady_clock::now() + kGiveUpAfter;
  UdpMasterCounts c = master.counts();
  while (c.datagrams + c.kernel_dropped < sent && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    sender.send(datagram(++sent, 0.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    c = master.counts();
  }
  EXPECT_EQ(c.datagrams + c.kernel_dropped, sent);
  EXPECT_GT(c.kernel_dropped, 0U) << "20000 datagrams into a buffer of a few, none dropped";
  EXPECT_EQ(c.check.accepted + c.check.rejected_total(), c.datagrams);
}

// issue 18: mapping.scale_position set live did not reach the jump check. 0.5 mm in 1 ms moves
// the slave 0.5 mm a tick at s_p = 1 (legal), 5 mm at s_p = 10 (a jump: the limit is 2 mm).
TEST(UdpMasterSessions, ALiveScaleReachesTheJumpCheck) {
  UdpMaster master(loopback_any_port());
  Sender sender(master.port());
  MasterDatagram d = datagram(1, 0.0);
  sender.send(d);
  ASSERT_EQ(wait_for_datagrams(master, 1).check.accepted, 1U);
  master.rescale(10.0, 1.0);
  d.sequence = 2;
  d.stamp_s += 0.001;
  d.position_m[0] = 0.0005;
  sender.send(d);
  ASSERT_EQ(wait_for_datagrams(master, 2).check.rejected[at(MasterReject::kJump)], 1U);
  master.rescale(1.0, 1.0);
  d.sequence = 3;
  d.stamp_s += 0.001;
  sender.send(d);
  const UdpMasterCounts c = wait_for_datagrams(master, 3);
  EXPECT_EQ(c.check.accepted, 2U);
  EXPECT_EQ(c.check.rejected[at(MasterReject::kJump)], 1U);
}

}  // namespace
}  // namespace teleop::io::udp
