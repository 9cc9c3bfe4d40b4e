#include <cstdio>
#include <sstream>

#include <teleop/app/config/calibration_check.hpp>
#include <teleop/core/transmission.hpp>
#include <teleop/hw/hardware_error.hpp>
#include <teleop/hw/motor_ticks.hpp>

namespace teleop::app {

namespace {

std::string ids_text(const std::array<int, kJointCount>& ids) {
  std::string out = "[";
  for (std::size_t j = 0; j < ids.size(); ++j) out += (j ? ", " : "") + std::to_string(ids[j]);
  return out + "]";
}

std::string fixed(double v) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.3f", v);
  return buf.data();
}

}  // namespace

std::optional<std::string> calibration_refusal(const Config& config,
                                               const core::KinematicModel& model,
                                               const hw::MotorState& state,
                                               const std::string& config_file) {
  const CalibrationConfig& cal = config.calibration;
  const auto& ids = config.hardware.motors.ids;
  const std::string zero = "`teleop-calibrate zero --config " + config_file + "`";
  if (cal.recorded.empty()) {
    return "hardware.motors: no zero calibration recorded for this rig (calibration.recorded is "
           "empty; joint 1 reads raw " +
           std::to_string(hw::nearest_tick(state.position_rad[0])) +
           "): hold the arm at its zero pose, run " + zero +
           " and start with the file it writes as a second --config (docs/bench-bringup.md)";
  }
  if (cal.motor_ids != ids) {
    return "hardware.motors.ids: " + ids_text(ids) + ", but the calibration recorded " +
           cal.recorded + " was for motor IDs " + ids_text(cal.motor_ids) +
           ": calibrate this chain with " + zero;
  }
  const core::Transmission transmission(config.transmission);
  const JointVector q = transmission.joint_from_motor(state.position_rad);
  for (std::size_t j = 0; j < model.limits.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    const core::JointLimits& lim = model.limits[j];
    if (q[i] >= lim.lower_rad && q[i] <= lim.upper_rad) continue;
    std::ostringstream line;
    line << "hardware.motors: joint " << j + 1 << " (ID " << ids[j] << ") reads raw "
         << hw::nearest_tick(state.position_rad[i]) << " = " << fixed(q[i])
         << " rad, outside the URDF's limits " << fixed(lim.lower_rad) << " to "
         << fixed(lim.upper_rad) << " rad: move it into range by hand (`teleop-calibrate watch "
         << "--config " << config_file
         << "`), or if it is in range its calibration is wrong: " << zero;
    return line.str();
  }
  return std::nullopt;
}

void check_calibrated_start(const Config& config, const core::KinematicModel& model,
                            hw::MotorSet& motors, const std::string& config_file) {
  hw::MotorState state;
  const hw::HwResult r = motors.read_at_rest(state);
  if (r == hw::HwResult::kNotActive) return;  // simulated: its start pose is checked with the URDF
  if (r != hw::HwResult::kOk) {
    throw hw::HardwareError(std::string("hardware.motors: reading the present positions at rest "
                                        "failed: ") +
                            hw::to_string(r));
  }
  if (auto refusal = calibration_refusal(config, model, state, config_file)) {
    throw hw::HardwareError(*refusal);
  }
}

}  // namespace teleop::app
