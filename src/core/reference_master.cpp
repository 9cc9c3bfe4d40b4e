#include <teleop/core/reference_master.hpp>

namespace teleop::core {

Eigen::Isometry3d ReferenceMaster::pose_at(double time_s) const noexcept {
  const double v = signal_.value(time_s);
  const ReferenceParams& p = signal_.params();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (p.motion == ReferenceMotion::kRotation) {
    pose.linear() = Eigen::AngleAxisd(v, p.base_axis).toRotationMatrix();
  } else {
    pose.translation() = v * p.base_axis;
  }
  return pose;
}

void ReferenceMaster::read(double time_s, MasterSample& sample) noexcept {
  sample.stamp_s = time_s;
  sample.pose = pose_at(time_s);
  // The same signal read as a joint displacement (master.space: joint), in its own unit.
  sample.joint_rad = signal_.value(time_s);
  sample.clutch = false;
  sample.enabled = true;  // no enable button: always enabled
  sample.buttons = 0;
  sample.valid = true;
}

}  // namespace teleop::core
