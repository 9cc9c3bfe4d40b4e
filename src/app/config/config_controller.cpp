#include <teleop/app/config/config_sections.hpp>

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
    s.number("max_distance_rad", c.homing.max_distance_rad,
             {.unit = "rad",
              .doc = "a joint farther than this from home_q_rad refuses start and home (the "
                     "arm holds; jog it closer)",
              .min = 0.0,
              .min_exclusive = true});
  });
  v.section("jog", [&](ConfigVisitor& s) {
    s.number("max_step_rad", c.jog.max_step_rad,
             {.unit = "rad",
              .doc = "largest step of one jog (teleopctl jog JOINT STEP), at the homing speed",
              .min = 0.0,
              .max = 1.0,
              .min_exclusive = true});
  });
  v.section("reduced_speed", [&](ConfigVisitor& s) {
    choice(s, "at_start", c.reduced_speed.at_start, kReducedSpeedStartNames,
           {.doc = "the reduced-speed mode at start: auto = on with driver dynamixel, off with "
                   "sim; lifted by teleopctl reduced-speed off"});
    s.number("max_tool_speed_m_s", c.reduced_speed.max_tool_speed_m_s,
             {.unit = "m/s",
              .doc = "in the mode: tool0's largest speed on every moving goal",
              .min = 0.0,
              .max = 0.25,
              .min_exclusive = true});
    s.number("max_joint_speed_rad_s", c.reduced_speed.max_joint_speed_rad_s,
             {.unit = "rad/s",
              .doc = "in the mode: every joint's largest speed, goals and motor profile",
              .min = 0.0,
              .min_exclusive = true});
  });
}

}  // namespace teleop::app
