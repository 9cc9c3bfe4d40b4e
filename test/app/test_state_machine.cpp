// The daemon's state machine: every (state, event) pair against the documented table.

#include <array>
#include <map>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <teleop/app/runtime/state_machine.hpp>
#include <teleop/io/telemetry_reference.hpp>

namespace teleop::app {
namespace {

constexpr std::array kStates{State::kInit,     State::kReady,  State::kFollowing, State::kFault,
                             State::kStopping, State::kHoming, State::kJogging};
constexpr std::array kEvents{Event::kHardwareReady, Event::kStart,      Event::kHold,
                             Event::kFault,         Event::kClearFault, Event::kStop,
                             Event::kHome,          Event::kArrived,    Event::kJog};

// Drives a fresh machine into state s through allowed events.
StateMachine machine_in(State s) {
  StateMachine m;
  switch (s) {
    case State::kInit:
      break;
    case State::kReady:
      m.handle(Event::kHardwareReady);
      break;
    case State::kFollowing:
      m.handle(Event::kHardwareReady);
      m.handle(Event::kStart);
      m.handle(Event::kArrived);
      break;
    case State::kHoming:
      m.handle(Event::kHardwareReady);
      m.handle(Event::kStart);
      break;
    case State::kFault:
      m.handle(Event::kHardwareReady);
      m.handle(Event::kFault);
      break;
    case State::kStopping:
      m.handle(Event::kStop);
      break;
    case State::kJogging:
      m.handle(Event::kHardwareReady);
      m.handle(Event::kJog);
      break;
  }
  EXPECT_EQ(m.state(), s);
  return m;
}

TEST(StateMachine, StartsInInit) {
  const StateMachine m;
  EXPECT_EQ(m.state(), State::kInit);
}

TEST(StateMachine, EveryTransitionMatchesTheTable) {
  const std::map<std::pair<State, Event>, State> allowed{
      {{State::kInit, Event::kHardwareReady}, State::kReady},
      {{State::kInit, Event::kStop}, State::kStopping},
      {{State::kReady, Event::kStart}, State::kHoming},
      {{State::kReady, Event::kHome}, State::kHoming},
      {{State::kHoming, Event::kArrived}, State::kFollowing},
      {{State::kHoming, Event::kHold}, State::kReady},
      {{State::kHoming, Event::kFault}, State::kFault},
      {{State::kHoming, Event::kStop}, State::kStopping},
      {{State::kReady, Event::kFault}, State::kFault},
      {{State::kReady, Event::kStop}, State::kStopping},
      {{State::kFollowing, Event::kHold}, State::kReady},
      {{State::kFollowing, Event::kFault}, State::kFault},
      {{State::kFollowing, Event::kStop}, State::kStopping},
      {{State::kFault, Event::kClearFault}, State::kReady},
      {{State::kFault, Event::kStop}, State::kStopping},
      {{State::kReady, Event::kJog}, State::kJogging},
      {{State::kJogging, Event::kArrived}, State::kReady},
      {{State::kJogging, Event::kHold}, State::kReady},
      {{State::kJogging, Event::kFault}, State::kFault},
      {{State::kJogging, Event::kStop}, State::kStopping},
  };
  for (const State s : kStates) {
    for (const Event e : kEvents) {
      StateMachine m = machine_in(s);
      const auto it = allowed.find({s, e});
      const bool accepted = m.handle(e);
      SCOPED_TRACE(std::string(to_string(s)) + " + " + to_string(e));
      if (it == allowed.end()) {
        EXPECT_FALSE(accepted);
        EXPECT_EQ(m.state(), s);
      } else {
        EXPECT_TRUE(accepted);
        EXPECT_EQ(m.state(), it->second);
      }
    }
  }
}

TEST(StateMachine, StartHomesThenFollowsAndHomeHomesThenHolds) {
  StateMachine m = machine_in(State::kReady);
  EXPECT_TRUE(m.handle(Event::kHome));
  EXPECT_EQ(m.after_homing(), State::kReady);
  EXPECT_TRUE(m.handle(Event::kArrived));
  EXPECT_EQ(m.state(), State::kReady);
  EXPECT_TRUE(m.handle(Event::kStart));
  EXPECT_EQ(m.state(), State::kHoming);
  EXPECT_EQ(m.after_homing(), State::kFollowing);
  EXPECT_FALSE(m.handle(Event::kStart));  // already on its way to following
  EXPECT_TRUE(m.handle(Event::kArrived));
  EXPECT_EQ(m.state(), State::kFollowing);
}

TEST(StateMachine, StartDuringAHomeMoveLeadsToFollowing) {
  StateMachine m = machine_in(State::kReady);
  ASSERT_TRUE(m.handle(Event::kHome));
  EXPECT_TRUE(m.handle(Event::kStart));
  EXPECT_EQ(m.state(), State::kHoming);
  EXPECT_TRUE(m.handle(Event::kArrived));
  EXPECT_EQ(m.state(), State::kFollowing);
}

TEST(StateMachine, FaultIsLatchedUntilCleared) {
  StateMachine m = machine_in(State::kFollowing);
  EXPECT_TRUE(m.handle(Event::kFault));
  // Nothing but clear_fault (or stop) leaves the fault, however often start is asked.
  EXPECT_FALSE(m.handle(Event::kStart));
  EXPECT_FALSE(m.handle(Event::kHold));
  EXPECT_FALSE(m.handle(Event::kFault));
  EXPECT_EQ(m.state(), State::kFault);
  EXPECT_TRUE(m.handle(Event::kClearFault));
  EXPECT_EQ(m.state(), State::kReady);
  EXPECT_TRUE(m.handle(Event::kStart));
  EXPECT_EQ(m.state(), State::kHoming);  // a start after a fault moves home first
}

TEST(StateMachine, StoppingIsFinal) {
  StateMachine m = machine_in(State::kStopping);
  for (const Event e : kEvents) EXPECT_FALSE(m.handle(e));
  EXPECT_EQ(m.state(), State::kStopping);
}

TEST(StateMachine, NamesAreDistinct) {
  EXPECT_STREQ(to_string(State::kFollowing), "following");
  EXPECT_STREQ(to_string(State::kFault), "fault");
  EXPECT_STREQ(to_string(Event::kClearFault), "clear_fault");
  EXPECT_STREQ(to_string(State::kHoming), "homing");
  EXPECT_STREQ(to_string(Event::kArrived), "arrived");
}

// The log's `state` column holds the enum's value; docs/telemetry.md names each value, and the
// io layer that writes that text cannot see the enum: this holds the two together.
TEST(StateMachine, TheTelemetryReferenceNamesEachStatesValue) {
  const std::string table = io::telemetry_reference_markdown();
  std::string values;
  for (const State s : kStates) {
    values +=
        (values.empty() ? "(" : ", ") + std::to_string(static_cast<int>(s)) + ' ' + to_string(s);
  }
  EXPECT_NE(table.find(values + ')'), std::string::npos) << values << ")\n" << table;
}

}  // namespace
}  // namespace teleop::app
