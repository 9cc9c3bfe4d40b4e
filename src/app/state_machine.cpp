#include <teleop/app/state_machine.hpp>

namespace teleop::app {

const char* to_string(State state) noexcept {
  switch (state) {
    case State::kInit:
      return "init";
    case State::kReady:
      return "ready";
    case State::kFollowing:
      return "following";
    case State::kFault:
      return "fault";
    case State::kStopping:
      return "stopping";
  }
  return "unknown";
}

const char* to_string(Event event) noexcept {
  switch (event) {
    case Event::kHardwareReady:
      return "hardware_ready";
    case Event::kStart:
      return "start";
    case Event::kHold:
      return "hold";
    case Event::kFault:
      return "fault";
    case Event::kClearFault:
      return "clear_fault";
    case Event::kStop:
      return "stop";
  }
  return "unknown";
}

namespace {

// The transition table: the next state, or the same state to reject the event.
State next(State s, Event e) noexcept {
  if (s == State::kStopping) return s;  // final
  if (e == Event::kStop) return State::kStopping;
  switch (s) {
    case State::kInit:
      return e == Event::kHardwareReady ? State::kReady : s;
    case State::kReady:
      if (e == Event::kStart) return State::kFollowing;
      return e == Event::kFault ? State::kFault : s;
    case State::kFollowing:
      if (e == Event::kHold) return State::kReady;
      return e == Event::kFault ? State::kFault : s;
    case State::kFault:
      return e == Event::kClearFault ? State::kReady : s;
    case State::kStopping:
      return s;
  }
  return s;
}

}  // namespace

bool StateMachine::handle(Event event) noexcept {
  const State to = next(state_, event);
  if (to == state_) return false;
  state_ = to;
  return true;
}

}  // namespace teleop::app
