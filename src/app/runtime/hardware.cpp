#include <algorithm>
#include <cmath>
#include <string>

#include <teleop/app/runtime/hardware.hpp>
#include <teleop/hw/device_factory.hpp>
#include <teleop/hw/hardware_error.hpp>
#include <teleop/hw/motor_ticks.hpp>

namespace teleop::app {

hw::DeviceSpec device_spec(const Config& config) {
  const HardwareConfig& h = config.hardware;
  hw::DeviceSpec spec;
  spec.motors_driver = h.motors.driver;
  spec.ft_driver = h.ft.driver;
  // The plant at rest at the home pose.
  spec.sim.plant =
      plant_params(h.plant, h.motors.sim.time_constant_s, h.motors.sim.max_velocity_rad_s,
                   config.transmission, config.controller.home_q_rad);
  if (h.plant.output_encoder) spec.sim.output_encoder = h.plant.encoder;
  auto& dxl = spec.dynamixel;
  dxl.port.path = h.motors.port;
  dxl.port.baud = h.motors.baud;
  for (std::size_t j = 0; j < dxl.ids.size(); ++j) {
    dxl.ids[j] = static_cast<std::uint8_t>(h.motors.ids[j]);
  }
  dxl.models.fill(static_cast<std::uint16_t>(h.motors.model_number));
  dxl.max_consecutive_errors = config.safety.max_consecutive_hw_errors;
  dxl.reply_margin_s = h.motors.reply_margin_s;
  dxl.torque_off_on_exit = config.safety.torque_off_on_stop;
  // The bus thread is real-time when the loop is.
  dxl.thread_priority = config.loop.realtime == RealtimeMode::kOff ? 0 : h.motors.bus_priority;
  // A bus that falls several loop periods behind is a timeout, not a stale state used quietly.
  dxl.max_state_age_s = std::max(0.02, 20.0 / config.loop.rate_hz);
  spec.ati.address = h.ft.address;
  spec.ati.port = static_cast<std::uint16_t>(h.ft.port);
  spec.ati.counts_per_force = h.ft.counts_per_force;
  spec.ati.counts_per_torque = h.ft.counts_per_torque;
  spec.torque_off_on_stop = config.safety.torque_off_on_stop;
  return spec;
}

std::array<bool, kJointCount> extended_position(const Config& config,
                                                const core::KinematicModel& model) {
  // Position mode covers one turn, raw 0..4095, [-π, π) about raw 2048: a motor whose goals
  // over its joint's range leave it needs extended position mode (multi-turn).
  std::array<bool, kJointCount> extended{};
  for (std::size_t j = 0; j < extended.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    const double a = config.transmission.ratio[i] * model.limits[j].lower_rad +
                     config.transmission.offset_rad[i];
    const double b = config.transmission.ratio[i] * model.limits[j].upper_rad +
                     config.transmission.offset_rad[i];
    extended[j] = std::min(a, b) < hw::ticks_to_rad(0) || std::max(a, b) > hw::ticks_to_rad(4095);
  }
  return extended;
}

hw::DeviceSpec device_spec(const Config& config, const core::KinematicModel& model) {
  hw::DeviceSpec spec = device_spec(config);
  spec.dynamixel.extended_position = extended_position(config, model);
  return spec;
}

std::unique_ptr<Hardware> make_hardware(const Config& config, const core::KinematicModel& model) {
  return make_spec_hardware(device_spec(config, model), model);
}

std::unique_ptr<Hardware> make_spec_hardware(const hw::DeviceSpec& spec,
                                             const core::KinematicModel& model) {
  try {
    return hw::make_hardware(spec, model);
  } catch (const hw::HardwareError& e) {
    // The spec's fields mirror the config's hardware section.
    throw hw::HardwareError(std::string("hardware.") + e.what());
  }
}

}  // namespace teleop::app
