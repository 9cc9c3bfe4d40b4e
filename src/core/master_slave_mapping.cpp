#include <algorithm>
#include <utility>

#include <teleop/core/master_slave_mapping.hpp>

namespace teleop::core {

MasterSlaveMapping::MasterSlaveMapping(MappingParams params) noexcept
    : params_(std::move(params)) {}

void MasterSlaveMapping::reset(const Eigen::Isometry3d& base_T_target) noexcept {
  target_ = base_T_target;
  anchored_ = false;
}

void MasterSlaveMapping::set_scale(double scale_position, double scale_rotation) noexcept {
  params_.scale_position = scale_position;
  params_.scale_rotation = scale_rotation;
  anchored_ = false;
}

void MasterSlaveMapping::anchor(const MasterSample& master) noexcept {
  master_anchor_ = master.pose;
  slave_anchor_ = target_;
  anchored_ = true;
  anchored_session_ = master.session;
}

void MasterSlaveMapping::update(const MappingInput& input, MappingOutput& output) noexcept {
  output.flags = 0;
  if (!input.engaged || !input.master.valid) {
    anchored_ = false;  // the next engaged tick takes new anchors
    output.base_T_target = target_;
    return;
  }
  if (!input.master.enabled) {
    anchored_ = false;  // pressed again, both sides re-anchor where they are, as after a clutch
    output.flags = kMappingDisabled;
    output.base_T_target = target_;
    return;
  }
  if (input.master.clutch) {
    anchored_ = false;  // released, both sides re-anchor where they are
    output.flags = kMappingClutched;
    output.base_T_target = target_;
    return;
  }
  if (!anchored_ || input.master.session != anchored_session_) {
    anchor(input.master);  // a new sender session starts where the slave is, as after a clutch
    output.flags |= kMappingReanchored;
  }
  output.flags |= kMappingFollowing;

  const Eigen::Matrix3d& reg = params_.registration;
  const Eigen::Vector3d dp = input.master.pose.translation() - master_anchor_.translation();
  Eigen::Vector3d p = slave_anchor_.translation() + params_.scale_position * (reg * dp);
  const Eigen::AngleAxisd dr(input.master.pose.linear() * master_anchor_.linear().transpose());
  const Eigen::Matrix3d dr_scaled =
      Eigen::AngleAxisd(params_.scale_rotation * dr.angle(), dr.axis()).toRotationMatrix();
  // Built from the anchors each tick as a matrix product, so it never drifts off orthonormal.
  Eigen::Matrix3d r = reg * dr_scaled * reg.transpose() * slave_anchor_.linear();

  // The step limits shorten the move toward the mapped pose; the target catches up later.
  const Eigen::Vector3d step = p - target_.translation();
  const double step_norm = step.norm();
  if (step_norm > params_.max_translation_step_m) {
    p = target_.translation() + step * (params_.max_translation_step_m / step_norm);
    output.flags |= kMappingStepLimited;
  }
  const Eigen::Quaterniond r_last(target_.linear());
  const Eigen::Quaterniond r_new(r);
  const double angle = r_last.angularDistance(r_new);
  if (angle > params_.max_rotation_step_rad) {
    r = r_last.slerp(params_.max_rotation_step_rad / angle, r_new).normalized().toRotationMatrix();
    output.flags |= kMappingStepLimited;
  }
  const Eigen::Vector3d boxed =
      p.cwiseMax(params_.workspace_min_m).cwiseMin(params_.workspace_max_m);
  if (boxed != p) output.flags |= kMappingWorkspaceLimited;

  target_.translation() = boxed;
  target_.linear() = r;
  output.base_T_target = target_;
}

}  // namespace teleop::core
