#include <teleop/app/config/config_sections.hpp>

namespace teleop::app {

void visit_loop(ConfigVisitor& v, LoopConfig& c) {
  // 10 kHz is well past what six motors on one bus can follow; the loop is tested up to 4 kHz.
  v.number("rate_hz", c.rate_hz, {.unit = "Hz", .doc = "tick rate", .min = 1.0, .max = 10000.0});
  choice(v, "realtime", c.realtime, kRealtimeModeNames,
         {.doc = "SCHED_FIFO + pinning + mlockall: off, try (warn on failure), require (exit 2)"});
  integer(v, "priority", c.priority,
          {.doc = "SCHED_FIFO priority of the loop thread (try/require)", .min = 1, .max = 99});
  integer(v, "cpu", c.cpu,
          {.doc = "CPU the loop thread is pinned to (try/require); -1 = no pinning",
           .min = -1,
           .max = 1023});
  v.number("duration_s", c.duration_s,
           {.unit = "s",
            .doc = "run length; 0 = until SIGINT/SIGTERM (--duration overrides)",
            .min = 0.0});
}

}  // namespace teleop::app
