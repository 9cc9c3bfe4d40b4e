#include <algorithm>
#include <cmath>

#include <teleop/hw/dynamixel/protocol.hpp>
#include <teleop/hw/motor_ticks.hpp>
#include <teleop/hw/rig_sim/motor_chain.hpp>

namespace teleop::hw::rigsim {

namespace dxl = hw::dynamixel;
namespace addr = hw::dynamixel::address;

namespace {

constexpr double kRadPerSPerUnit = 0.229 * 2.0 * 3.14159265358979323846 / 60.0;
constexpr double kRadPerS2PerUnit = 214.577 * 2.0 * 3.14159265358979323846 / 3600.0;
constexpr std::uint8_t kFirmware = 46;
constexpr std::size_t kTableSize = 147;  // up to present temperature
// Shutdown (63, EEPROM): which hardware errors shut the motor down; the X series' factory value
// is overheating, electrical shock and overload (e-Manual). Only those set Hardware Error
// Status (70) and clear Torque Enable (64).
constexpr std::uint16_t kShutdown = 63;

std::int32_t i32(const std::uint8_t* p) {
  return static_cast<std::int32_t>(dxl::le32(p));
}

}  // namespace

MotorChain::MotorChain(MotorChainParams params, FaultSchedule& faults)
    : params_(std::move(params)), faults_(faults) {
  for (std::size_t j = 0; j < params_.ids.size(); ++j) {
    Motor m;
    m.id = params_.ids[j];
    const std::uint8_t id = m.id;
    if (j < params_.raw_at_zero.size()) m.raw_at_zero = params_.raw_at_zero[j];
    if (j < params_.direction.size()) m.direction = params_.direction[j] < 0 ? -1 : 1;
    if (j < params_.joint_ratio.size()) m.joint_ratio = params_.joint_ratio[j];
    m.table[addr::kModelNumber] = static_cast<std::uint8_t>(params_.model);
    m.table[addr::kModelNumber + 1] = static_cast<std::uint8_t>(params_.model >> 8);
    m.table[addr::kFirmwareVersion] = kFirmware;
    m.table[addr::kId] = id;
    m.table[8] = 3;                         // baud rate: 1 Mbps code
    m.table[addr::kReturnDelayTime] = 250;  // factory: 500 µs, which the driver must clear
    m.table[addr::kOperatingMode] = dxl::kOperatingModePosition;
    m.table[kShutdown] = params_.shutdown;
    reset_ram(m);
    motors_.push_back(m);
  }
}

void MotorChain::reset_ram(Motor& m) noexcept {
  std::fill(m.table.begin() + 64, m.table.end(), 0);
  m.watchdog_tripped = false;
  // Goal = present, so a reboot moves nothing.
  std::copy_n(&m.table[addr::kPresentPosition], 4, &m.table[addr::kGoalPosition]);
}

double MotorChain::plant_rad(const Motor& m, std::int32_t raw) noexcept {
  return m.direction * (raw - m.raw_at_zero) * hw::kRadPerTick;
}

std::int32_t MotorChain::raw_ticks(const Motor& m, double plant_rad) noexcept {
  return static_cast<std::int32_t>(
      std::lround(m.raw_at_zero + m.direction * plant_rad / hw::kRadPerTick));
}

void MotorChain::move_by_hand(Motor& m, double from_s, double to_s) noexcept {
  const double present = plant_rad(m, i32(&m.table[addr::kPresentPosition]));
  if (m.table[addr::kTorqueEnable] != 0) {
    m.held_rad = present;
    return;
  }
  const Fault* hand = faults_.peek(FaultKind::kHandMove, m.id, from_s);
  if (hand == nullptr) {
    // Where it rests; a hand move keeps its own target, as the drive lags a few ms behind it.
    if (faults_.peek(FaultKind::kHandMove, m.id, from_s - 0.1) == nullptr) m.held_rad = present;
    return;
  }
  // The hand turns the joint by `angle` evenly over the fault's window.
  const double window = hand->until_s - hand->at_s;
  const double overlap = std::min(to_s, hand->until_s) - std::max(from_s, hand->at_s);
  if (overlap > 0.0 && window > 0.0) {
    m.held_rad += hand->angle_rad * m.joint_ratio * overlap / window;
    faults_.take(FaultKind::kHandMove, m.id, from_s);
  }
}

MotorChain::Motor* MotorChain::find(std::uint8_t id) noexcept {
  for (Motor& m : motors_) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

bool MotorChain::torque_enabled(std::size_t joint) const noexcept {
  return motors_[joint].table[addr::kTorqueEnable] != 0;
}

std::uint8_t MotorChain::hardware_error(std::size_t joint) const noexcept {
  return motors_[joint].table[addr::kHardwareErrorStatus];
}

std::uint8_t MotorChain::error_byte(const Motor& m, std::uint8_t result) const noexcept {
  return static_cast<std::uint8_t>(result |
                                   (m.table[addr::kHardwareErrorStatus] != 0 ? dxl::kAlertBit : 0));
}

bool MotorChain::answers(const Motor& m, double now_s) noexcept {
  if (now_s < m.rebooting_until_s) return false;
  if (faults_.take(FaultKind::kSilent, m.id, now_s) != nullptr ||
      faults_.take(FaultKind::kDropReply, m.id, now_s) != nullptr) {
    ++counters_.dropped_replies;
    return false;
  }
  return true;
}

void MotorChain::status(Motor& m, std::uint8_t result, std::span<const std::uint8_t> data,
                        double now_s, std::vector<Reply>& out) {
  if (!answers(m, now_s)) return;
  Reply r;
  r.bytes.resize(dxl::kMaxPacketBytes);
  r.bytes.resize(dxl::encode_status(r.bytes, m.id, error_byte(m, result), data));
  if (faults_.take(FaultKind::kCorruptCrc, m.id, now_s) != nullptr) r.bytes.back() ^= 0x5A;
  if (const Fault* late = faults_.take(FaultKind::kLateReply, m.id, now_s)) {
    r.extra_delay_s += late->delay_s;
  }
  r.extra_delay_s += m.table[addr::kReturnDelayTime] * 2e-6;
  ++counters_.replies;
  out.push_back(std::move(r));
}

void MotorChain::record(const Motor& m, std::uint16_t address, std::span<const std::uint8_t> data,
                        std::uint8_t result, double now_s) {
  if (!params_.record_wire) return;
  const auto covers = [&](std::uint16_t a, std::size_t n) {
    return address <= a && address + data.size() >= a + n;
  };
  WireEvent e{now_s, counters_.packets, m.id, WireKind::kGoal, 0, 0.0, result};
  if (covers(addr::kTorqueEnable, 1)) {
    e.kind = WireKind::kTorque;
    e.raw = data[addr::kTorqueEnable - address];
    wire_.push_back(e);
  }
  if (covers(addr::kGoalPosition, 4)) {
    e.kind = WireKind::kGoal;
    e.raw = i32(&data[addr::kGoalPosition - address]);
    e.motor_rad = plant_rad(m, e.raw);
    wire_.push_back(e);
  }
}

std::uint8_t MotorChain::apply_write(Motor& m, std::uint16_t address,
                                     std::span<const std::uint8_t> data, double now_s) {
  const std::uint8_t result = write_result(m, address, data);
  record(m, address, data, result, now_s);
  if (result != 0) return result;
  std::copy(data.begin(), data.end(), m.table.begin() + address);
  if (address == addr::kBusWatchdog && data[0] == 0) m.watchdog_tripped = false;
  return 0;
}

std::uint8_t MotorChain::write_result(const Motor& m, std::uint16_t address,
                                      std::span<const std::uint8_t> data) const noexcept {
  const auto r = [](dxl::ResultCode c) { return static_cast<std::uint8_t>(c); };
  if (address + data.size() > kTableSize) return r(dxl::ResultCode::kDataRangeError);
  const bool torque = m.table[addr::kTorqueEnable] != 0;
  // EEPROM only with torque off; model, firmware and everything from 120 up are read-only.
  if ((address < 64 && torque) || address < addr::kId || address + data.size() > 120 ||
      (address <= addr::kHardwareErrorStatus &&
       address + data.size() > addr::kHardwareErrorStatus)) {
    return r(dxl::ResultCode::kAccessError);
  }
  if (address <= addr::kTorqueEnable && address + data.size() > addr::kTorqueEnable &&
      data[addr::kTorqueEnable - address] != 0 && m.table[addr::kHardwareErrorStatus] != 0) {
    return r(dxl::ResultCode::kResultFail);  // no torque while a hardware error stands
  }
  if (m.watchdog_tripped && address == addr::kGoalPosition) {
    return r(dxl::ResultCode::kResultFail);  // until the host clears the watchdog
  }
  return 0;
}

void MotorChain::handle(const dxl::Packet& packet, double now_s, std::vector<Reply>& out) {
  ++counters_.packets;
  const auto inst = static_cast<dxl::Instruction>(packet.instruction);
  const auto p = packet.params;
  for (Motor& m : motors_) {
    if (packet.id == m.id || packet.id == dxl::kBroadcastId) m.last_heard_s = now_s;
  }
  switch (inst) {
    case dxl::Instruction::kPing: {
      Motor* m = find(packet.id);
      if (m == nullptr) return;
      std::array<std::uint8_t, 3> data{m->table[0], m->table[1], m->table[6]};
      if (const Fault* f = faults_.take(FaultKind::kWrongModel, m->id, now_s)) {
        data[0] = static_cast<std::uint8_t>(f->model);
        data[1] = static_cast<std::uint8_t>(f->model >> 8);
      }
      status(*m, 0, data, now_s, out);
      return;
    }
    case dxl::Instruction::kRead: {
      Motor* m = find(packet.id);
      if (m == nullptr) return;
      if (p.size() != 4) return status(*m, 5, {}, now_s, out);
      const std::uint16_t a = dxl::le16(p.data());
      const std::uint16_t n = dxl::le16(p.data() + 2);
      if (a + n > kTableSize) return status(*m, 4, {}, now_s, out);
      return status(*m, 0, std::span(m->table).subspan(a, n), now_s, out);
    }
    case dxl::Instruction::kWrite: {
      Motor* m = find(packet.id);
      if (m == nullptr) return;
      if (p.size() < 3) return status(*m, 5, {}, now_s, out);
      const std::uint8_t result = apply_write(*m, dxl::le16(p.data()), p.subspan(2), now_s);
      return status(*m, result, {}, now_s, out);
    }
    case dxl::Instruction::kReboot: {
      Motor* m = find(packet.id);
      if (m == nullptr) return;
      status(*m, 0, {}, now_s, out);
      if (params_.record_wire) {
        wire_.push_back({now_s, counters_.packets, m->id, WireKind::kReboot, 0, 0.0, 0});
      }
      m->table[addr::kHardwareErrorStatus] = 0;
      reset_ram(*m);
      m->rebooting_until_s = now_s + params_.reboot_s;
      return;
    }
    case dxl::Instruction::kSyncWrite: {
      if (p.size() < 4) return;
      const std::uint16_t a = dxl::le16(p.data());
      const std::uint16_t n = dxl::le16(p.data() + 2);
      if (n == 0 || (p.size() - 4) % (n + 1U) != 0) return;
      if (a == addr::kGoalPosition) ++counters_.goal_writes;
      if (a <= addr::kProfileVelocity && a + n > addr::kProfileAcceleration) {
        ++counters_.profile_writes;
      }
      for (std::size_t at = 4; at + n + 1 <= p.size(); at += n + 1U) {
        if (Motor* m = find(p[at])) apply_write(*m, a, p.subspan(at + 1, n), now_s);
      }
      return;
    }
    case dxl::Instruction::kSyncRead:
    case dxl::Instruction::kFastSyncRead: {
      if (p.size() < 5) return;
      const std::uint16_t a = dxl::le16(p.data());
      const std::uint16_t n = dxl::le16(p.data() + 2);
      if (a + n > kTableSize) return;
      const auto ids = p.subspan(4);
      if (inst == dxl::Instruction::kSyncRead) {
        ++counters_.sync_reads;
        for (const std::uint8_t id : ids) {
          if (Motor* m = find(id)) status(*m, 0, std::span(m->table).subspan(a, n), now_s, out);
        }
        return;
      }
      if (!params_.fast_sync_read) return;  // older firmware: a broadcast it does not know
      ++counters_.fast_sync_reads;
      std::vector<std::uint8_t> errors;
      std::vector<std::uint8_t> data;
      std::vector<std::uint8_t> present;
      bool corrupt = false;
      double delay = 0.0;
      for (const std::uint8_t id : ids) {
        Motor* m = find(id);
        if (m == nullptr || !answers(*m, now_s)) return;  // the chain breaks: no reply at all
        present.push_back(id);
        errors.push_back(error_byte(*m, 0));
        data.insert(data.end(), m->table.begin() + a, m->table.begin() + a + n);
        corrupt = corrupt || faults_.take(FaultKind::kCorruptCrc, id, now_s) != nullptr;
        if (const Fault* late = faults_.take(FaultKind::kLateReply, id, now_s)) {
          delay += late->delay_s;
        }
        delay = std::max(delay, m->table[addr::kReturnDelayTime] * 2e-6);
      }
      Reply r;
      r.bytes.resize(dxl::kMaxPacketBytes);
      r.bytes.resize(dxl::encode_fast_reply(r.bytes, present, errors, n, data));
      if (corrupt && !r.bytes.empty()) r.bytes.back() ^= 0x5A;
      r.extra_delay_s = delay;
      ++counters_.replies;
      out.push_back(std::move(r));
      return;
    }
    case dxl::Instruction::kStatus:
      return;
  }
  if (packet.id != dxl::kBroadcastId) {
    if (Motor* m = find(packet.id)) status(*m, 2, {}, now_s, out);  // instruction error
  }
}

void MotorChain::disturb(Motor& m, double now_s) noexcept {
  if (faults_.take(FaultKind::kTorqueOff, m.id, now_s) != nullptr) {
    // Torque Enable cleared by someone else (another tool on the bus, a supply dip the motor
    // rode out): no alert and no error, the motor still answers and takes goals into its RAM,
    // but its drive is off and the horn rests where it is.
    m.table[addr::kTorqueEnable] = 0;
  }
  if (faults_.take(FaultKind::kPowerCycle, m.id, now_s) != nullptr) {
    // The motor's supply dropped and came back: silent while it boots, then the RAM area at
    // its defaults (torque off, profile 0, watchdog off); the EEPROM (ID, return delay, mode)
    // and the horn's position stay. A hardware error does not survive a power cycle.
    m.table[addr::kHardwareErrorStatus] = 0;
    reset_ram(m);
    m.rebooting_until_s = now_s + params_.reboot_s;
  }
}

hw::MotorCommand MotorChain::command() const noexcept {
  hw::MotorCommand c;
  for (std::size_t j = 0; j < motors_.size() && j < static_cast<std::size_t>(kJointCount); ++j) {
    const Motor& m = motors_[j];
    const auto i = static_cast<Eigen::Index>(j);
    if (m.table[addr::kTorqueEnable] == 0) {
      c.goal_position_rad[i] = m.held_rad;  // no torque: where it rests, or a hand turns it
    } else {
      const std::uint16_t at = m.watchdog_tripped ? addr::kPresentPosition : addr::kGoalPosition;
      c.goal_position_rad[i] = plant_rad(m, i32(&m.table[at]));
    }
    c.profile_velocity_rad_s[i] = dxl::le32(&m.table[addr::kProfileVelocity]) * kRadPerSPerUnit;
    c.profile_acceleration_rad_s2[i] =
        dxl::le32(&m.table[addr::kProfileAcceleration]) * kRadPerS2PerUnit;
  }
  return c;
}

void MotorChain::update(const hw::MotorState& state, double now_s) noexcept {
  for (std::size_t j = 0; j < motors_.size() && j < static_cast<std::size_t>(kJointCount); ++j) {
    Motor& m = motors_[j];
    const auto i = static_cast<Eigen::Index>(j);
    const auto current = static_cast<std::int16_t>(
        std::clamp(std::lround(state.current_A[i] / params_.current_unit_A), -32768L, 32767L));
    m.table[addr::kPresentCurrent] = static_cast<std::uint8_t>(current);
    m.table[addr::kPresentCurrent + 1] = static_cast<std::uint8_t>(current >> 8);
    dxl::put_le32(
        &m.table[addr::kPresentVelocity],
        static_cast<std::uint32_t>(std::lround(state.velocity_rad_s[i] / kRadPerSPerUnit)));
    dxl::put_le32(&m.table[addr::kPresentPosition],
                  static_cast<std::uint32_t>(raw_ticks(m, state.position_rad[i])));
    move_by_hand(m, last_update_s_, now_s);
    disturb(m, now_s);
    const std::uint8_t watchdog = m.table[addr::kBusWatchdog];
    if (watchdog != 0 && m.table[addr::kTorqueEnable] != 0 && !m.watchdog_tripped &&
        now_s - m.last_heard_s > watchdog * 0.02) {
      m.watchdog_tripped = true;
      ++counters_.watchdog_trips;
    }
    if (const Fault* f = faults_.take(FaultKind::kHardwareError, m.id, now_s)) {
      const auto bits = static_cast<std::uint8_t>(f->bits & m.table[kShutdown]);
      if (bits != 0) {
        m.table[addr::kHardwareErrorStatus] |= bits;
        m.table[addr::kTorqueEnable] = 0;  // the X series' shutdown: torque off until a reboot
      }
    }
  }
  last_update_s_ = now_s;
}

}  // namespace teleop::hw::rigsim
