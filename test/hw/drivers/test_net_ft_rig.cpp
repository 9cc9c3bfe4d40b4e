// The Net F/T driver against rig-sim's box over UDP on 127.0.0.1: scaling, bias, and each
// injected record fault with the reaction it must get.

#include <arpa/inet.h>
#include <chrono>
#include <netinet/in.h>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include <teleop/hw/hardware_error.hpp>

#include "rig_fixture.hpp"

namespace teleop::test {
namespace {

using hw::HwResult;
using hw::ati::NetFtSensor;

struct Seen {
  int ok{0};
  int timeout{0};
  int device{0};
  int fresh{0};
  hw::FtReading reading;
  HwResult last{HwResult::kOk};
};

Seen ticks(NetFtSensor& ft, int n) {
  Seen seen;
  for (int t = 0; t < n; ++t) {
    seen.last = ft.read(seen.reading);
    if (seen.last == HwResult::kOk) ++seen.ok;
    if (seen.last == HwResult::kTimeout) ++seen.timeout;
    if (seen.last == HwResult::kDeviceError) ++seen.device;
    if (seen.reading.fresh) ++seen.fresh;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return seen;
}

RigOptions with_wrench(std::vector<std::string> faults = {}) {
  RigOptions o;
  o.script.wrench << 1.5, -2.25, 10.0, 0.125, -0.0625, 0.03125;
  o.faults = std::move(faults);
  return o;
}

TEST(NetFtRig, StreamsScaledWrenchesAndBiases) {
  RigThread rig(with_wrench());
  NetFtSensor ft(rig.ft_params());
  hw::FtReading r;
  EXPECT_EQ(ft.read(r), HwResult::kNotActive);
  ft.configure();
  ft.activate();
  // Records counted, not expected per unit of time: on a starved machine rig-sim streams slower.
  Seen seen;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (seen.fresh <= 50 && std::chrono::steady_clock::now() < end) {
    const Seen one = ticks(ft, 1);
    seen.fresh += one.fresh;
    seen.reading = one.reading;
  }
  EXPECT_GT(seen.fresh, 50);
  EXPECT_NEAR(seen.reading.sensor_W.force_N.x(), 1.5, 1e-6);
  EXPECT_NEAR(seen.reading.sensor_W.force_N.y(), -2.25, 1e-6);
  EXPECT_NEAR(seen.reading.sensor_W.force_N.z(), 10.0, 1e-6);
  EXPECT_NEAR(seen.reading.sensor_W.torque_Nm.x(), 0.125, 1e-6);
  EXPECT_NEAR(seen.reading.sensor_W.torque_Nm.z(), 0.03125, 1e-6);
  EXPECT_EQ(seen.reading.status, 0U);

  ASSERT_EQ(ft.bias(), HwResult::kOk);
  // The first records after the bias command come when the machine lets rig-sim send them.
  const auto biased = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  do {
    seen = ticks(ft, 1);
  } while (seen.reading.sensor_W.force_N.norm() > 1e-6 &&
           std::chrono::steady_clock::now() < biased);
  EXPECT_NEAR(seen.reading.sensor_W.force_N.norm(), 0.0, 1e-6);
  EXPECT_NEAR(seen.reading.sensor_W.torque_Nm.norm(), 0.0, 1e-6);
  ft.deactivate();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  rig.stop();
  EXPECT_EQ(rig.sim().ft_counters().biases, 1U);
  EXPECT_GE(rig.sim().ft_counters().stops, 2U) << "configure's probe and deactivate";
  EXPECT_EQ(ft.stats().lost + ft.stats().duplicates + ft.stats().stale, 0U);
}

TEST(NetFtRig, CountsPerForceAndTorqueComeFromConfig) {
  RigThread rig(with_wrench());  // the box sends 1e6 counts per unit
  auto p = rig.ft_params();
  p.counts_per_force = 2e6;
  p.counts_per_torque = 4e6;
  NetFtSensor ft(p);
  ft.configure();
  ft.activate();
  const Seen seen = ticks(ft, 50);
  EXPECT_NEAR(seen.reading.sensor_W.force_N.z(), 5.0, 1e-6);
  EXPECT_NEAR(seen.reading.sensor_W.torque_Nm.x(), 0.03125, 1e-6);
}

TEST(NetFtRig, DroppedDuplicatedAndReorderedRecordsAreCounted) {
  RigThread rig(with_wrench({"drop-record:at=0.6,count=4", "duplicate-record:at=0.7,count=3",
                             "reorder-records:at=0.8,count=2"}));
  NetFtSensor ft(rig.ft_params());
  ft.configure();
  ft.activate();
  const Seen seen = ticks(ft, 900);
  EXPECT_EQ(seen.timeout, 0);
  const auto& s = ft.stats();
  // issue 18: a reordered pair's older record counted lost (when the newer came) and stale (when
  // it came after): now once, as reordered, and dropped (the newer one was taken first).
  EXPECT_EQ(s.lost, 4U) << "the 4 dropped";
  EXPECT_EQ(s.duplicates, 3U);
  EXPECT_EQ(s.reordered, 2U);
  EXPECT_EQ(s.stale, 0U);
}

TEST(NetFtRig, StatusBitsAreADeviceFault) {
  RigThread rig(with_wrench({"status-bits:bits=0x00020000,at=0.6,for=0.1"}));
  NetFtSensor ft(rig.ft_params());
  ft.configure();
  ft.activate();
  const Seen seen = ticks(ft, 900);
  // The 0.1 s window holds fewer records when the machine is starved: some, not a rate.
  EXPECT_GT(seen.device, 0);
  EXPECT_EQ(seen.last, HwResult::kOk) << "healthy again after the window";
  EXPECT_GT(ft.stats().status_faults, 0U);
}

TEST(NetFtRig, ASensorThatStopsSendingTimesOutAndIsAskedAgain) {
  RigThread rig(with_wrench({"stop-streaming:at=0.6"}));
  auto p = rig.ft_params();
  p.silence_timeout_s = 0.05;
  p.resend_interval_s = 0.05;
  NetFtSensor ft(p);
  ft.configure();
  ft.activate();
  const Seen seen = ticks(ft, 900);
  EXPECT_EQ(seen.last, HwResult::kTimeout);
  EXPECT_GT(seen.timeout, 10);
  EXPECT_GE(ft.stats().resends, 2U);
}

// The box reboots: silent and deaf for 0.3 s, then it counts its records from 1 again and waits
// for a start request. The driver asks again while silent and takes the new count up (before,
// every record after the reboot was "stale" and the silence never ended); recover() then starts
// afresh and says it recovered.
TEST(NetFtRig, ABoxThatRebootsIsTakenUpWithItsNewCount) {
  RigThread rig(with_wrench({"ft-reboot:at=0.6,for=0.3"}));
  auto p = rig.ft_params();
  p.resend_interval_s = 0.05;
  NetFtSensor ft(p);
  ft.configure();
  ft.activate();
  EXPECT_EQ(ft.recover(), hw::RecoverResult::kNothingToRecover) << "nothing went wrong yet";
  // The reboot is at 0.6 s of rig-sim's clock and its silence is seen 50 ms later: read until
  // it shows (bounded), as 600 ticks of about 1 ms end just around then.
  Seen seen = ticks(ft, 600);
  for (int i = 0; i < 30 && seen.timeout == 0; ++i) seen = ticks(ft, 100);
  EXPECT_GT(seen.timeout, 0) << "the reboot's silence";
  // On a starved machine the box may take a while to stream again: wait for it, bounded.
  for (int i = 0; i < 20 && (seen.last != HwResult::kOk || seen.fresh == 0); ++i) {
    seen = ticks(ft, 100);
  }
  EXPECT_EQ(seen.last, HwResult::kOk);
  EXPECT_GT(seen.fresh, 0) << "records after the reboot are taken";
  EXPECT_LT(ft.stats().stale, 3U);
  EXPECT_EQ(rig.sim().ft_counters().reboots, 1U);
  EXPECT_EQ(ft.recover(), hw::RecoverResult::kRecovered);
  seen = ticks(ft, 100);
  EXPECT_EQ(seen.last, HwResult::kOk);
  EXPECT_EQ(ft.recover(), hw::RecoverResult::kNothingToRecover) << "healthy since";
}

TEST(NetFtRig, OneRecordFarAheadIsGotOver) {
  RigThread rig(with_wrench({"skip-sequence:at=0.6"}));
  NetFtSensor ft(rig.ft_params());
  ft.configure();
  ft.activate();
  const Seen seen = ticks(ft, 900);
  EXPECT_EQ(seen.last, HwResult::kOk);
  const auto& s = ft.stats();
  EXPECT_EQ(s.stale, static_cast<std::uint64_t>(NetFtSensor::kRestartRecords - 1))
      << "the records after it, until the count is taken up again";
  EXPECT_EQ(s.restarts, 2U) << "the jump ahead, and the way back";
  EXPECT_EQ(s.lost, 0U) << "a jump is not a million lost records";
}

TEST(NetFtRig, NoBoxStopsTheStartNamingTheAddress) {
  // A port nobody listens on: bind one, note it, close it.
  const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(s);
  hw::ati::NetFtParams p;
  p.address = "127.0.0.1";
  p.port = ntohs(a.sin_port);
  p.answer_timeout_s = 0.2;
  NetFtSensor ft(p);
  try {
    ft.configure();
    FAIL() << "configure() must throw";
  } catch (const hw::HardwareError& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(p.port)), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace teleop::test
