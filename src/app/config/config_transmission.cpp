#include <teleop/app/config/config_sections.hpp>

namespace teleop::app {

void visit_transmission(ConfigVisitor& v, core::TransmissionParams& c) {
  numbers(v, "ratio", c.ratio,
          {.unit = "rad/rad",
           .doc = "motor angle per joint angle, joint 1 first; the sign is the mounting direction",
           .nonzero = true});
  numbers(v, "offset_rad", c.offset_rad,
          {.unit = "rad", .doc = "motor angle at joint zero, joint 1 first"});
}

}  // namespace teleop::app
