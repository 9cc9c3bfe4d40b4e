#pragma once
// validate(): every check teleopd makes on its configuration before the first tick, in one
// place, called by both `teleopd --check-config` and the run (Daemon) — so that what
// --check-config passes, a run does not refuse for a configuration reason. It covers the keys
// against each other, against the command line (--fast, --log, --summary-json) and against the
// files they name (the URDF, the Cyclone DDS XML, the replay CSV). What it cannot know without
// opening a device or a socket (a port taken, a motor that does not answer, SCHED_FIFO refused)
// is found when the run opens it. Each check throws ConfigError naming the key that is wrong.

#include <teleop/app/config/command_line.hpp>
#include <teleop/app/config/config.hpp>
#include <teleop/core/kinematic_model.hpp>

namespace teleop::app {

/// config with what the command line changes in it: --log FILE replaces log.path (and errors
/// about it name --log). Both --check-config and the run validate this.
[[nodiscard]] LoadedConfig with_command_line(const CommandLine& cli, LoadedConfig config);

/// All the checks below, in the order a run meets them; returns the robot model (the URDF is
/// read once).
[[nodiscard]] core::KinematicModel validate(const CommandLine& cli, const LoadedConfig& config);

/// The parts of validate(), for tests and for tools that need only one.
/// Checks between the command line and the config (--fast needs simulated hardware and a
/// master on simulated time) and the motors' IDs.
void check_run_options(const CommandLine& cli, const LoadedConfig& config);
/// Checks across keys the per-key reading cannot see (compensation, master, mapping).
void check_pipeline(const LoadedConfig& config);
/// The controller's own parameter check (core::check_controller_params), reported under the
/// config key of the parameter that is wrong.
void check_controller(const LoadedConfig& config);
/// The files and addresses the master input and the DDS node will open: the replay CSV read
/// and parsed, the UDP address, the Cyclone DDS XML readable.
void check_inputs(const LoadedConfig& config);

}  // namespace teleop::app
