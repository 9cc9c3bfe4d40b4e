// The URDF robot.urdf names, and the simulated arm's start pose checked against it.

#include <optional>
#include <sstream>

#include <teleop/app/config/robot_model.hpp>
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

}  // namespace teleop::app
