// The loop thread ↔ the DYNAMIXEL bus thread, for ThreadSanitizer (teleop_seam_tests runs in the
// nested TSan build, docs/development.md): the loop posts goals and profiles and takes states
// while the bus thread cycles against rig-sim over a real pty, with every path of the mailbox
// taken (a goal superseded before the bus sends it, a profile change, the stats' own box). The
// assertions are the driver's accounting; a data race fails the test under TSan.

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "../hw/drivers/rig_fixture.hpp"

namespace teleop::test {
namespace {

using hw::HwResult;
using hw::dynamixel::DynamixelMotorSet;

TEST(BusThreadSeam, GoalsProfilesAndStatesCrossWhileTheBusCycles) {
  RigThread rig;
  auto p = rig.motor_params();
  p.reply_margin_s = 0.5;  // a starved machine answers late: a timeout, never a race
  DynamixelMotorSet motors(p);
  motors.configure();
  motors.activate();
  hw::MotorCommand cmd;
  hw::MotorState state;
  std::uint64_t writes = 0;
  int ok = 0;
  std::uint64_t last_cycles = 0;
  // Until the bus has run enough cycles that several happened during the loop's ticks: the
  // loop does not sleep between some ticks, so goals are superseded on the way too.
  for (int t = 0; t < 20000 && (last_cycles < 50 || t < 500); ++t) {
    if (motors.read(state) == HwResult::kOk) ++ok;
    cmd.goal_position_rad.setConstant(0.001 * static_cast<double>(t % 100));
    cmd.profile_velocity_rad_s.setConstant((t / 50) % 2 == 0 ? 0.0 : 2.0);  // a change in 50
    cmd.profile_acceleration_rad_s2.setConstant((t / 50) % 2 == 0 ? 0.0 : 20.0);
    ASSERT_NE(motors.write(cmd), HwResult::kNotActive);
    ++writes;
    last_cycles = motors.stats().cycles;  // the bus's stats box, read on the loop thread
    if (t % 4 == 0) std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  // The last goal goes out with the bus's next cycle.
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < end) {
    const auto s = motors.stats();
    if (s.goals_written + s.goals_superseded == writes) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  motors.deactivate();
  const auto s = motors.stats();
  EXPECT_GT(ok, 0);
  EXPECT_GE(s.cycles, 50U);
  EXPECT_EQ(s.goals_written + s.goals_superseded, writes) << "every goal sent or superseded";
  EXPECT_GT(s.profile_writes, 0U);
  EXPECT_FALSE(s.faulted);
}

}  // namespace
}  // namespace teleop::test
