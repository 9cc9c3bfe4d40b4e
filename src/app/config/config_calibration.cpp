#include <teleop/app/config/config_sections.hpp>

namespace teleop::app {

void visit_calibration(ConfigVisitor& v, CalibrationConfig& c) {
  v.text("recorded", c.recorded,
         {.doc = "when teleop-calibrate zero recorded this rig's transmission.offset_rad (UTC); "
                 "\"\" = never: dynamixel motors do not start"});
  integers(v, "motor_ids", c.motor_ids,
           {.doc = "the motor IDs it was recorded with, joint 1 first; a start on other IDs is "
                   "refused",
            .min = 0,
            .max = 252});
  integers(v, "zero_raw", c.zero_raw,
           {.unit = "ticks",
            .doc = "each motor's raw present position at the zero pose, as read (a record)",
            .min = -1048575,
            .max = 1048575});
  v.boolean("directions_checked", c.directions_checked,
            {.doc = "teleop-calibrate direction checked each transmission.ratio's sign by hand"});
}

}  // namespace teleop::app
