#pragma once
// The start-up check of a rig on real motors: its zero calibration recorded, for these motor
// IDs, and every joint where the motors say it is inside the URDF's limits. Run with the motors
// configured and torque off, before any gets torque: a rig refused here is exit 3 with one line
// saying what to do, never a latched joint_position_limit fault at tick 0.

#include <optional>
#include <string>

#include <teleop/app/config/config.hpp>
#include <teleop/core/kinematic_model.hpp>
#include <teleop/hw/motor_set.hpp>

namespace teleop::app {

/// Why this rig may not start with the motors at rest reading state (nullopt: it may).
/// config_file names the config in the commands the line gives.
[[nodiscard]] std::optional<std::string> calibration_refusal(const Config& config,
                                                             const core::KinematicModel& model,
                                                             const hw::MotorState& state,
                                                             const std::string& config_file);

/// The check at start: reads the motors at rest (nothing to check where they have no such
/// reading: the simulated plant) and throws hw::HardwareError with calibration_refusal's line.
void check_calibrated_start(const Config& config, const core::KinematicModel& model,
                            hw::MotorSet& motors, const std::string& config_file);

}  // namespace teleop::app
