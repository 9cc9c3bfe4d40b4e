#pragma once
// What the daemon's per-tick body is built from (TeleopTick, runtime/teleop_tick.hpp): a plain
// struct in the config layer, filled by tick_options() (domain_params.hpp). Its defaults are the
// schema's (controller.autostart, safety.max_consecutive_hw_errors, master.require_enable take
// theirs from here), so the tick's header does not include the schema.

namespace teleop::app {

struct TickOptions {
  double period_s{0.001};     ///< tick period, the step of the simulated devices [s]
  bool autostart{true};       ///< the first start without a command (never after a fault)
  bool stop_on_fault{false};  ///< end the run when a fault latches (--fast)
  /// failed reads/writes in a row that latch a fault
  int max_consecutive_hw_errors{10};
  /// The master's enable button counts (master.require_enable); otherwise it is not looked at.
  bool require_master_enable{false};
};

}  // namespace teleop::app
