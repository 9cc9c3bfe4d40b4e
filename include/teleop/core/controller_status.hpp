#pragma once
// What one controller step did: how far it got (its progress) and, for a refused step, the fault
// that refused it. A refused step sends the last goal again; its fault latches the daemon's fault
// state and names the cause in the summary. A stale master only holds: it is progress, not a fault.

#include <cstdint>
#include <optional>

#include <teleop/core/fault.hpp>

namespace teleop::core {

/// The values are the telemetry's controller_status codes, kept from when progress values and
/// faults shared one enum (the gaps are the controller faults' codes, in fault.hpp's list).
enum class Progress : std::uint8_t {
  kOk = 0,           ///< following: goals computed from the target
  kHolding = 1,      ///< hold: the goal is the captured position
  kHoming = 5,       ///< home: the goal is this tick's sample of the homing move
  kHomed = 6,        ///< home: the move has arrived, the goal is the home pose
  kNoGoal = 7,       ///< no measurement captured yet: there is nothing to send
  kMasterStale = 8,  ///< hold: the master's newest sample is older than the watchdog allows
  kJogging = 14,     ///< jog: the goal is this tick's sample of the jog
  kJogged = 15,      ///< jog: the move has arrived at its target
  kRefused = 16,     ///< a fault refused the step: the last goal is sent again
};

[[nodiscard]] const char* to_string(Progress progress) noexcept;

class ControllerStatus {
 public:
  // Implicit both ways in: a step returns `Progress::kOk` or `Fault::kStepTooLarge` alike.
  constexpr ControllerStatus(Progress progress) noexcept  // NOLINT(google-explicit-constructor)
      : progress_(progress) {}
  constexpr ControllerStatus(Fault fault) noexcept  // NOLINT(google-explicit-constructor)
      : progress_(Progress::kRefused), fault_(fault) {}

  /// kRefused exactly when there is a fault (a step never returns kRefused alone).
  [[nodiscard]] constexpr Progress progress() const noexcept { return progress_; }
  [[nodiscard]] constexpr std::optional<Fault> fault() const noexcept { return fault_; }

  /// The telemetry's controller_status value: the fault's code, else the progress value.
  [[nodiscard]] constexpr std::uint8_t code() const noexcept {
    return fault_ ? info(*fault_).status_code : static_cast<std::uint8_t>(progress_);
  }

  friend constexpr bool operator==(const ControllerStatus&, const ControllerStatus&) = default;

 private:
  Progress progress_;
  std::optional<Fault> fault_;
};

/// The fault's name for a refused step, else the progress's ("ok", "master_stale", ...).
[[nodiscard]] const char* to_string(ControllerStatus status) noexcept;

}  // namespace teleop::core
