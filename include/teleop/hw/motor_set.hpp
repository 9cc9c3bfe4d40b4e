#pragma once
// The six joint motors, whatever drives them (DYNAMIXEL bus or simulation).
// Lifecycle as in ros2_control: configure → activate → (read, write)* → deactivate, and
// recover() from a latched fault on explicit command (see recover_result.hpp).
// configure() and activate() run before the loop and may throw HardwareError; read() and
// write() run in the loop: noexcept, allocation-free, errors as HwResult.
//
// Tick budget (the same for every device interface in this folder): all the read() and write()
// calls of one tick together may spend at most a tenth of the period (100 µs at 1 kHz); the
// rest is the controller's and the margin against jitter. So a call never waits for the
// device. A bus whose transaction does not fit (a DYNAMIXEL Sync Read and Sync Write of six
// motors at 4 Mbit/s is several hundred µs with the return delays) runs on its own thread,
// behind mailboxes (core::LatestValue): write() posts the goal and returns, the bus thread
// sends it and reads the motors once a period, read() copies the newest reading it published.
// When the bus falls behind, read() finds no reading newer than the one it returned before and
// returns kTimeout with the old state kept; the tick counts it, and
// safety.max_consecutive_hw_errors of them in a row are a fault. A tick that runs over its
// period anyway is counted by the loop as an overrun.

#include <array>
#include <cstdint>

#include <teleop/core/types.hpp>
#include <teleop/hw/hardware_result.hpp>
#include <teleop/hw/recover_result.hpp>

namespace teleop::hw {

/// What the motors report. Motor-side angles γ', not joint angles.
struct MotorState {
  JointVector position_rad{JointVector::Zero()};  ///< present position γ' [rad], 4096 ticks a turn
  JointVector velocity_rad_s{JointVector::Zero()};         ///< present velocity [rad/s]
  JointVector current_A{JointVector::Zero()};              ///< present current [A]
  std::array<std::uint8_t, kJointCount> hardware_error{};  ///< DYNAMIXEL error bits (0 = healthy)
  /// Bit j: joint j's motor reads torque off while the set holds it on, with no alert (switched
  /// off by another program on the bus, or its RAM reset by a brown-out): the joint is limp.
  std::uint8_t torque_off{0};
  /// How each motor's reply went in the newest bus cycle: kTimeout no reply, kCommError a
  /// corrupt one (CRC, short). A fault names the first motor that failed from it; all failed:
  /// the chain as a whole did not answer (a DYNAMIXEL fast sync read names no motor).
  std::array<HwResult, kJointCount> reply{};
  double stamp_s{0.0};  ///< time of the reading [s]
  /// How old the reading was when read() returned it (a bus on its own thread lags) [s].
  double age_s{0.0};
};

/// What the loop sends each tick.
struct MotorCommand {
  JointVector goal_position_rad{JointVector::Zero()};  ///< goal position γ [rad]
  /// Profile velocity [rad/s]; 0 means the motor's highest (used on a reversal, Sec. IV-A).
  JointVector profile_velocity_rad_s{JointVector::Zero()};
  /// Profile acceleration [rad/s²]; 0 means the motor's highest (used on a reversal, Sec. IV-A).
  /// A DYNAMIXEL ignores it while the profile velocity is 0 (no profile: a step).
  JointVector profile_acceleration_rad_s2{JointVector::Zero()};
};

class MotorSet {
 public:
  virtual ~MotorSet() = default;
  MotorSet() = default;
  MotorSet(const MotorSet&) = delete;
  MotorSet& operator=(const MotorSet&) = delete;
  MotorSet(MotorSet&&) = delete;
  MotorSet& operator=(MotorSet&&) = delete;

  /// Finds the devices and writes their settings; throws HardwareError if one does not answer.
  virtual void configure() = 0;
  /// Torque on, goal = present position.
  virtual void activate() = 0;
  /// Torque off (where configured); safe to call more than once and from a stop path.
  virtual void deactivate() noexcept = 0;

  /// Off the loop, on explicit command, after a fault: for a DYNAMIXEL hardware alert, reboot
  /// the alarmed motors, re-apply the RAM settings configure() wrote, torque on with goal =
  /// present position. Blocks as long as that takes (a reboot: hundreds of ms).
  virtual RecoverResult recover() noexcept { return RecoverResult::kNothingToRecover; }

  /// Between configure() and activate(), off the loop: one reading of the motors at rest, torque
  /// off, for the start-up checks and the calibration tool. kNotActive where the device has no
  /// such reading (the simulated plant); other results as read(). Never moves a motor.
  virtual HwResult read_at_rest(MotorState& /*state*/) { return HwResult::kNotActive; }

  /// The bus ID of joint's motor, for a fault's text (0: a device without IDs). Any thread.
  [[nodiscard]] virtual std::uint8_t motor_id(std::size_t joint) const noexcept {
    (void)joint;
    return 0;
  }

  /// The newest reading (stamp_s tells its age); kTimeout keeps the previous state.
  virtual HwResult read(MotorState& state) noexcept = 0;
  /// Hands the goal to the device (or its bus thread); never waits for the bus.
  virtual HwResult write(const MotorCommand& command) noexcept = 0;
};

}  // namespace teleop::hw
