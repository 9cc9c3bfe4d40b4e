#pragma once
// The start-up check that the adaptive law's gains settle on the motors as configured (or as
// teleop-servo-id identified them and the config now says): core::adaptive_stability() per joint
// the law runs on, with the simulated motors' lag (hardware.motors.sim.time_constant_s), their
// highest acceleration (hardware.plant.max_acceleration_rad_s2) and the joint's ratio. Self-
// contained so that it can move into a single cross-key validation step.

#include <teleop/app/config/config.hpp>

namespace teleop::app {

/// With compensation.mode adaptive or both, throws a ConfigError at compensation.adaptive.k
/// (exit 2, one line: the value, the loop gain and the region's bound) when the law rings.
void check_adaptive_stability(const LoadedConfig& config);

}  // namespace teleop::app
