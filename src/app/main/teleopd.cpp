// teleopd: parse → config → hardware → loop → summary. Everything else is in teleop_app.
// The function-try-block catches what any step throws; by then the Daemon's destructor has
// stopped the loop and put the hardware in its safe stop state (hold, torque off if configured).

#include <iostream>

#include <teleop/app/command_line.hpp>
#include <teleop/app/config.hpp>
#include <teleop/app/daemon.hpp>

int main(int argc, char** argv) try {
  namespace app = teleop::app;
  const app::CommandLine cli = app::parse_command_line(argc, argv, std::cout, std::cerr);
  if (cli.exit_now) return *cli.exit_now;
  const app::LoadedConfig config = app::load_config(cli.config_path, cli.overrides);
  if (cli.check_config) return app::check_config(cli, config, std::cout, std::cerr);
  app::Daemon daemon(cli, config);  // URDF, controller, hardware started, log opened
  daemon.run();                     // until --duration, a signal, or a fault under --fast
  return daemon.finish(std::cout);  // hold, torque off, flush, summary → 0 or 4
} catch (...) {
  return teleop::app::report_fatal(std::current_exception(), std::cerr);
}
