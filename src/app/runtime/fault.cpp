// The fault table: the one place a fault kind is named and documented. docs/faults.md holds
// fault_table_markdown()'s output (test_fault_table.cpp keeps them equal).
#include <teleop/app/runtime/fault.hpp>

namespace teleop::app {

namespace {

// Every fault latches the fault state: the controller holds the last good measured position,
// nothing follows the master until `clear` and then `start`; --fast ends the run; a run that
// ends in fault exits 4.
constexpr const char* kHolds = "latches fault: holds the last good position";

constexpr std::array<FaultInfo, kFaultKindCount> kTable{{
    {FaultKind::kIkFailed, "ik_failed",
     "the master's target has no admissible IK solution (out of reach, or every solution "
     "outside the joint limits)",
     kHolds, "bring the master back into the workspace, `clear`, `start`"},
    {FaultKind::kStepTooLarge, "step_too_large",
     "the IK solution jumped more than `controller.max_joint_step_rad` from the last goal", kHolds,
     "move the master slowly back to the slave's pose, `clear`, `start`"},
    {FaultKind::kInvalidInput, "invalid_input",
     "a non-finite measurement reached the controller (motor position, wrench)", kHolds,
     "check the device named in the summary's hardware errors, `clear`, `start`"},
    {FaultKind::kMotorRead, "motor_read",
     "`safety.max_consecutive_hw_errors` motor reads in a row brought no good reading: the "
     "text names the motor that gave no reply or a corrupt one (CRC, length), or says the bus "
     "fell behind",
     kHolds,
     "check the named motor's cable and power (its LED), `clear` (which re-activates the bus), "
     "`start`"},
    {FaultKind::kMotorWrite, "motor_write",
     "`safety.max_consecutive_hw_errors` goal writes in a row were refused (a goal out of range "
     "or not finite, a latched bus fault)",
     kHolds, "read the summary's motors section, `clear`, `start`"},
    {FaultKind::kFtRead, "ft_read",
     "`safety.max_consecutive_hw_errors` F/T reads in a row brought no record "
     "(`hardware.ft.silence_timeout_s` of silence: cable, power, a box rebooting)",
     kHolds,
     "check the Net F/T's link and power; once it streams again (a rebooted box is taken up "
     "with its new sequence), `clear`, `start`"},
    {FaultKind::kForceLimit, "force_limit",
     "the force at the tool over `safety.force_limit_N` (magnitude) for `safety.force_limit_ticks` "
     "ticks",
     kHolds, "take the tool out of contact with the master, `clear`, `start`"},
    {FaultKind::kOscillation, "oscillation", "a fast oscillation of X_f or F that does not die out",
     kHolds, "lower the impedance or adaptive gains (`teleopctl tune`), `clear`, `start`"},
    {FaultKind::kJointPositionLimit, "joint_position_limit",
     "a joint target outside the URDF's limits (less `safety.joint_limit_margin_rad`)", kHolds,
     "bring the master back inside the workspace, `clear`, `start`"},
    {FaultKind::kJointVelocityLimit, "joint_velocity_limit",
     "a joint target faster than the URDF's velocity limit times "
     "`safety.velocity_limit_scale`",
     kHolds, "move the master slower, `clear`, `start`"},
    {FaultKind::kInvalidGoal, "invalid_goal", "a non-finite joint target or motor goal", kHolds,
     "report it (a bug); `clear`, `start`"},
    {FaultKind::kMotorAlert, "motor_alert",
     "a motor set the alert bit of its status packets: the text names its ID, its joint and "
     "the Hardware Error Status bits (overload, overheating, input_voltage, electrical_shock, "
     "motor_encoder); the motor has switched its own torque off",
     "latches fault at once: the other motors hold the last good position; the alarmed motor "
     "refuses torque until it is rebooted",
     "find the cause (load, temperature, supply), then `clear`: it reboots the alarmed motor, "
     "writes its settings again and holds where it is; `start`"},
    {FaultKind::kFtStatus, "ft_status",
     "an F/T record's status word has a fault bit of `hardware.ft.fault_status_mask` (bit 31 "
     "error summary, bit 17 saturation); the text gives the word and its bits",
     "latches fault at once", "unload the sensor (saturation) or check the box, `clear`, `start`"},
}};

constexpr bool in_enum_order() {
  for (std::size_t i = 0; i < kTable.size(); ++i) {
    if (static_cast<std::size_t>(kTable[i].kind) != i) return false;
  }
  return true;
}
static_assert(in_enum_order(), "kTable is indexed by FaultKind");

}  // namespace

std::span<const FaultInfo> fault_table() noexcept {
  return kTable;
}

const char* to_string(FaultKind kind) noexcept {
  const auto i = static_cast<std::size_t>(kind);
  return i < kTable.size() ? kTable[i].name : "unknown";
}

std::string fault_table_markdown() {
  std::string out =
      "| fault | raised when | the daemon does | the operator does next |\n"
      "|---|---|---|---|\n";
  for (const FaultInfo& f : kTable) {
    out += std::string("| `") + f.name + "` | " + f.raised_when + " | " + f.daemon_does + " | " +
           f.operator_does + " |\n";
  }
  return out;
}

}  // namespace teleop::app
