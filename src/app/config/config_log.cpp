#include <teleop/app/config/config_sections.hpp>

namespace teleop::app {

void visit_log(ConfigVisitor& v, LogConfig& c) {
  v.text("path", c.path,
         {.doc = "telemetry CSV, one row per tick (\"\" = none; a relative path is taken from "
                 "the folder of the file that names it; --log FILE overrides)",
          .path = true});
}

}  // namespace teleop::app
