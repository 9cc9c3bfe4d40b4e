// The UDP master over a real socket on 127.0.0.1: good datagrams reach read(), every kind of bad
// one is refused and counted under its reason and never replaces the last good sample.

#include <chrono>
#include <limits>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "udp_sender.hpp"

namespace teleop::io::udp {
namespace {

TEST(UdpMaster, HasNoSampleUntilTheFirstGoodDatagram) {
  UdpMaster master(loopback_any_port());
  EXPECT_NE(master.port(), 0);
  core::MasterSample s;
  s.valid = true;
  master.read(0.0, s);
  EXPECT_FALSE(s.valid);  // the watchdog holds: there is no master yet
}

TEST(UdpMaster, EveryBadDatagramIsRefusedAndCountedByReason) {
  UdpMaster master(loopback_any_port());
  Sender sender(master.port());
  sender.send(datagram(1, 0.001));
  ASSERT_EQ(wait_for_datagrams(master, 1).check.accepted, 1U);

  std::array<std::uint8_t, kMasterDatagramBytes> good{};
  encode(datagram(2, 0.002), good);
  sender.send(std::span<const std::uint8_t>(good).first(40));  // short
  auto magic = good;
  magic[0] = 'X';
  sender.send(magic);
  auto version = good;
  version[4] = 9;
  sender.send(version);
  auto checksum = good;
  checksum[30] ^= 0x10U;
  sender.send(checksum);
  sender.send(datagram(1, 0.002));  // replayed sequence
  MasterDatagram nan = datagram(3, std::numeric_limits<double>::quiet_NaN());
  sender.send(nan);
  MasterDatagram long_q = datagram(4, 0.002);
  long_q.quaternion_xyzw = {0.0, 0.0, 0.0, 2.0};
  sender.send(long_q);
  sender.send(datagram(6, 0.5));    // 0.5 m in a few ms: a jump; sequence 5 never sent
  sender.send(datagram(7, 0.001));  // good again: the numbers before it are judged now

  const UdpMasterCounts c = wait_for_datagrams(master, 10);
  EXPECT_EQ(c.datagrams, 10U);
  EXPECT_EQ(c.malformed[at(DatagramReject::kShort)], 1U);
  EXPECT_EQ(c.malformed[at(DatagramReject::kWrongMagic)], 1U);
  EXPECT_EQ(c.malformed[at(DatagramReject::kWrongVersion)], 1U);
  EXPECT_EQ(c.malformed[at(DatagramReject::kBadChecksum)], 1U);
  EXPECT_EQ(c.replayed, 1U);
  EXPECT_EQ(c.check.rejected[at(core::MasterReject::kNonFinite)], 1U);
  EXPECT_EQ(c.check.rejected[at(core::MasterReject::kNonUnitQuaternion)], 1U);
  EXPECT_EQ(c.check.rejected[at(core::MasterReject::kJump)], 1U);
  EXPECT_EQ(c.lost, 2U);  // 2 never came well-formed, 5 never came; 3, 4, 6 came, refused
  EXPECT_EQ(c.check.accepted, 2U);
  EXPECT_EQ(c.receive_errors, 0U);

  core::MasterSample s;
  master.read(10.0, s);
  ASSERT_TRUE(s.valid);
  EXPECT_EQ(s.pose.translation().x(), 0.001);  // only ever the good samples
  EXPECT_LE(s.stamp_s, 10.0);                  // received before now, in the caller's time
}

TEST(UdpMaster, TheNewestGoodSampleWinsAndARestartedSenderIsTakenAgain) {
  UdpMasterParams p = loopback_any_port();
  p.session_takeover_s = 0.02;
  UdpMaster master(p);
  Sender sender(master.port());
  for (std::uint32_t i = 1; i <= 20; ++i) sender.send(datagram(i, 1e-4 * i));
  const UdpMasterCounts burst = wait_for_datagrams(master, 20);
  for (std::size_t k = 1; k < core::kMasterRejectCount; ++k) {
    EXPECT_EQ(burst.check.rejected[k], 0U) << core::name_of(static_cast<core::MasterReject>(k));
  }
  ASSERT_EQ(burst.check.accepted, 20U);
  core::MasterSample s;
  master.read(0.0, s);
  EXPECT_DOUBLE_EQ(s.pose.translation().x(), 20e-4);
  EXPECT_FALSE(s.enabled);  // bit 1 not sent: the enable button is released

  // Silent for longer than the takeover time (a pause; nothing timed is asserted).
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  MasterDatagram restarted = datagram(1, 30e-4);  // sequence from 1 again, a new session
  restarted.session = 43;
  restarted.buttons = kButtonClutch | kButtonEnable | 0x10U;
  sender.send(restarted);
  const UdpMasterCounts c = wait_for_datagrams(master, 21);
  EXPECT_EQ(c.sessions, 2U);
  EXPECT_EQ(c.replayed, 0U);
  master.read(0.0, s);
  EXPECT_EQ(s.session, 2U);  // the mapping re-anchors on it
  EXPECT_DOUBLE_EQ(s.pose.translation().x(), 30e-4);
  EXPECT_TRUE(s.clutch);
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.buttons, kButtonClutch | kButtonEnable | 0x10U);
}

TEST(UdpMaster, ASilentSenderLeavesTheSampleAgeing) {
  UdpMaster master(loopback_any_port());
  Sender sender(master.port());
  sender.send(datagram(1, 0.0));
  ASSERT_EQ(wait_for_datagrams(master, 1).check.accepted, 1U);
  core::MasterSample first;
  master.read(5.0, first);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  core::MasterSample later;
  master.read(5.0, later);
  // Read at the same caller time, the sample looks older the longer nothing new came.
  EXPECT_LT(later.stamp_s, first.stamp_s);
}

TEST(UdpMaster, ABadAddressOrABusyPortIsAClearError) {
  UdpMasterParams p = loopback_any_port();
  p.address = "localhost";  // a name, not an address
  EXPECT_THROW({ UdpMaster m(p); }, std::runtime_error);
  const UdpMaster first(loopback_any_port());
  p.address = "127.0.0.1";
  p.port = first.port();
  try {
    const UdpMaster second(p);
    FAIL() << "bound a busy port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace teleop::io::udp
