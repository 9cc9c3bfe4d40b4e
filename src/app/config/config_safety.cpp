#include <teleop/app/config/config_sections.hpp>

namespace teleop::app {

void visit_safety(ConfigVisitor& v, SafetyConfig& c) {
  v.boolean("torque_off_on_stop", c.torque_off_on_stop,
            {.doc = "turn the motors' torque off when the daemon stops (else they hold)"});
  integer(v, "max_consecutive_hw_errors", c.max_consecutive_hw_errors,
          {.doc = "failed hardware reads or writes in a row that latch a fault",
           .min = 1,
           .max = 1000000});
  core::SafetyParams& l = c.limits;
  v.number(
      "force_limit_N", l.force_limit_N,
      {.unit = "N",
       .doc = "|F| at tool0 that is a fault (force_limit) when held; while running only lowered",
       .min = 0.0,
       .min_exclusive = true,
       .live = true});
  integer(v, "force_limit_ticks", l.force_limit_ticks,
          {.doc = "ticks in a row above force_limit_N", .min = 1, .max = 100000});
  v.number("master_timeout_s", l.master_timeout_s,
           {.unit = "s",
            .doc = "watchdog: a master sample older than this holds",
            .min = 0.0,
            .min_exclusive = true});
  v.number("joint_limit_margin_rad", l.joint_limit_margin_rad,
           {.unit = "rad", .doc = "margin inside the URDF's joint limits", .min = 0.0});
  v.number("velocity_limit_scale", l.velocity_limit_scale,
           {.doc = "fraction of the URDF's joint velocity limit allowed",
            .min = 0.0,
            .max = 10.0,
            .min_exclusive = true});
  v.section("oscillation", [&](ConfigVisitor& s) {
    s.boolean(
        "enabled", l.oscillation_enabled,
        {.doc = "fault (oscillation) on a fast oscillation of X_f or F that does not die out"});
    integer(
        s, "half_cycles", l.displacement_oscillation.half_cycles,
        {.doc = "counted half cycles in a row that make an oscillation", .min = 2, .max = 1000});
    s.number("max_half_period_s", l.displacement_oscillation.max_half_period_s,
             {.unit = "s",
              .doc = "longest half cycle counted (slower motion never counts)",
              .min = 0.0,
              .min_exclusive = true});
    s.number("growth_ratio", l.displacement_oscillation.growth_ratio,
             {.doc = "a half cycle counts if at least this times the one before", .min = 0.0});
    s.number("min_swing_m", l.displacement_oscillation.min_swing,
             {.unit = "m", .doc = "smallest X_f swing counted", .min = 0.0, .min_exclusive = true});
    s.number(
        "min_swing_N", l.force_oscillation.min_swing,
        {.unit = "N", .doc = "smallest force swing counted", .min = 0.0, .min_exclusive = true});
  });
  // One shape of oscillation for both signals; only the swing's unit differs.
  l.force_oscillation.half_cycles = l.displacement_oscillation.half_cycles;
  l.force_oscillation.max_half_period_s = l.displacement_oscillation.max_half_period_s;
  l.force_oscillation.growth_ratio = l.displacement_oscillation.growth_ratio;
}

}  // namespace teleop::app
