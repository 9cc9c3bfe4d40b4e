// teleopd: parse → config → hardware → loop → summary. Everything else is in teleop_runtime,
// teleop_report and teleop_config. The function-try-block catches what any step throws; by then the
// Daemon's destructor has stopped the loop and put the hardware in its safe stop state (hold,
// torque off if configured).

#include <iostream>
#include <unistd.h>

#include <teleop/app/config/command_line.hpp>
#include <teleop/app/config/config.hpp>
#include <teleop/app/report/experiment_scoring.hpp>
#include <teleop/app/runtime/daemon.hpp>
#include <teleop/app/runtime/startup.hpp>
#include <teleop/app/runtime/state_machine.hpp>

namespace {

// --help, --version, --check-config: what they print is their result, so a failed stdout fails.
int checked_stdout(int code, bool stdout_open) {
  std::cout.flush();
  if ((!std::cout || !stdout_open) && code == 0) {
    std::cerr << "teleopd: stdout: write failed\n";
    return teleop::app::kExitOutput;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) try {
  namespace app = teleop::app;
  const bool stdout_open = app::prepare_process();  // before any file is opened or torque is on
  const app::CommandLine cli = app::parse_command_line(argc, argv, std::cout, std::cerr);
  if (cli.exit_now) return checked_stdout(*cli.exit_now, stdout_open);
  const app::LoadedConfig config = app::load_config(cli.config_paths, cli.overrides);
  if (cli.check_config) {
    return checked_stdout(app::check_config(cli, config, std::cout, std::cerr), stdout_open);
  }
  // The papers' scores the config asks for, plugged into the run's log and summary.
  constexpr auto kFollowing = static_cast<std::uint8_t>(app::State::kFollowing);
  app::Daemon daemon(cli, config, app::experiment_scoring(config.config, kFollowing));
  daemon.run();  // until --duration, a signal, or a fault under --fast
  return daemon.finish(stdout_open ? STDOUT_FILENO : -1);  // hold, torque off, flush → 0, 4, 5
} catch (...) {
  return teleop::app::report_fatal(std::current_exception(), std::cerr);
}
