#include <algorithm>
#include <cmath>

#include <teleop/core/master_sample_check.hpp>

namespace teleop::core {
namespace {

bool all_finite(const RawMasterSample& raw, double receive_s) noexcept {
  bool finite = std::isfinite(raw.stamp_s) && std::isfinite(receive_s);
  for (const double x : raw.position_m) finite = finite && std::isfinite(x);
  for (const double x : raw.quaternion_xyzw) finite = finite && std::isfinite(x);
  return finite;
}

Eigen::Quaterniond quaternion(const RawMasterSample& raw) noexcept {
  const auto& q = raw.quaternion_xyzw;
  return {q[3], q[0], q[1], q[2]};  // Eigen's constructor takes w first
}

Eigen::Vector3d position(const RawMasterSample& raw) noexcept {
  return {raw.position_m[0], raw.position_m[1], raw.position_m[2]};
}

// The angle of the rotation between two unit quaternions, in [0, π] (q and −q are one rotation).
double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) noexcept {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

}  // namespace

const char* name_of(MasterReject reason) noexcept {
  switch (reason) {
    case MasterReject::kNone:
      return "none";
    case MasterReject::kNonFinite:
      return "non_finite";
    case MasterReject::kNonUnitQuaternion:
      return "non_unit_quaternion";
    case MasterReject::kStale:
      return "stale";
    case MasterReject::kFuture:
      return "future";
    case MasterReject::kOutOfOrder:
      return "out_of_order";
    case MasterReject::kJump:
      return "jump";
  }
  return "unknown";
}

MasterCheckParams master_check_params(const MappingParams& mapping, double tick_s,
                                      double max_age_s) noexcept {
  MasterCheckParams p;
  p.max_age_s = max_age_s;
  p.tick_s = tick_s;
  p.scale_position = mapping.scale_position;
  p.scale_rotation = mapping.scale_rotation;
  p.max_translation_step_m = mapping.max_translation_step_m;
  p.max_rotation_step_rad = mapping.max_rotation_step_rad;
  return p;
}

std::uint64_t MasterCheckCounts::rejected_total() const noexcept {
  std::uint64_t total = 0;
  for (const std::uint64_t n : rejected) total += n;
  return total;
}

MasterSampleCheck::MasterSampleCheck(const MasterCheckParams& params) noexcept : params_(params) {}

MasterReject MasterSampleCheck::classify(const RawMasterSample& raw,
                                         double receive_s) const noexcept {
  if (!all_finite(raw, receive_s)) return MasterReject::kNonFinite;
  if (!(std::abs(quaternion(raw).norm() - 1.0) <= params_.unit_quaternion_tolerance)) {
    return MasterReject::kNonUnitQuaternion;
  }
  const double age_s = receive_s - raw.stamp_s;
  if (age_s > params_.max_age_s) return MasterReject::kStale;
  if (-age_s > params_.max_age_s) return MasterReject::kFuture;
  if (!has_last_) return MasterReject::kNone;
  const double dt_s = raw.stamp_s - last_stamp_s_;
  if (!(dt_s > 0.0)) return MasterReject::kOutOfOrder;
  // The step limits are per tick; a sample may use as many ticks as passed since the last one.
  const double ticks = std::max(dt_s, params_.tick_s) / params_.tick_s;
  const double translation_m = params_.scale_position * (position(raw) - last_position_m_).norm();
  const double rotation_rad =
      params_.scale_rotation * angle_between(last_orientation_, quaternion(raw).normalized());
  if (translation_m > params_.max_translation_step_m * ticks ||
      rotation_rad > params_.max_rotation_step_rad * ticks) {
    return MasterReject::kJump;
  }
  return MasterReject::kNone;
}

MasterReject MasterSampleCheck::update(const RawMasterSample& raw, double receive_s,
                                       MasterSample& out) noexcept {
  const MasterReject reason = classify(raw, receive_s);
  if (reason != MasterReject::kNone) {
    ++counts_.rejected[static_cast<std::size_t>(reason)];
    return reason;
  }
  ++counts_.accepted;
  has_last_ = true;
  last_stamp_s_ = raw.stamp_s;
  last_position_m_ = position(raw);
  last_orientation_ = quaternion(raw).normalized();
  out.stamp_s = raw.stamp_s;
  out.pose.setIdentity();
  out.pose.translation() = last_position_m_;
  out.pose.linear() = last_orientation_.toRotationMatrix();
  out.clutch = raw.clutch;
  out.buttons = raw.buttons;
  out.enabled = (raw.buttons & kMasterButtonEnable) != 0;
  out.valid = true;
  return reason;
}

}  // namespace teleop::core
