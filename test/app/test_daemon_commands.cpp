// Every operator command against a running loop on the simulated plant: accepted and refused,
// answered after the loop took it. handle() is called from the test's thread, as a transport's.

#include <algorithm>

#include "daemon_commands_fixture.hpp"

namespace teleop::app::commands_test {
namespace {

using io::CommandKind;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(CommandsTest, StartHoldAndHomeAreAnsweredWithTheStateTheLoopTookThemIn) {
  start(/*autostart=*/false);
  ASSERT_TRUE(wait_for_state(State::kReady));
  io::CommandReply r = send(CommandKind::kHold);
  EXPECT_TRUE(r.accepted) << r.message;
  EXPECT_TRUE(contains(r.message, "already holding (state ready)")) << r.message;

  r = send(CommandKind::kStart);
  EXPECT_TRUE(r.accepted) << r.message;
  EXPECT_TRUE(contains(r.message, "state homing") || contains(r.message, "state following"))
      << r.message;
  ASSERT_TRUE(wait_for_state(State::kFollowing));
  r = send(CommandKind::kStart);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.message, "start refused in state following");

  r = send(CommandKind::kHold);
  EXPECT_TRUE(r.accepted) << r.message;
  EXPECT_EQ(r.message, "hold: state ready");
  r = send(CommandKind::kHome);
  EXPECT_TRUE(r.accepted) << r.message;
  EXPECT_TRUE(contains(r.message, "home: state")) << r.message;
  EXPECT_TRUE(wait_for_state(State::kReady));  // home ends in ready
}

TEST_F(CommandsTest, AFaultRefusesStartNamingItAndClearRecoversToReady) {
  start(/*autostart=*/true);
  ASSERT_TRUE(wait_for_state(State::kFollowing));
  run_ticks(100);
  // A tighter force limit is live: below the encoder's push (≈ 0.5 N) it trips.
  io::CommandReply r = send(CommandKind::kSet, "safety.force_limit_N", "0.2");
  ASSERT_TRUE(r.accepted) << r.message;
  ASSERT_TRUE(wait_for_state(State::kFault));

  r = send(CommandKind::kStart);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.message, "start refused: state fault (force_limit); clear it first");
  r = send(CommandKind::kHome);
  EXPECT_FALSE(r.accepted);
  // Loosening a safety limit is not live.
  r = send(CommandKind::kSet, "safety.force_limit_N", "15");
  EXPECT_FALSE(r.accepted);
  EXPECT_TRUE(contains(r.message, "only lowers while running")) << r.message;
  EXPECT_EQ(send(CommandKind::kGet, "safety.force_limit_N").value, "0.2");

  r = send(CommandKind::kClearFault);
  EXPECT_TRUE(r.accepted) << r.message;
  EXPECT_EQ(r.message,
            "clear: fault (force_limit) cleared, hardware nothing_to_recover; state ready (start "
            "to follow again)");
  EXPECT_EQ(tick_->published_state(), State::kReady);
  r = send(CommandKind::kClearFault);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.message, "clear refused: no fault to clear (state ready)");
  // No autostart after a fault: the arm stays in ready until started.
  run_ticks(100);
  EXPECT_EQ(tick_->published_state(), State::kReady);
}

// The operator's disable and clutch hold the target; release re-anchors: no jump either way.
TEST_F(CommandsTest, DisableAndClutchHoldTheTargetAndReleaseReanchors) {
  start(/*autostart=*/true);
  ASSERT_TRUE(wait_for_state(State::kFollowing));
  run_ticks(50);
  EXPECT_TRUE(send(CommandKind::kDisable).accepted);
  const std::uint64_t disabled = tick_->ticks_done();
  run_ticks(50);
  EXPECT_TRUE(send(CommandKind::kClutchOn).accepted);
  EXPECT_TRUE(send(CommandKind::kEnable).accepted);  // still clutched: holds
  run_ticks(50);
  const std::uint64_t released = tick_->ticks_done();
  const io::CommandReply r = send(CommandKind::kClutchOff);
  EXPECT_TRUE(r.accepted);
  EXPECT_TRUE(contains(r.message, "state following")) << r.message;
  run_ticks(50);
  stop_loop();

  int held = 0;
  int reanchored_after_release = 0;
  for (const io::TelemetrySample& s : samples()) {
    if (s.tick > disabled && s.tick < released) {
      // Disabled, then clutched as well, then clutched alone: held all the while.
      EXPECT_TRUE((s.mapping_flags & (core::kMappingDisabled | core::kMappingClutched)) != 0)
          << s.tick;
      ++held;
    }
    if (s.tick >= released && (s.mapping_flags & core::kMappingReanchored) != 0) {
      ++reanchored_after_release;
    }
  }
  EXPECT_GT(held, 100);
  EXPECT_EQ(reanchored_after_release, 1);
}

TEST_F(CommandsTest, WithoutARunningLoopACommandIsRefusedAfterItsTimeout) {
  start(/*autostart=*/false, /*started=*/false);
  io::CommandReply r = send(CommandKind::kStart);
  EXPECT_FALSE(r.accepted);
  EXPECT_TRUE(contains(r.message, "did not take it")) << r.message;
  EXPECT_FALSE(tick_->withdraw_start());  // withdrawn: a later loop will not start by surprise
  r = send(CommandKind::kSet, "impedance.stiffness", "[900, 900, 900, 900, 900, 900]");
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(send(CommandKind::kGet, "impedance.stiffness").value,
            "[1000, 1000, 1000, 1000, 1000, 1000]");  // not in force
}

}  // namespace
}  // namespace teleop::app::commands_test
