#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <system_error>
#include <utility>

#include <teleop/app/runtime/daemon_commands.hpp>

#include "bounded_wait.hpp"
#include "move_refusal_text.hpp"

namespace teleop::app {

namespace {

using io::CommandKind;

io::CommandReply reply(bool accepted, std::string message) {
  io::CommandReply r;
  r.accepted = accepted;
  r.message = std::move(message);
  return r;
}

// "fault (motor_alert: motor ID 2 (joint 2): hardware error overload (0x20), ...)", "ready"
std::string state_text(const TeleopTick& tick) {
  const State s = tick.published_state();
  std::string text = to_string(s);
  if (s == State::kFault && tick.published_faults() > 0) {
    text += " (" + describe(tick.published_fault_record()) + ")";
  }
  return text;
}

}  // namespace

DaemonCommands::DaemonCommands(TeleopTick& tick, hw::Hardware& hardware, Config in_force,
                               ConfigSource source, double timeout_s)
    : tick_(tick),
      hardware_(hardware),
      tuning_(tick, std::move(in_force), std::move(source), timeout_s),
      timeout_s_(timeout_s) {}

io::CommandReply DaemonCommands::handle(const io::OperatorCommand& command) noexcept {
  io::CommandReply r;
  try {
    const std::lock_guard lock(mutex_);
    r = dispatch(command);
  } catch (const std::exception& e) {  // an allocation failure: answered, never thrown
    r = reply(false, std::string(to_string(command.kind)) + ": " + e.what());
  } catch (...) {
    r = reply(false, "internal error");
  }
  r.id = command.id;
  return r;
}

io::CommandReply DaemonCommands::dispatch(const io::OperatorCommand& command) {
  switch (command.kind) {
    case CommandKind::kStart:
    case CommandKind::kHold:
    case CommandKind::kHome:
      return request(command.kind);
    case CommandKind::kClearFault:
      return clear_fault();
    case CommandKind::kEnable:
    case CommandKind::kDisable:
    case CommandKind::kClutchOn:
    case CommandKind::kClutchOff:
      return operator_flag(command.kind);
    case CommandKind::kSet:
      return tuning_.set(command.key, command.value);
    case CommandKind::kGet:
      return tuning_.get(command.key);
    case CommandKind::kReload:
      return tuning_.reload();
    case CommandKind::kJog:
      return jog(command.key, command.value);
    case CommandKind::kReducedSpeedOn:
    case CommandKind::kReducedSpeedOff:
      return reduced_speed(command.kind == CommandKind::kReducedSpeedOn);
  }
  return reply(false, "unknown command");
}

io::CommandReply DaemonCommands::request(CommandKind kind) {
  const std::string name = to_string(kind);
  const State before = tick_.published_state();
  if (kind != CommandKind::kHold && before == State::kFault) {
    return reply(false, name + " refused: state " + state_text(tick_) + "; clear it first");
  }
  const std::uint64_t taken = tick_.requests_taken();
  if (kind == CommandKind::kStart) tick_.request_start();
  if (kind == CommandKind::kHome) tick_.request_home();
  if (kind == CommandKind::kHold) tick_.request_hold();
  const auto acknowledged = [&] { return tick_.requests_taken() > taken; };
  if (!detail::wait_until(acknowledged, timeout_s_)) {
    // Withdrawn unless the loop took it meanwhile (then its answer is a moment away).
    const bool withdrawn = kind == CommandKind::kStart  ? tick_.withdraw_start()
                           : kind == CommandKind::kHome ? tick_.withdraw_home()
                                                        : false;
    if (withdrawn || !detail::wait_until(acknowledged, timeout_s_)) {
      return reply(false, name +
                              " refused: the loop did not take it within the command timeout "
                              "(no good motor reading, or the loop is not running); state " +
                              state_text(tick_));
    }
  }
  const bool accepted = tick_.last_request_accepted();
  // The state after the tick that took it.
  const std::uint64_t tick = tick_.ticks_done();
  (void)detail::wait_until([&] { return tick_.ticks_done() > tick; }, timeout_s_);
  if (!accepted) {
    const core::MoveCheck refusal = tick_.last_refusal();
    if (refusal.refusal != core::MoveRefusal::kNone) {
      return reply(false, name + " refused: " + detail::refusal_text(refusal) + "; state " +
                              state_text(tick_));
    }
    const State s = tick_.published_state();
    if (kind == CommandKind::kHold && (s == State::kReady || s == State::kFault)) {
      return reply(true, "hold: already holding (state " + state_text(tick_) + ")");
    }
    return reply(false, name + " refused in state " + state_text(tick_));
  }
  return reply(true, name + ": state " + state_text(tick_));
}

// Waits for the loop to take a request made by make(); false (withdrawn) if it did not in time.
bool DaemonCommands::taken(const std::function<void()>& make,
                           const std::function<bool()>& withdraw) {
  const std::uint64_t taken = tick_.requests_taken();
  make();
  const auto acknowledged = [&] { return tick_.requests_taken() > taken; };
  if (detail::wait_until(acknowledged, timeout_s_)) return true;
  return !withdraw() && detail::wait_until(acknowledged, timeout_s_);
}

io::CommandReply DaemonCommands::jog(const std::string& joint_text, const std::string& step_text) {
  int joint = 0;
  const char* jend = joint_text.data() + joint_text.size();
  const auto [jp, jerr] = std::from_chars(joint_text.data(), jend, joint);
  double step = 0.0;
  char* send = nullptr;
  step = std::strtod(step_text.c_str(), &send);
  const bool step_ok = !step_text.empty() && send == step_text.c_str() + step_text.size();
  if (jerr != std::errc{} || jp != jend || joint < 1 || joint > kJointCount || !step_ok) {
    return reply(false, "jog refused: expected a joint 1 to 6 and a step in rad, got '" +
                            joint_text + "' '" + step_text + "'");
  }
  if (tick_.published_state() != State::kReady) {
    return reply(false, "jog refused: only from a hold (state ready); state " + state_text(tick_));
  }
  if (!taken([&] { tick_.request_jog(joint - 1, step); }, [&] { return tick_.withdraw_jog(); })) {
    return reply(false,
                 "jog refused: the loop did not take it within the command timeout (no good "
                 "motor reading, or the loop is not running); state " +
                     state_text(tick_));
  }
  const bool accepted = tick_.last_request_accepted();
  const core::MoveCheck refusal = tick_.last_refusal();
  const std::uint64_t tick = tick_.ticks_done();
  (void)detail::wait_until([&] { return tick_.ticks_done() > tick; }, timeout_s_);
  char what[96];
  std::snprintf(what, sizeof what, "jog joint %d by %.4g rad", joint, step);
  if (!accepted) {
    const std::string why = refusal.refusal != core::MoveRefusal::kNone
                                ? detail::refusal_text(refusal)
                                : "not from state " + state_text(tick_);
    return reply(false, std::string(what) + " refused: " + why);
  }
  return reply(true, std::string(what) + ": state " + state_text(tick_) +
                         (tick_.published_reduced_speed() ? " (reduced speed)" : ""));
}

io::CommandReply DaemonCommands::reduced_speed(bool on) {
  const std::string name = on ? "reduced speed on" : "reduced speed off";
  if (!taken([&] { tick_.request_reduced_speed(on); },
             [&] { return tick_.withdraw_reduced_speed(); })) {
    return reply(false, name + " refused: the loop did not take it within the command timeout");
  }
  if (!tick_.last_request_accepted()) {
    return reply(false, name + " refused: not while the arm moves (state " + state_text(tick_) +
                            "); hold first");
  }
  const std::uint64_t tick = tick_.ticks_done();
  (void)detail::wait_until([&] { return tick_.ticks_done() > tick; }, timeout_s_);
  return reply(true,
               on ? "reduced speed on: every moving goal capped; state " + state_text(tick_)
                  : "reduced speed off: full speed on the next move; state " + state_text(tick_));
}

io::CommandReply DaemonCommands::clear_fault() {
  if (tick_.published_state() != State::kFault) {
    return reply(false, "clear refused: no fault to clear (state " + state_text(tick_) + ")");
  }
  // Off the loop thread, with the loop off the devices: a driver's recover() (stopping its bus
  // thread, rebooting motors) must not race the loop's read() and write(). On release the loop
  // holds where it then finds the motors.
  tick_.request_device_release(true);
  if (!detail::wait_until([&] { return tick_.devices_released(); }, timeout_s_)) {
    tick_.request_device_release(false);
    return reply(false,
                 "clear refused: the loop did not release the devices within the command "
                 "timeout; state " +
                     state_text(tick_));
  }
  const hw::RecoverResult recovered = hardware_.recover();
  tick_.request_device_release(false);
  (void)detail::wait_until([&] { return !tick_.devices_released(); }, timeout_s_);
  if (recovered == hw::RecoverResult::kFailed) {
    return reply(false,
                 "clear refused: the hardware's recover() failed; state " + state_text(tick_));
  }
  const std::string cause = state_text(tick_);
  const std::uint64_t taken = tick_.requests_taken();
  tick_.request_clear_fault();
  if (!detail::wait_until([&] { return tick_.requests_taken() > taken; }, timeout_s_)) {
    return reply(false, "clear refused: the loop did not take it within the command timeout");
  }
  if (!tick_.last_request_accepted()) return reply(false, "clear refused in state " + cause);
  return reply(true, std::string("clear: ") + cause + " cleared, hardware " +
                         hw::to_string(recovered) + "; state ready (start to follow again)");
}

io::CommandReply DaemonCommands::operator_flag(CommandKind kind) {
  const char* done = "";
  switch (kind) {
    case CommandKind::kEnable:
      tick_.set_operator_enabled(true);
      done = "enabled: the mapping re-anchors and follows (unless clutched)";
      break;
    case CommandKind::kDisable:
      tick_.set_operator_enabled(false);
      done = "disabled: the slave holds its target";
      break;
    case CommandKind::kClutchOn:
      tick_.set_operator_clutch(true);
      done = "clutch on: the slave holds, the master moves freely";
      break;
    default:
      tick_.set_operator_clutch(false);
      done = "clutch off: the mapping re-anchors and follows (unless disabled)";
      break;
  }
  // Taken once a whole tick has started after the store.
  const std::uint64_t tick = tick_.ticks_done();
  if (!detail::wait_until([&] { return tick_.ticks_done() >= tick + 2; }, timeout_s_)) {
    return reply(false, std::string(to_string(kind)) +
                            ": set, but the loop ran no tick within the command timeout");
  }
  return reply(true, std::string(done) + "; state " + state_text(tick_));
}

}  // namespace teleop::app
