#include <teleop/app/config/config_sections.hpp>

namespace teleop::app {

void visit_robot(ConfigVisitor& v, RobotConfig& c) {
  v.text("urdf", c.urdf,
         {.doc = "robot description; a relative path is taken from the config file's folder",
          .required = true,
          .path = true});
  v.section("ik_selection", [&](ConfigVisitor& s) {
    s.number("joint_distance", c.ik_weights.joint_distance,
             {.doc = "weight of mu_i, the normalised joint distance of a candidate", .min = 0.0});
    s.number("pose_error", c.ik_weights.pose_error,
             {.doc = "weight of nu_i, the normalised pose error of a candidate", .min = 0.0});
  });
}

}  // namespace teleop::app
