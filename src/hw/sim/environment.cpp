#include <algorithm>
#include <utility>

#include <teleop/hw/sim/environment.hpp>

namespace teleop::hw::sim {

Environment::Environment(EnvironmentParams params) noexcept : params_(std::move(params)) {
  if (params_.base_axis.norm() > 0.0) params_.base_axis.normalize();
}

void Environment::anchor(const Eigen::Vector3d& base_p_tool_rest) noexcept {
  base_p_contact_ = base_p_tool_rest + params_.contact_offset_m * params_.base_axis;
}

double Environment::penetration_m(const Eigen::Vector3d& base_p_tool) const noexcept {
  return params_.base_axis.dot(base_p_tool - base_p_contact_);
}

double Environment::stiffness_N_per_m() const noexcept {
  return params_.kind == EnvironmentKind::kFreeSpace ? 0.0 : params_.stiffness_N_per_m;
}

double Environment::affine_force_N(double penetration_m) const noexcept {
  switch (params_.kind) {
    case EnvironmentKind::kFreeSpace:
      return 0.0;
    case EnvironmentKind::kLinearEncoder:
      return params_.preload_N + params_.stiffness_N_per_m * penetration_m;
    case EnvironmentKind::kStiffPlate:
      return params_.stiffness_N_per_m * penetration_m;
  }
  return 0.0;
}

double Environment::reading_m(double penetration_m) const noexcept {
  const bool has_end =
      params_.kind == EnvironmentKind::kLinearEncoder && params_.stiffness_N_per_m > 0.0;
  if (!has_end) return penetration_m;
  return std::max(penetration_m, -params_.preload_N / params_.stiffness_N_per_m);
}

double Environment::force_magnitude_N(double penetration_m) const noexcept {
  return std::max(0.0, affine_force_N(penetration_m));
}

}  // namespace teleop::hw::sim
