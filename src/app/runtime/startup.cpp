// --check-config, and the mapping of start-up exceptions to exit codes.

#include <teleop/app/config/validate.hpp>
#include <teleop/app/runtime/startup.hpp>
#include <teleop/hw/hardware_error.hpp>

namespace teleop::app {

int check_config(const CommandLine& cli, const LoadedConfig& loaded_config, std::ostream& out,
                 std::ostream& err) {
  const LoadedConfig config = with_command_line(cli, loaded_config);
  (void)validate(cli, config);
  const HardwareConfig& hw = config.config.hardware;
  if (hw.motors.driver == MotorDriver::kDynamixel && config.config.calibration.recorded.empty()) {
    err << "note: calibration.recorded: no zero calibration recorded; a run on these motors "
           "exits 3 until teleop-calibrate zero has written one (docs/bench-bringup.md)\n";
  }
  std::string files;
  for (const std::string& f : config.files) files += (files.empty() ? "" : ", ") + f;
  out << "# " << files << ": valid (URDF " << config.config.robot.urdf << " checked)\n"
      << to_yaml(config.config);
  return kExitOk;
}

int report_fatal(const std::exception_ptr& error, std::ostream& err) noexcept {
  try {
    try {
      std::rethrow_exception(error);
    } catch (const ConfigError& e) {
      err << e.what() << '\n';
      return kExitUsage;
    } catch (const hw::HardwareError& e) {
      err << e.what() << '\n';
      return kExitHardware;
    } catch (const std::exception& e) {
      err << "teleopd: internal error: " << e.what() << '\n';
      return kExitInternal;
    } catch (...) {
      err << "teleopd: internal error: unknown exception\n";
      return kExitInternal;
    }
  } catch (...) {
    return kExitInternal;  // the stream itself failed
  }
}

}  // namespace teleop::app
