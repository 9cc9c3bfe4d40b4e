#pragma once
// The wire record: every goal, torque write and reboot each simulated motor received, as it
// arrived (the value and the motor's answer), so a test checks what reached the motors on the
// devices' side of the wire rather than what the host says it sent.

#include <cstdint>
#include <ostream>
#include <vector>

namespace teleop::hw::rigsim {

/// What one motor received from the host, as the wire record keeps it.
enum class WireKind : std::uint8_t {
  kGoal,    ///< Goal Position (116) written
  kTorque,  ///< Torque Enable (64) written
  kReboot,  ///< the reboot instruction (0x08)
};

struct WireEvent {
  double time_s{0.0};       ///< rig time it arrived [s]
  std::uint64_t packet{0};  ///< the instruction packet's number since start
  std::uint8_t id{0};       ///< the motor
  WireKind kind{WireKind::kGoal};
  std::int32_t raw{0};     ///< the value written (goal [ticks], torque 0/1; 0 for a reboot)
  double motor_rad{0.0};   ///< a goal as the plant's motor angle (the horn as assembled) [rad]
  std::uint8_t result{0};  ///< the motor's result code: 0 taken, else refused
};

/// The record as CSV: a header `time_s,packet,id,kind,raw,motor_rad,result`, one event a row,
/// kind `goal`, `torque` or `reboot`.
void write_wire_csv(std::ostream& out, const std::vector<WireEvent>& events);

}  // namespace teleop::hw::rigsim
