#pragma once
// The daemon's states. A fault is latched: only clear_fault leaves it (back to ready), so a
// fault is never forgotten because its cause went away. stop is accepted from every state.
//
//   init --hardware_ready--> ready --start--> following --hold--> ready
//     any of ready/following --fault--> fault --clear_fault--> ready
//     any --stop--> stopping (final)

#include <cstdint>

namespace teleop::app {

enum class State : std::uint8_t {
  kInit,       ///< configuring the hardware; nothing is commanded
  kReady,      ///< hardware active, goals hold the present position
  kFollowing,  ///< the controller's goals go to the motors
  kFault,      ///< latched: goals hold, until clear_fault
  kStopping,   ///< the run is ending: hold, then torque off where configured
};

enum class Event : std::uint8_t {
  kHardwareReady,  ///< the motors and sensor are configured and active
  kStart,          ///< begin following the master/reference
  kHold,           ///< stop following, keep the position
  kFault,          ///< a fault was detected
  kClearFault,     ///< an operator command acknowledges the fault
  kStop,           ///< a signal, the end of the duration, or a fatal fault under --fast
};

[[nodiscard]] const char* to_string(State state) noexcept;
[[nodiscard]] const char* to_string(Event event) noexcept;

class StateMachine {
 public:
  /// Applies event; returns false (state unchanged) when the event is not allowed now.
  bool handle(Event event) noexcept;

  [[nodiscard]] State state() const noexcept { return state_; }
  /// True while the controller's goals are sent (following).
  [[nodiscard]] bool engaged() const noexcept { return state_ == State::kFollowing; }

 private:
  State state_{State::kInit};
};

}  // namespace teleop::app
