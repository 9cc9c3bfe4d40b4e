// The follow mode: Fig. 3's Cartesian half (X_m → X_s → X_c, F → X_f, X_a → IK) or a
// joint-space drive, then the adaptive law per joint.

#include <algorithm>
#include <cmath>

#include <teleop/core/controller.hpp>

namespace teleop::core {
ControllerStatus Controller::follow_step(const ControllerInput& input, ControllerOutput& output,
                                         JointVector& q) noexcept {
  // A stale master disengages the mapping, so a fresh sample re-anchors instead of jumping.
  const bool stale = safety_.master_stale(input.time_s, input.master.stamp_s, input.master.valid);
  if (params_.master_space == MasterSpace::kJoint) {
    if (stale) return Progress::kMasterStale;
    if (!input.master.enabled || input.master.clutch) {
      // Disabled or clutched, the driven joint holds its reference (the law still tracks it);
      // engaged again, the drive re-anchors there, as the mapping does: no jump.
      joint_engaged_ = false;
      output.mapping_flags = input.master.enabled ? kMappingClutched : kMappingDisabled;
      q = q_reference_;
      output.base_T_tool_target = ik_.kinematics().base_T_tool(q);
      output.base_T_tool_actuated = output.base_T_tool_target;
      adapt(input, output, q);
      return Progress::kOk;
    }
    if (!joint_engaged_ || input.master.session != joint_session_) {
      const int j = params_.master_joint;
      joint_session_ = input.master.session;  // a new sender session re-anchors, as a clutch
      joint_offset_rad_ = q_reference_[j] - q_anchor_[j] - input.master.joint_rad;
      joint_engaged_ = true;
      output.mapping_flags = kMappingReanchored;
    }
    joint_space_target(input, output, q);
    const ControllerStatus status = limited(q, output);
    if (status == Progress::kOk) adapt(input, output, q);
    return status;
  }
  MappingOutput mapped;
  mapping_.update({input.master, !stale}, mapped);
  output.base_T_tool_target = mapped.base_T_target;
  output.base_T_tool_actuated = mapped.base_T_target;
  output.mapping_flags = mapped.flags;
  output.reference_m =
      params_.tracking_axis.dot(mapped.base_T_target.translation() - contact_zero_);
  if (stale) return Progress::kMasterStale;
  return actuate(input, output, q);
}

ControllerStatus Controller::actuate(const ControllerInput& input, ControllerOutput& output,
                                     JointVector& q) noexcept {
  const Eigen::Isometry3d& x_s = output.base_T_tool_target;
  StaticCompensationOutput comp;
  compensator_.update(x_s.translation() - contact_zero_, comp);
  output.compensation_m =
      runs_static(params_.compensation_mode) ? comp.base_offset_m : Eigen::Vector3d::Zero();
  output.compensation_case = comp.coefficient;

  // F at tool0 in base_link's axes: the impedance's axes are the workspace's.
  const Eigen::Matrix3d& base_R_tool = actuated_last_.linear();
  Vector6d base_w;
  base_w << base_R_tool * output.tool_W.force_N, base_R_tool * output.tool_W.torque_Nm;
  ImpedanceOutput imp;
  if (params_.impedance_enabled) impedance_.update(base_w, imp);
  output.impedance = imp.displacement;
  // Parameters that cannot be discretised are refused where they are set; a non-finite X_f that
  // still comes is its own fault (holding the last goal), not an IK failure of a NaN target.
  if (!imp.displacement.allFinite()) return Fault::kInvalidImpedance;

  // Eq. 10: X_a = X_s + X_c + X_f (the rotational X_f turns the target about tool0).
  Eigen::Isometry3d x_a = x_s;
  x_a.translation() += output.compensation_m + imp.displacement.head<3>();
  const Eigen::Vector3d rot = imp.displacement.tail<3>();
  if (!rot.isZero(0.0)) {
    x_a.linear() =
        Eigen::AngleAxisd(rot.norm(), rot.normalized()).toRotationMatrix() * x_a.linear();
  }
  // The reduced speed walks X_a toward its target at the caps, in the workspace: the IK then
  // solves near the last reference, and a master faster than the caps is followed late, not as
  // a joint-space catch-up that would look like a branch change (step_too_large).
  if (cap_pose(actuated_last_, x_a)) output.reduced_speed |= kReducedSpeedLimited;
  output.base_T_tool_actuated = x_a;
  actuated_last_ = x_a;

  // The force limit acts on the unfiltered force (a norm: the frame does not matter), so that no
  // cutoff or deadband can hide a contact; the oscillation detectors watch the force X_f follows.
  const std::optional<Fault> fault =
      safety_.check_wrench(output.unfiltered_force_N, base_w.head<3>(), imp.displacement.head<3>());
  if (fault) return *fault;

  // Seed with the last reference, not the measurement (the measured joints lag by the cable's
  // play, and seeding with them would let backlash pick the IK branch) nor the adaptive law's
  // command (which carries its correction for that play).
  output.ik_status = ik_.solve(x_a, q_reference_, q);
  if (output.ik_status != IkStatus::kOk) return Fault::kIkFailed;
  const ControllerStatus status = limited(q, output);
  if (status == Progress::kOk) adapt(input, output, q);
  return status;
}

void Controller::joint_space_target(const ControllerInput& input, ControllerOutput& output,
                                    JointVector& q) const noexcept {
  q = q_anchor_;
  q[params_.master_joint] += input.master.joint_rad + joint_offset_rad_;
  // The target pose is where the reference joints put the tool (for the log; nothing acts on it).
  output.base_T_tool_target = ik_.kinematics().base_T_tool(q);
  output.base_T_tool_actuated = output.base_T_tool_target;
}

namespace {

// A target further than this from the last reference, at the follow path's joint speed, is not a
// master that jumped or a loop that stalled: it is the IK's selection changing branch (the
// nearest solution left the joint limits) or a singularity. Walking the arm there in joint space
// would sweep the tool through the workspace, so it is a step fault, as an unlimited step was.
constexpr double kMaxCatchUpS = 0.1;

}  // namespace

// A target the joints cannot reach in one tick is approached at the guards' speed: the whole step
// from the last reference is scaled, not each joint clipped, so the joints stay on the segment
// toward the IK's solution. Seeded from a point on that segment, the selection (nearest in the
// joint metric) keeps the same branch. A non-finite target is left alone, for the guards.
Controller::StepLimit Controller::limit_step(JointVector& q) const noexcept {
  const JointVector step = q - q_reference_;
  double ticks = 0.0;  // at the follow path's speed, the ticks to the target
  for (int j = 0; j < kJointCount; ++j) {
    ticks = std::max(ticks, std::abs(step[j]) / follow_max_step_[j]);
  }
  if (!(ticks > 1.0)) return StepLimit::kWithin;
  if (ticks * params_.period_s > kMaxCatchUpS) return StepLimit::kTooFar;
  q = q_reference_ + step / ticks;
  return StepLimit::kLimited;
}

ControllerStatus Controller::limited(JointVector& q, ControllerOutput& output) const noexcept {
  switch (limit_step(q)) {
    case StepLimit::kWithin:
      break;
    case StepLimit::kLimited:
      output.mapping_flags |= kMappingJointSpeedLimited;
      break;
    case StepLimit::kTooFar:
      output.q_target_rad = q;  // logged for diagnosis; the motors still get the last goal
      return Fault::kStepTooLarge;
  }
  // The reduced speed holds the reference path to its caps as well, so that it never runs ahead
  // of the goals the caps let through (lifting the mode then has nothing to catch up on).
  if (cap_speed(q_reference_, q)) output.reduced_speed |= kReducedSpeedLimited;
  return Progress::kOk;
}

void Controller::adapt(const ControllerInput& input, ControllerOutput& output,
                       JointVector& q) noexcept {
  output.q_reference_rad = q;
  if (!runs_adaptive(params_.compensation_mode)) return;
  std::uint8_t active = 0;
  for (int j = 0; j < kJointCount; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const double y = input.output_position_rad[j];
    // Without this tick's feedback the joint gets its reference and the law learns nothing.
    if (!params_.adaptive_joints[k] || !input.output_valid || !std::isfinite(y)) continue;
    // The law works on displacements from where following began: χ̂ scales those.
    // Through a servo lag the law asks for steps of k·Δy when the play takes up; the motor can
    // follow no faster than the guards allow, so the command saturates there instead of faulting
    // (and the law, told so, does not wind up on the error it cannot remove meanwhile).
    const double step =
        reduced_ ? std::min(follow_max_step_[j], reduced_joint_step_rad_) : follow_max_step_[j];
    AdaptiveBacklashOutput law;
    const AdaptiveBacklashInput in{.reference_rad = q[j] - q_anchor_[j],
                                   .output_rad = y - q_anchor_[j],
                                   .dt_s = params_.period_s,
                                   .command_min_rad = q_goal_[j] - step - q_anchor_[j],
                                   .command_max_rad = q_goal_[j] + step - q_anchor_[j]};
    if (adaptive_[k].update(in, law) != AdaptiveBacklashResult::kOk) continue;
    q[j] = q_anchor_[j] + law.command_rad;
    active = static_cast<std::uint8_t>(active | (1U << k));
  }
  output.adaptive_active = active;
  report_adaptive(output);
}

void Controller::report_adaptive(ControllerOutput& output) const noexcept {
  for (int j = 0; j < kJointCount; ++j) {
    output.adaptive_chi[j] = adaptive_[static_cast<std::size_t>(j)].chi();
    output.adaptive_disturbance_rad[j] = adaptive_[static_cast<std::size_t>(j)].disturbance_rad();
  }
}

}  // namespace teleop::core
