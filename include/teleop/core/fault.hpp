#pragma once
// The faults that stop the arm, from the controller, the safety monitor and the hardware, listed
// once (TELEOP_FAULT_LIST): the enum, its count, the names the summary, the command replies and
// the DDS diagnostics use, the code the telemetry's controller_status column holds, and the text
// of docs/faults.md (what raises it, what the daemon does, what the operator does next) all come
// from the one list, so a new check is one row here. Core holds no text made at run time: the
// record of one latched fault and its text are the daemon's (app/fault.hpp).

#include <array>
#include <cstddef>
#include <cstdint>

namespace teleop::core {

/// A fault's code in the telemetry's controller_status column when the controller returned it;
/// hardware faults are latched by the tick, never returned by a controller step, and have none.
inline constexpr std::uint8_t kNoStatusCode = 0xFF;

namespace fault_text {
// Every fault latches the fault state: the controller holds the last good measured position,
// nothing follows the master until `clear` and then `start`; --fast ends the run; a run that ends
// in fault exits 4.
inline constexpr const char* kHolds = "latches fault: holds the last good position";
}  // namespace fault_text

// X(enumerator, name, controller_status code, raised when, the daemon does, the operator does
// next). The codes are the CSV's since before the list existed (faults and progress values
// shared one enum then): keep them, and give a new controller fault an unused one.
#define TELEOP_FAULT_LIST(X)                                                                      \
  X(kIkFailed, "ik_failed", 2,                                                                    \
    "the master's target has no admissible IK solution (out of reach, or every solution "         \
    "outside the joint limits)",                                                                  \
    fault_text::kHolds, "bring the master back into the workspace, `clear`, `start`")             \
  X(kStepTooLarge, "step_too_large", 3,                                                           \
    "the IK solution jumped more than `controller.max_joint_step_rad` from the last goal",        \
    fault_text::kHolds, "move the master slowly back to the slave's pose, `clear`, `start`")      \
  X(kInvalidInput, "invalid_input", 4,                                                            \
    "a non-finite measurement reached the controller (motor position, wrench)",                   \
    fault_text::kHolds,                                                                           \
    "check the device named in the summary's hardware errors, `clear`, `start`")                  \
  X(kMotorRead, "motor_read", kNoStatusCode,                                                      \
    "`safety.max_consecutive_hw_errors` motor reads in a row brought no good reading: the "       \
    "text names the motor that gave no reply or a corrupt one (CRC, length), or says the bus "    \
    "fell behind",                                                                                \
    fault_text::kHolds,                                                                           \
    "check the named motor's cable and power (its LED), `clear` (which re-activates the bus), "   \
    "`start`")                                                                                    \
  X(kMotorWrite, "motor_write", kNoStatusCode,                                                    \
    "`safety.max_consecutive_hw_errors` goal writes in a row were refused (a goal out of range "  \
    "or not finite, a latched bus fault)",                                                        \
    fault_text::kHolds, "read the summary's motors section, `clear`, `start`")                    \
  X(kFtRead, "ft_read", kNoStatusCode,                                                            \
    "`safety.max_consecutive_hw_errors` F/T reads in a row brought no record "                    \
    "(`hardware.ft.silence_timeout_s` of silence: cable, power, a box rebooting)",                \
    fault_text::kHolds,                                                                           \
    "check the Net F/T's link and power; once it streams again (a rebooted box is taken up "      \
    "with its new sequence), `clear`, `start`")                                                   \
  X(kForceLimit, "force_limit", 9,                                                                \
    "the force at the tool over `safety.force_limit_N` (magnitude) for "                          \
    "`safety.force_limit_ticks` ticks; the unfiltered force (tared, before the low-pass and "     \
    "the deadband: no `wrench.*` setting hides it)",                                              \
    fault_text::kHolds, "take the tool out of contact with the master, `clear`, `start`")         \
  X(kOscillation, "oscillation", 10, "a fast oscillation of X_f or F that does not die out",      \
    fault_text::kHolds,                                                                           \
    "lower the impedance or adaptive gains (`teleopctl tune`), `clear`, `start`")                 \
  X(kJointPositionLimit, "joint_position_limit", 11,                                              \
    "a joint target outside the URDF's limits (less `safety.joint_limit_margin_rad`)",            \
    fault_text::kHolds, "bring the master back inside the workspace, `clear`, `start`")           \
  X(kJointVelocityLimit, "joint_velocity_limit", 12,                                              \
    "a joint target faster than the URDF's velocity limit times "                                 \
    "`safety.velocity_limit_scale`",                                                              \
    fault_text::kHolds, "move the master slower, `clear`, `start`")                               \
  X(kInvalidGoal, "invalid_goal", 13, "a non-finite joint target or motor goal",                  \
    fault_text::kHolds, "report it (a bug); `clear`, `start`")                                    \
  X(kMotorAlert, "motor_alert", kNoStatusCode,                                                    \
    "a motor set the alert bit of its status packets: the text names its ID, its joint and "      \
    "the Hardware Error Status bits (overload, overheating, input_voltage, electrical_shock, "    \
    "motor_encoder); the motor has switched its own torque off",                                  \
    "latches fault at once: the other motors hold the last good position; the alarmed motor "     \
    "refuses torque until it is rebooted",                                                        \
    "find the cause (load, temperature, supply), then `clear`: it reboots the alarmed motor, "    \
    "writes its settings again and holds where it is; `start`")                                   \
  X(kMotorTorqueOff, "motor_torque_off", kNoStatusCode,                                           \
    "a motor reads Torque Enable 0 while the daemon holds it on, with no alert (another "         \
    "program on the bus, or a brown-out that reset its RAM): the joint is limp",                  \
    "latches fault at once: the other motors hold the last good position",                        \
    "find who switched it off (another tool on the bus, the supply), then `clear`: it switches "  \
    "the torque on again at the present position; `start`")                                       \
  X(kFtStatus, "ft_status", kNoStatusCode,                                                        \
    "an F/T record's status word has a fault bit of `hardware.ft.fault_status_mask` (bit 31 "     \
    "error summary, bit 17 saturation); the text gives the word and its bits",                    \
    "latches fault at once", "unload the sensor (saturation) or check the box, `clear`, `start`") \
  X(kInvalidImpedance, "invalid_impedance", 17,                                                   \
    "the impedance's X_f is not finite (its M, D, K are refused at start-up and live when they "  \
    "cannot be discretised: this is the guard behind that check)",                                \
    fault_text::kHolds,                                                                           \
    "report it (a bug) with the `impedance.*` in force (`teleopctl get`); `clear`, `start`")

enum class Fault : std::uint8_t {
#define TELEOP_FAULT_ENUMERATOR(id, ...) id,
  TELEOP_FAULT_LIST(TELEOP_FAULT_ENUMERATOR)
#undef TELEOP_FAULT_ENUMERATOR
};

/// What the list says of one fault.
struct FaultInfo {
  Fault fault;                ///< the enum value
  const char* name;           ///< its name in the summary, the replies and the diagnostics
  std::uint8_t status_code;   ///< its controller_status code in the telemetry (or kNoStatusCode)
  const char* raised_when;    ///< the condition
  const char* daemon_does;    ///< the daemon's reaction
  const char* operator_does;  ///< what the operator does next
};

/// Every fault, in enum order (indexed by the enum value).
inline constexpr std::array kFaultTable{
#define TELEOP_FAULT_ROW(id, ...) FaultInfo{Fault::id, __VA_ARGS__},
    TELEOP_FAULT_LIST(TELEOP_FAULT_ROW)
#undef TELEOP_FAULT_ROW
};
inline constexpr std::size_t kFaultCount = kFaultTable.size();

[[nodiscard]] constexpr const FaultInfo& info(Fault fault) noexcept {
  return kFaultTable[static_cast<std::size_t>(fault)];
}

/// The fault's name; "unknown" for a value outside the enum (a corrupt or newer record).
[[nodiscard]] constexpr const char* to_string(Fault fault) noexcept {
  const auto i = static_cast<std::size_t>(fault);
  return i < kFaultCount ? kFaultTable[i].name : "unknown";
}

}  // namespace teleop::core
