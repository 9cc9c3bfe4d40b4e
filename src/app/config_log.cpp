#include <teleop/app/config_sections.hpp>

namespace teleop::app {

void visit_log(ConfigVisitor& v, LogConfig& c) {
  v.text("path", c.path,
         {.doc = "telemetry CSV, one row per tick (\"\" = none; relative to the working "
                 "directory; --log FILE overrides)"});
}

}  // namespace teleop::app
