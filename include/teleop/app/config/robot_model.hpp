#pragma once
// The robot model the config names: read once by validate() and handed to the run.

#include <teleop/app/config/config.hpp>
#include <teleop/core/kinematic_model.hpp>

namespace teleop::app {

/// The URDF named by robot.urdf; a UrdfError becomes a ConfigError located at that key, and a
/// simulated start pose (hardware.plant.initial_q_rad) outside its limits one at that key.
[[nodiscard]] core::KinematicModel load_robot_model(const LoadedConfig& config);

}  // namespace teleop::app
