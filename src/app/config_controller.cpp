#include <teleop/app/config_sections.hpp>

namespace teleop::app {

void visit_controller(ConfigVisitor& v, ControllerConfig& c) {
  numbers(v, "home_q_rad", c.home_q_rad,
          {.unit = "rad", .doc = "joint angles of the home pose the reference is added to"});
  v.number("max_joint_step_rad", c.max_joint_step_rad,
           {.unit = "rad",
            .doc = "largest joint change in one tick; more is a fault (step_too_large); "
                   "following moves at most 0.9 x this (and x the URDF speed)",
            .min = 0.0,
            .max = 1.0,
            .min_exclusive = true});
  v.number("profile_velocity_rad_s", c.profile_velocity_rad_s,
           {.unit = "rad/s", .doc = "motor profile velocity; 0 = the motor's highest", .min = 0.0});
  v.number("profile_acceleration_rad_s2", c.profile_acceleration_rad_s2,
           {.unit = "rad/s^2",
            .doc = "motor profile acceleration; 0 = the motor's highest",
            .min = 0.0});
  v.boolean("autostart", c.autostart,
            {.doc = "start (home, then follow) as soon as the hardware is ready; the first start "
                    "only, never after a fault (else wait for a command)"});
  v.section("homing", [&](ConfigVisitor& s) {
    s.number("max_velocity_rad_s", c.homing.max_velocity_rad_s,
             {.unit = "rad/s",
              .doc = "joint speed of the move to the home pose; also capped by the URDF's "
                     "velocity limits and by half of max_joint_step_rad a tick",
              .min = 0.0,
              .min_exclusive = true});
    s.number("max_acceleration_rad_s2", c.homing.max_acceleration_rad_s2,
             {.unit = "rad/s^2",
              .doc = "joint acceleration of the move to the home pose",
              .min = 0.0,
              .min_exclusive = true});
  });
}

}  // namespace teleop::app
