#pragma once
// A chain of simulated X-series motors behind one Protocol 2.0 bus: each a control table that
// answers ping, read, write, reboot, sync read/write and fast sync read as the real firmware
// does (return delay, result codes, the alert bit, torque-off EEPROM rule, bus watchdog), with
// injected faults. No I/O: handle() turns one instruction packet into reply bytes.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <teleop/hw/dynamixel/packet_codec.hpp>
#include <teleop/hw/dynamixel/protocol.hpp>
#include <teleop/hw/motor_set.hpp>
#include <teleop/hw/rig_sim/fault_schedule.hpp>
#include <teleop/hw/rig_sim/wire_record.hpp>

namespace teleop::hw::rigsim {

struct MotorChainParams {
  std::vector<std::uint8_t> ids{1, 2, 3, 4, 5, 6};  ///< the chain, joint 1 first
  std::uint16_t model{1020};                        ///< model number (XM430-W350)
  bool fast_sync_read{true};                        ///< firmware with 0x8A
  double current_unit_A{0.00269};                   ///< present current LSB [A]
  double reboot_s{0.3};                             ///< silent while rebooting [s]
  /// How each horn was assembled, motor by motor (empty: every one as ROBOTIS' tools read it,
  /// raw 2048 at 0 rad and the same direction): the raw reading where the plant's motor angle
  /// is 0 [ticks], and +1, or -1 for a motor mounted the other way round.
  std::vector<double> raw_at_zero;
  std::vector<int> direction;
  /// Motor angle per joint angle of each joint, for a hand-move fault given in joint angle
  /// (empty: 1).
  std::vector<double> joint_ratio;
  /// Shutdown (63, EEPROM) of every motor: which hardware errors switch torque off and set the
  /// alert (the X series' factory value: overheating, electrical shock, overload).
  std::uint8_t shutdown{dynamixel::kErrorOverheating | dynamixel::kErrorElectricalShock |
                        dynamixel::kErrorOverload};
  /// Keep a record of what every motor received (WireEvent), for a test of what reached them.
  bool record_wire{false};
};

/// One reply (or a group, e.g. a sync read's) to put on the line after delay_s.
struct Reply {
  std::vector<std::uint8_t> bytes;  ///< what goes on the wire
  double extra_delay_s{0.0};        ///< on top of wire time and latency (return delay, late)
};

struct ChainCounters {
  std::uint64_t packets{0};          ///< instruction packets received
  std::uint64_t crc_errors{0};       ///< instruction packets with a bad CRC
  std::uint64_t goal_writes{0};      ///< sync writes of goal position
  std::uint64_t profile_writes{0};   ///< sync writes of profile acceleration or velocity
  std::uint64_t sync_reads{0};       ///< sync reads
  std::uint64_t fast_sync_reads{0};  ///< fast sync reads
  std::uint64_t replies{0};          ///< status packets sent
  std::uint64_t dropped_replies{0};  ///< held back by a fault
  std::uint64_t watchdog_trips{0};   ///< bus watchdog expiries
};

class MotorChain {
 public:
  MotorChain(MotorChainParams params, FaultSchedule& faults);

  /// One received packet at now_s → replies (appended to out).
  void handle(const hw::dynamixel::Packet& packet, double now_s, std::vector<Reply>& out);
  void count_crc_error() noexcept { ++counters_.crc_errors; }

  /// What the motors command their drives: goal positions (torque-off motors hold where they
  /// are, or where a hand-move fault turns them), profile velocities and accelerations.
  [[nodiscard]] hw::MotorCommand command() const noexcept;
  /// The drives' state into the control tables (present position, velocity, current); also
  /// runs the watchdog and scheduled hardware errors.
  void update(const hw::MotorState& state, double now_s) noexcept;

  [[nodiscard]] const ChainCounters& counters() const noexcept { return counters_; }
  /// Every goal, torque write and reboot each motor received (empty unless record_wire).
  [[nodiscard]] const std::vector<WireEvent>& wire() const noexcept { return wire_; }
  [[nodiscard]] bool torque_enabled(std::size_t joint) const noexcept;
  [[nodiscard]] std::uint8_t hardware_error(std::size_t joint) const noexcept;
  [[nodiscard]] std::size_t size() const noexcept { return motors_.size(); }
  /// One byte of a motor's control table.
  [[nodiscard]] std::uint8_t register_u8(std::size_t joint, std::uint16_t address) const noexcept {
    return motors_[joint].table[address];
  }

 private:
  struct Motor {
    std::uint8_t id{1};
    std::array<std::uint8_t, 256> table{};
    double last_heard_s{0.0};
    double rebooting_until_s{-1.0};
    bool watchdog_tripped{false};
    double raw_at_zero{2048.0};  // the encoder as assembled: raw at plant angle 0 [ticks]
    int direction{1};            // -1: mounted the other way round
    double joint_ratio{1.0};     // motor angle per joint angle, for a hand move
    double held_rad{0.0};        // torque off: where the drive holds (a hand moves it) [rad]
  };
  /// A register value [ticks] as the plant's motor angle [rad], and back.
  [[nodiscard]] static double plant_rad(const Motor& m, std::int32_t raw) noexcept;
  [[nodiscard]] static std::int32_t raw_ticks(const Motor& m, double plant_rad) noexcept;
  /// A hand turning torque-off motors over [from_s, to_s).
  void move_by_hand(Motor& m, double from_s, double to_s) noexcept;
  void reset_ram(Motor& m) noexcept;
  Motor* find(std::uint8_t id) noexcept;
  /// A write from the host: the result code (0 ok).
  std::uint8_t apply_write(Motor& m, std::uint16_t address, std::span<const std::uint8_t> data,
                           double now_s);
  void status(Motor& m, std::uint8_t result, std::span<const std::uint8_t> data, double now_s,
              std::vector<Reply>& out);
  /// The result code a write would get (0: taken).
  [[nodiscard]] std::uint8_t write_result(const Motor& m, std::uint16_t address,
                                          std::span<const std::uint8_t> data) const noexcept;
  /// False when a fault swallows this motor's reply.
  bool answers(const Motor& m, double now_s) noexcept;
  std::uint8_t error_byte(const Motor& m, std::uint8_t result) const noexcept;
  /// Into the wire record: what a write to address did to motor m.
  void record(const Motor& m, std::uint16_t address, std::span<const std::uint8_t> data,
              std::uint8_t result, double now_s);
  /// The scheduled faults that act on a motor without a packet (power cycle, torque off).
  void disturb(Motor& m, double now_s) noexcept;

  MotorChainParams params_;
  FaultSchedule& faults_;
  std::vector<Motor> motors_;
  ChainCounters counters_{};
  std::vector<WireEvent> wire_;
  double last_update_s_{0.0};
};

}  // namespace teleop::hw::rigsim
