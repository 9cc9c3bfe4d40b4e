// A first motion: the checks before homing and a jog, the planned moves of both, and the
// reduced-speed mode's caps on the goals and on the motors' profile velocity.

#include <algorithm>
#include <cmath>

#include <teleop/core/controller.hpp>

namespace teleop::core {
namespace {

// The caps are met with this share of them, so that rounding never puts a goal over one.
constexpr double kCapShare = 0.99;
// A capped step that FK still finds too long for the tool is shortened again, this many times,
// then not taken at all (the goal holds for the tick): a curved path needs one or two at most.
constexpr int kToolCapPasses = 4;
// Points of a planned move's joint-space line where its tool speed is estimated.
constexpr int kToolPathSamples = 16;

}  // namespace

MoveCheck Controller::check_home(const JointVector& motor_position_rad) const noexcept {
  MoveCheck check;
  if (!motor_position_rad.allFinite()) {
    check.refusal = MoveRefusal::kInvalid;
    return check;
  }
  const JointVector distance =
      (params_.home_q_rad - transmission_.joint_from_motor(motor_position_rad)).cwiseAbs();
  Eigen::Index joint = 0;
  const double farthest = distance.maxCoeff(&joint);
  if (!(farthest <= params_.homing.max_distance_rad)) {
    check = {MoveRefusal::kTooFarFromHome, static_cast<int>(joint), farthest,
             params_.homing.max_distance_rad};
  }
  return check;
}

MoveCheck Controller::check_jog(const JointVector& motor_position_rad, int joint,
                                double delta_rad) const noexcept {
  if (joint < 0 || joint >= kJointCount || !std::isfinite(delta_rad) ||
      !motor_position_rad.allFinite()) {
    return {MoveRefusal::kInvalid, joint, delta_rad, 0.0};
  }
  if (std::abs(delta_rad) > params_.jog.max_step_rad) {
    return {MoveRefusal::kJogTooLarge, joint, delta_rad, params_.jog.max_step_rad};
  }
  const double target = transmission_.joint_from_motor(motor_position_rad)[joint] + delta_rad;
  // Toward the inside of the limits a jog is allowed even from outside them: it is the way back.
  const bool outward_low = target < lower_rad_[joint] && delta_rad < 0.0;
  const bool outward_high = target > upper_rad_[joint] && delta_rad > 0.0;
  if (outward_low || outward_high) {
    return {MoveRefusal::kOutsideLimits, joint, target,
            outward_low ? lower_rad_[joint] : upper_rad_[joint]};
  }
  return {};
}

bool Controller::jog(const JointVector& motor_position_rad, int joint, double delta_rad) noexcept {
  if (check_jog(motor_position_rad, joint, delta_rad).refusal != MoveRefusal::kNone) return false;
  capture(motor_position_rad);
  JointVector target = q_hold_;
  target[joint] += delta_rad;
  if (!plan_move(target)) return false;
  mode_ = ControllerMode::kJog;
  return true;
}

// Homing and a jog: the captured joints to goal on one straight line, at the homing limits; in
// the reduced-speed mode also at the joint cap and at a speed whose tool speed, estimated along
// the line, is within the tool cap (send() caps every goal anyway: this keeps the move smooth).
bool Controller::plan_move(const JointVector& goal_q_rad) noexcept {
  JointMoveLimits limits = homing_limits_;
  if (reduced_ && goal_q_rad.allFinite()) {
    const JointVector distance = (goal_q_rad - q_hold_).cwiseAbs();
    double tool_per_path = 0.0;  // the tool's largest speed for a unit speed of the path [m]
    Eigen::Vector3d last = ik_.kinematics().base_T_tool(q_hold_).translation();
    for (int k = 1; k <= kToolPathSamples; ++k) {
      const double s = static_cast<double>(k) / kToolPathSamples;
      const Eigen::Vector3d p =
          ik_.kinematics().base_T_tool(q_hold_ + s * (goal_q_rad - q_hold_)).translation();
      tool_per_path = std::max(tool_per_path, (p - last).norm() * kToolPathSamples);
      last = p;
    }
    const double cap = kCapShare * params_.reduced_speed.max_tool_speed_m_s;
    for (int i = 0; i < kJointCount; ++i) {
      double v = std::min(limits.max_velocity_rad_s[i],
                          kCapShare * params_.reduced_speed.max_joint_speed_rad_s);
      if (tool_per_path > 0.0 && distance[i] > 0.0) {
        v = std::min(v, cap * distance[i] / tool_per_path);
      }
      limits.max_velocity_rad_s[i] = v;
    }
  }
  move_.set_limits(limits);
  if (!move_.plan(q_hold_, goal_q_rad)) return false;
  safety_.reset(q_goal_);
  return true;
}

ControllerStatus Controller::move_step(JointVector& q) noexcept {
  // home() and jog() switch to their mode only with a valid plan: never kNotPlanned here.
  const bool arrived = move_.update(move_output_) == JointMoveResult::kFinished;
  q = move_output_.position_rad;
  if (mode_ == ControllerMode::kJog) {
    return arrived ? Progress::kJogged : Progress::kJogging;
  }
  return arrived ? Progress::kHomed : Progress::kHoming;
}

// In the mode, the step from `from` to q is shortened, on its own line, until no joint moves more
// than the joint cap and the tool (by FK) not more than the tool cap in the tick. True if it was
// shortened; otherwise q is left as it came, bit for bit (also out of the mode, and for a step
// that is not finite, which the guards then refuse).
bool Controller::cap_speed(const JointVector& from, JointVector& q) const noexcept {
  if (!reduced_) return false;
  const JointVector step = q - from;
  if (!step.allFinite()) return false;
  double scale = 1.0;
  const double joint_step = step.cwiseAbs().maxCoeff();
  if (joint_step > reduced_joint_step_rad_) {
    scale = kCapShare * reduced_joint_step_rad_ / joint_step;
  }
  const Eigen::Vector3d origin = ik_.kinematics().base_T_tool(from).translation();
  for (int pass = 0;; ++pass) {
    const JointVector candidate = scale == 1.0 ? q : JointVector(from + scale * step);
    const double tool_step =
        (ik_.kinematics().base_T_tool(candidate).translation() - origin).norm();
    if (tool_step <= reduced_tool_step_m_) break;
    if (pass == kToolCapPasses) {
      scale = 0.0;
      break;
    }
    scale *= kCapShare * reduced_tool_step_m_ / tool_step;
  }
  if (scale == 1.0) return false;
  q = from + scale * step;
  return true;
}

// In the mode, the tool target x moves at most the tool cap from `from` in a tick, and turns at
// most the joint cap (a turn of the tool needs about as much of the wrist's joints). True if it
// was shortened; otherwise x is left as it came.
bool Controller::cap_pose(const Eigen::Isometry3d& from, Eigen::Isometry3d& x) const noexcept {
  if (!reduced_) return false;
  bool capped = false;
  const Eigen::Vector3d move = x.translation() - from.translation();
  const double distance = move.norm();
  if (distance > kCapShare * reduced_tool_step_m_) {
    x.translation() = from.translation() + (kCapShare * reduced_tool_step_m_ / distance) * move;
    capped = true;
  }
  const Eigen::AngleAxisd turn(from.linear().transpose() * x.linear());
  if (turn.angle() > kCapShare * reduced_joint_step_rad_) {
    x.linear() = from.linear() *
                 Eigen::AngleAxisd(kCapShare * reduced_joint_step_rad_, turn.axis()).matrix();
    capped = true;
  }
  return capped;
}

// The motors' own speed limit in the mode: a profile velocity of at most the joint cap (0, the
// motor's highest, becomes the cap), so that even a motor catching up on its goal cannot go
// faster; the reversal boost is capped with it.
void Controller::cap_profile(ControllerOutput& output) const noexcept {
  if (!reduced_) return;
  const double cap = params_.reduced_speed.max_joint_speed_rad_s;
  for (int i = 0; i < kJointCount; ++i) {
    double& v = output.profile_velocity_rad_s[i];
    v = v > 0.0 ? std::min(v, cap) : cap;
  }
}

}  // namespace teleop::core
