#pragma once
// The faults the daemon latches, from the controller, the safety monitor and the hardware: one
// enum, one fixed-size record the loop fills (no text, no allocation: kind, motor, bits, ticks)
// and one table that names each, says what the daemon does and what the operator does next.
// The text is made from the record off the loop thread (describe(), fault_text.cpp), the same text
// for the run summary, its JSON, the command replies, the DDS diagnostics and teleopctl status; the
// table is docs/faults.md's (a test keeps the two equal).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace teleop::app {

enum class FaultKind : std::uint8_t {
  kIkFailed,            ///< controller: no admissible IK solution while following
  kStepTooLarge,        ///< controller: the solution jumped more than max_joint_step_rad
  kInvalidInput,        ///< controller: a non-finite measurement
  kMotorRead,           ///< too many failed motor reads in a row (no reply, corrupt reply)
  kMotorWrite,          ///< too many failed motor writes in a row
  kFtRead,              ///< too many failed F/T reads in a row (no record)
  kForceLimit,          ///< safety: |F| over safety.force_limit_N for its ticks
  kOscillation,         ///< safety: a fast oscillation of X_f or F (Fig. 7(d))
  kJointPositionLimit,  ///< safety: a joint target outside the URDF's limits
  kJointVelocityLimit,  ///< safety: a joint target faster than the URDF allows
  kInvalidGoal,         ///< safety: a non-finite goal
  kMotorAlert,          ///< a motor raised its alert: hardware error bits, torque off
  kFtStatus,            ///< the F/T's status word reports an error
};

/// One fault as the loop latched it: fixed size, filled without allocating.
struct FaultRecord {
  FaultKind kind{FaultKind::kIkFailed};  ///< what
  std::uint64_t tick{0};                 ///< latched at (tick number)
  double time_s{0.0};                    ///< latched at (nominal tick time) [s]
  std::uint64_t since_tick{0};           ///< the condition began (first failed call) [tick]
  double since_s{0.0};                   ///< the condition began [s]
  std::uint8_t detail{0};                ///< the IkStatus or HwResult behind it (enum value)
  std::int8_t joint{-1};                 ///< the motor's joint, 0-based; -1: no single motor
  std::uint8_t motor_id{0};              ///< its bus ID; 0: a device without IDs
  /// motor_alert: the motor's Hardware Error Status; ft_status: the status word; motor_read:
  /// the joints (bit i: joint i + 1) whose reply failed in the newest bus cycle.
  std::uint32_t bits{0};
  std::uint32_t count{0};  ///< calls that failed in a row when it latched (hardware faults)
};

/// What the documentation says of one kind.
struct FaultInfo {
  FaultKind kind;             ///< the enum value
  const char* name;           ///< its name in the summary, the replies and the diagnostics
  const char* raised_when;    ///< the condition
  const char* daemon_does;    ///< the daemon's reaction
  const char* operator_does;  ///< what the operator does next
};

/// Every kind, in enum order.
[[nodiscard]] std::span<const FaultInfo> fault_table() noexcept;
inline constexpr std::size_t kFaultKindCount = 13;

[[nodiscard]] const char* to_string(FaultKind kind) noexcept;

/// The record as text (fault_text.cpp): "motor_alert: motor ID 2 (joint 2): hardware error
/// overload (0x20), torque off; since tick 5012 (t = 5.012 s)". Allocates: never on the loop.
[[nodiscard]] std::string describe(const FaultRecord& fault);

/// docs/faults.md's table: one row per kind.
[[nodiscard]] std::string fault_table_markdown();

}  // namespace teleop::app
