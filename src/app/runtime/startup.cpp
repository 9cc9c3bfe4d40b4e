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

int exit_code_of(const std::exception_ptr& error) noexcept {
  try {
    std::rethrow_exception(error);
  } catch (const ConfigError&) {
    return kExitUsage;
  } catch (const hw::HardwareError&) {
    return kExitHardware;
  } catch (...) {
    return kExitInternal;
  }
}

std::string what_of(const std::exception_ptr& error) {
  const int code = exit_code_of(error);
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return code == kExitInternal ? std::string("teleopd: internal error: ") + e.what() : e.what();
  } catch (...) {
    return "teleopd: internal error: unknown exception";
  }
}

int report_fatal(const std::exception_ptr& error, std::ostream& err) noexcept {
  try {
    err << what_of(error) << '\n';
  } catch (...) {  // the stream itself failed
  }
  return exit_code_of(error);
}

}  // namespace teleop::app
