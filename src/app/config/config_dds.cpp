#include <teleop/app/config/config_dds.hpp>

namespace teleop::app {

void visit_dds(ConfigVisitor& v, DdsConfig& c) {
  v.boolean("enabled", c.enabled,
            {.doc = "run the DDS node: telemetry, rt/diagnostics and operator commands "
                    "(teleopctl); master.source: dds runs it in any case"});
  integer(v, "domain", c.domain,
          {.doc = "DDS domain id, as ROS_DOMAIN_ID (teleopctl --domain)", .min = 0, .max = 232});
  v.text("config_file", c.config_file,
         {.doc = "Cyclone DDS XML configuration (\"\" = the shipped cyclonedds-loopback.xml, "
                 "loopback only); a relative path is taken from the folder of the file that names "
                 "it (Cyclone's own default, which multicasts, is never used)",
          .path = true,
          .absent = "the shipped cyclonedds-loopback.xml (share/teleop/config; loopback only)"});
  v.number("telemetry_rate_hz", c.telemetry_rate_hz,
           {.unit = "Hz",
            .doc = "telemetry samples published per second (decimated from the loop's rate; "
                   "the log keeps every tick)",
            .min = 0.0,
            .min_exclusive = true});
}

}  // namespace teleop::app
