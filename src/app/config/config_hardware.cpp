#include <teleop/app/config/config_sections.hpp>

namespace teleop::app {

namespace {

void visit_sim_motors(ConfigVisitor& v, SimMotorsConfig& c) {
  v.number(
      "time_constant_s", c.time_constant_s,
      {.unit = "s", .doc = "first-order lag of each simulated motor", .min = 0.0, .max = 10.0});
  v.number("max_velocity_rad_s", c.max_velocity_rad_s,
           {.unit = "rad/s",
            .doc = "highest simulated motor speed (used when the profile velocity is 0)",
            .min = 0.0,
            .min_exclusive = true});
}

void visit_dynamixel(ConfigVisitor& v, MotorsConfig& c) {
  v.text("port", c.port, {.doc = "dynamixel: serial device of the U2D2 adapter"});
  integer(v, "baud", c.baud,
          {.unit = "bit/s", .doc = "dynamixel: bus speed", .min = 9600, .max = 10500000});
  integers(v, "ids", c.ids, {.doc = "dynamixel: motor IDs, joint 1 first", .min = 0, .max = 252});
  integer(v, "model_number", c.model_number,
          {.doc = "dynamixel: model every motor must answer with (1020 XM430-W350)",
           .min = 0,
           .max = 65535});
  v.number("reply_margin_s", c.reply_margin_s,
           {.unit = "s",
            .doc = "dynamixel: slack on each reply's timeout beyond its wire time and the USB "
                   "latency timer",
            .min = 0.0,
            .max = 1.0});
  integer(v, "bus_priority", c.bus_priority,
          {.doc = "dynamixel: SCHED_FIFO priority of the bus thread, when allowed",
           .min = 1,
           .max = 99});
}

void visit_ati(ConfigVisitor& v, FtConfig& c) {
  v.text("address", c.address, {.doc = "ati: IPv4 address of the Net F/T box"});
  integer(v, "port", c.port,
          {.doc = "ati: RDT UDP port of the Net F/T box", .min = 1, .max = 65535});
  v.number("counts_per_force", c.counts_per_force,
           {.unit = "counts/N",
            .doc = "ati: force scale (the box's Counts per Force)",
            .min = 0.0,
            .min_exclusive = true});
  v.number("counts_per_torque", c.counts_per_torque,
           {.unit = "counts/(N·m)",
            .doc = "ati: torque scale (the box's Counts per Torque)",
            .min = 0.0,
            .min_exclusive = true});
}

}  // namespace

void visit_hardware(ConfigVisitor& v, HardwareConfig& c) {
  v.section("motors", [&](ConfigVisitor& m) {
    choice(m, "driver", c.motors.driver, kMotorDriverNames,
           {.doc = "sim (simulated motors) or dynamixel (the real bus)", .required = true});
    visit_dynamixel(m, c.motors);
    m.section("sim", [&](ConfigVisitor& s) { visit_sim_motors(s, c.motors.sim); });
  });
  v.section("ft", [&](ConfigVisitor& f) {
    choice(
        f, "driver", c.ft.driver, kFtDriverNames,
        {.doc = "sim (the plant's mini45; zero without simulated motors) or ati (Net F/T over UDP)",
         .required = true});
    visit_ati(f, c.ft);
  });
  v.section("plant", [&](ConfigVisitor& s) { visit_plant(s, c.plant); });
}

}  // namespace teleop::app
