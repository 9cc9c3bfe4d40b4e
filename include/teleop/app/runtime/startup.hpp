#pragma once
// The steps of teleopd's main() around the Daemon: the process's set-up, --check-config, and the
// mapping of start-up exceptions to exit codes (the codes are daemon.hpp's).

#include <exception>
#include <ostream>
#include <string>

#include <teleop/app/config/command_line.hpp>
#include <teleop/app/config/config.hpp>
#include <teleop/app/runtime/daemon.hpp>

namespace teleop::app {

/// First thing in main(): a closed fd 0/1/2 gets /dev/null, the stop handlers are installed and
/// SIGPIPE/SIGXFSZ ignored. Returns false when stdout was closed.
[[nodiscard]] bool prepare_process();

/// --check-config: validate() (every check a run makes before its first tick), then prints the
/// merged, resolved config as YAML on out and what only a run with the hardware checks (no
/// calibration recorded) as notes on err; returns the exit code.
[[nodiscard]] int check_config(const CommandLine& cli, const LoadedConfig& loaded_config,
                               std::ostream& out, std::ostream& err);

/// The catch-all of main(): prints one line for the exception on err, returns the exit code.
[[nodiscard]] int report_fatal(const std::exception_ptr& error, std::ostream& err) noexcept;
/// The exit code report_fatal() returns for it, and its message (without printing either).
[[nodiscard]] int exit_code_of(const std::exception_ptr& error) noexcept;
[[nodiscard]] std::string what_of(const std::exception_ptr& error);

}  // namespace teleop::app
