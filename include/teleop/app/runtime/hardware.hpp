#pragma once
// The app's side of the hardware: its config (hardware.*, safety, the drive, the start pose)
// turned into the hw layer's DeviceSpec. The devices, their lifecycle and the factory are hw's
// (teleop/hw/hardware.hpp, teleop/hw/device_factory.hpp); the app sees them only through the
// interfaces, never through a driver's header.

#include <array>
#include <memory>

#include <teleop/app/config/config.hpp>
#include <teleop/core/kinematic_model.hpp>
#include <teleop/hw/device_spec.hpp>
#include <teleop/hw/hardware.hpp>

namespace teleop::app {

using hw::Hardware;

/// The rig the config describes.
[[nodiscard]] hw::DeviceSpec device_spec(const Config& config);

/// Which motors need extended position mode: those whose angle over their joint's URDF range
/// leaves position mode's one turn.
[[nodiscard]] std::array<bool, kJointCount> extended_position(const Config& config,
                                                              const core::KinematicModel& model);

/// The rig for this arm: device_spec(config) with extended_position().
[[nodiscard]] hw::DeviceSpec device_spec(const Config& config, const core::KinematicModel& model);

/// make_spec_hardware(device_spec(config, model), model).
[[nodiscard]] std::unique_ptr<Hardware> make_hardware(const Config& config,
                                                      const core::KinematicModel& model);
/// hw::make_hardware(spec, model); a driver this build does not have throws hw::HardwareError
/// naming the config key (hardware.motors.driver: ..., exit 3).
[[nodiscard]] std::unique_ptr<Hardware> make_spec_hardware(const hw::DeviceSpec& spec,
                                                           const core::KinematicModel& model);

}  // namespace teleop::app
