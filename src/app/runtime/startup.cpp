// The robot model, --check-config, and the mapping of start-up exceptions to exit codes.

#include <optional>
#include <sstream>

#include <teleop/app/runtime/daemon.hpp>
#include <teleop/app/config/validate.hpp>
#include <teleop/hw/hardware_error.hpp>
#include <teleop/model/urdf_loader.hpp>

namespace teleop::app {

namespace {

/// The simulated arm cannot start where its URDF says a joint cannot be.
void check_initial_pose(const LoadedConfig& config, const core::KinematicModel& model) {
  const std::optional<JointVector>& q = config.config.hardware.plant.initial_q_rad;
  if (!q) return;
  for (std::size_t j = 0; j < model.limits.size(); ++j) {
    const double v = (*q)[static_cast<Eigen::Index>(j)];
    const core::JointLimits& lim = model.limits[j];
    if (v >= lim.lower_rad && v <= lim.upper_rad) continue;
    std::ostringstream reason;
    reason << "joint " << j + 1 << " at " << v << " rad is outside the URDF's limits "
           << lim.lower_rad << " to " << lim.upper_rad << " rad";
    std::ostringstream got;
    got << v;
    throw config.origins.error("hardware.plant.initial_q_rad", reason.str(), got.str());
  }
}

}  // namespace

core::KinematicModel load_robot_model(const LoadedConfig& config) {
  const std::string& path = config.config.robot.urdf;
  core::KinematicModel model;
  try {
    model = model::load_urdf(path);
  } catch (const std::exception& e) {  // UrdfError, or urdfdom's own complaint
    throw config.origins.error("robot.urdf", e.what(), path);
  }
  check_initial_pose(config, model);
  return model;
}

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
