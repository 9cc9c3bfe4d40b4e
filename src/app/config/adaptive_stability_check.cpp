#include <cstdio>
#include <string>

#include <teleop/app/config/adaptive_stability_check.hpp>
#include <teleop/core/adaptive_stability.hpp>
#include <teleop/core/controller.hpp>

namespace teleop::app {

void check_adaptive_stability(const LoadedConfig& config) {
  const Config& c = config.config;
  if (!core::runs_adaptive(c.compensation.mode)) return;
  const core::AdaptiveBacklashParams& law = c.compensation.adaptive;
  for (std::size_t j = 0; j < kJointCount; ++j) {
    if (!c.compensation.adaptive_joints[j]) continue;
    const core::AdaptiveStabilityVerdict v = core::adaptive_stability(
        {.k = law.k,
         .disturbance_max_rad = law.disturbance_max_rad,
         .switching_width_rad = law.switching_width_rad,
         .motor_time_constant_s = c.hardware.motors.sim.time_constant_s,
         .motor_max_acceleration_rad_s2 = c.hardware.plant.max_acceleration_rad_s2,
         .ratio = c.transmission.ratio[static_cast<Eigen::Index>(j)]});
    if (v.settles) continue;
    char reason[320];
    std::snprintf(
        reason, sizeof reason,
        "rings on joint %zu's motors (lag %g s, %g rad/s^2, ratio %g): k + Dmax/eps = "
        "%.3g is over the stability region's bound %.3g, so k <= %.3g "
        "(docs/servo-identification.md)",
        j + 1, c.hardware.motors.sim.time_constant_s, c.hardware.plant.max_acceleration_rad_s2,
        c.transmission.ratio[static_cast<Eigen::Index>(j)], v.loop_gain, v.gain_bound, v.k_bound);
    char got[32];
    std::snprintf(got, sizeof got, "%g", law.k);
    throw config.origins.error("compensation.adaptive.k", reason, got);
  }
}

}  // namespace teleop::app
