#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <teleop/core/controller.hpp>
#include <teleop/core/parameter_error.hpp>

namespace teleop::core {
namespace {

// A homing move uses at most half the step guard per tick, so that rounding, or a measurement
// that has drifted a little from the last goal, never makes the move itself a step fault.
constexpr double kHomingStepShare = 0.5;

JointMoveLimits capped_homing_limits(const KinematicModel& model, const ControllerParams& p) {
  JointMoveLimits limits;
  const double step_speed = kHomingStepShare * p.max_joint_step_rad / p.period_s;
  for (int i = 0; i < kJointCount; ++i) {
    double v = std::min(p.homing.max_velocity_rad_s, step_speed);
    const double urdf = model.limits[static_cast<std::size_t>(i)].velocity_rad_s;
    if (urdf > 0.0) v = std::min(v, urdf);  // a model built without velocity limits adds no cap
    limits.max_velocity_rad_s[i] = v;
    limits.max_acceleration_rad_s2[i] = p.homing.max_acceleration_rad_s2;
  }
  return limits;
}

// The boost belongs to the static measure: without it the motors keep the normal profile.
ReversalBoostParams boost_for(const ControllerParams& p) {
  ReversalBoostParams r = p.reversal;
  r.enabled = r.enabled && runs_static(p.compensation_mode);
  return r;
}

// The sensor's place on the tool comes from the robot model, not from the config.
ControllerParams with_model(ControllerParams p, const KinematicModel& model) {
  p.wrench.tool_T_sensor = model.wrist_T_tool.inverse() * model.wrist_T_sensor;
  return p;
}

ControllerParams checked(ControllerParams p) {
  check_controller_params(p);
  return p;
}

// In following, a joint moves at most this share of what the step guard and the velocity guard
// allow in a tick (the IK's target and the adaptive law's command alike): a saturated motion,
// never a fault the controller caused itself; the margin keeps rounding off the guards.
constexpr double kFollowStepShare = 0.9;

JointVector follow_step_limits(const KinematicModel& model, const ControllerParams& p) {
  const JointVector guard = velocity_guard_steps(p.safety, model.limits, p.period_s);
  return kFollowStepShare * guard.cwiseMin(p.max_joint_step_rad);
}

std::array<AdaptiveBacklashCompensator, kJointCount> laws(const AdaptiveBacklashParams& p) {
  std::array<AdaptiveBacklashCompensator, kJointCount> a;
  a.fill(AdaptiveBacklashCompensator(p));
  return a;
}

}  // namespace

void check_controller_params(const ControllerParams& p) {
  if (p.master_joint < 0 || p.master_joint >= kJointCount) {
    throw ParameterError("master_joint", "master joint out of range");
  }
  if (boost_for(p).enabled && !boost_can_act(p.reversal)) {
    throw ParameterError("reversal_boost.enabled",
                         "the normal profile velocity is 0 (the highest), so it cannot act");
  }
  const ReducedSpeedParams& r = p.reduced_speed;
  if (!(r.max_tool_speed_m_s > 0.0 && std::isfinite(r.max_tool_speed_m_s))) {
    throw ParameterError("reduced_speed.max_tool_speed_m_s", "must be positive and finite");
  }
  if (!(r.max_joint_speed_rad_s > 0.0 && std::isfinite(r.max_joint_speed_rad_s))) {
    throw ParameterError("reduced_speed.max_joint_speed_rad_s", "must be positive and finite");
  }
  if (!(p.homing.max_distance_rad > 0.0)) {
    throw ParameterError("homing.max_distance_rad", "must be greater than 0");
  }
  if (!(p.jog.max_step_rad > 0.0))
    throw ParameterError("jog.max_step_rad", "must be greater than 0");
  // The law's projection needs a non-empty range of chi with 1/chi finite, and a smoothing
  // width; they are checked whether or not the law runs, as the laws are built either way.
  const AdaptiveBacklashParams& a = p.adaptive;
  if (!(a.chi_min > 0.0)) throw ParameterError("adaptive.chi_min", "must be greater than 0");
  if (!(a.chi_min <= a.chi_max)) {
    throw ParameterError("adaptive.chi_max",
                         "must be at least chi_min (" + std::to_string(a.chi_min) + ")");
  }
  if (!(a.disturbance_max_rad >= 0.0)) {
    throw ParameterError("adaptive.disturbance_max_rad", "must be at least 0");
  }
  if (!(a.switching_width_rad > 0.0)) {
    throw ParameterError("adaptive.switching_width_rad", "must be greater than 0");
  }
  (void)impedance_steps(p.impedance, p.period_s);
}

Controller::Controller(const KinematicModel& model, const ControllerParams& params)
    : params_(with_model(checked(params), model)),
      ik_(model, params_.ik_weights),
      transmission_(params_.transmission),
      mapping_(params_.mapping),
      compensator_(params_.compensation, params_.period_s),
      reversal_(boost_for(params_)),
      wrench_(params_.wrench, params_.period_s),
      impedance_(params_.impedance, params_.period_s),
      safety_(params_.safety, model.limits, params_.period_s),
      adaptive_(laws(params_.adaptive)),
      follow_max_step_(follow_step_limits(model, params_)),
      home_(ik_.kinematics().base_T_tool(params_.home_q_rad)),
      homing_limits_(capped_homing_limits(model, params_)),
      move_(homing_limits_, params_.period_s),
      reduced_joint_step_rad_(params_.reduced_speed.max_joint_speed_rad_s * params_.period_s),
      reduced_tool_step_m_(params_.reduced_speed.max_tool_speed_m_s * params_.period_s),
      reduced_(params_.reduced_speed.on_at_start),
      actuated_last_(home_) {
  const double margin = params_.safety.joint_limit_margin_rad;
  for (int i = 0; i < kJointCount; ++i) {
    const JointLimits& l = model.limits[static_cast<std::size_t>(i)];
    lower_rad_[i] = l.lower_rad + margin;
    upper_rad_[i] = l.upper_rad - margin;
  }
}

void Controller::capture(const JointVector& motor_position_rad) noexcept {
  goal_hold_ = motor_position_rad;
  q_hold_ = transmission_.joint_from_motor(motor_position_rad);
  if (!has_goal_) {  // the first goal: the step guard measures it from the present position
    has_goal_ = true;
    q_goal_ = q_hold_;
    goal_ = goal_hold_;
  }
}

bool Controller::hold(const JointVector& motor_position_rad) noexcept {
  if (!motor_position_rad.allFinite()) return false;
  capture(motor_position_rad);
  mode_ = ControllerMode::kHold;
  return true;
}

bool Controller::home(const JointVector& motor_position_rad) noexcept {
  if (!motor_position_rad.allFinite()) return false;
  if (check_home(motor_position_rad).refusal != MoveRefusal::kNone) return false;
  capture(motor_position_rad);
  if (!plan_move(params_.home_q_rad)) return false;
  mode_ = ControllerMode::kHome;
  return true;
}

bool Controller::follow() noexcept {
  if (!has_goal_) return false;
  // Everything anchors where the last goal put the tool: the mapping (no jump), Eq. 8's contact
  // zero, the F/T bias (taken over the next samples) and the safety's velocity reference.
  const Eigen::Isometry3d start = ik_.kinematics().base_T_tool(q_goal_);
  mapping_.reset(start);
  contact_zero_ = start.translation();
  actuated_last_ = start;
  compensator_.reset();
  for (AdaptiveBacklashCompensator& law : adaptive_) law.reset();
  q_anchor_ = q_goal_;
  q_reference_ = q_goal_;
  joint_offset_rad_ = 0.0;  // the drive starts at the master's own zero, as the law's origin
  joint_engaged_ = true;
  impedance_.reset();
  wrench_.start_tare();
  safety_.reset(q_goal_);
  reversal_.reset(goal_);
  mode_ = ControllerMode::kFollow;
  return true;
}

ControllerStatus Controller::finish(ControllerStatus status, ControllerOutput& output) noexcept {
  output.status = status;
  return status;
}

ControllerStatus Controller::update(const ControllerInput& input,
                                    ControllerOutput& output) noexcept {
  // Every path writes a complete output, so a refused tick sends exactly the last goal again.
  output.base_T_master = input.master.pose;
  output.base_T_tool_target = home_;
  output.base_T_tool_actuated = home_;
  output.compensation_m.setZero();
  output.impedance.setZero();
  output.reference_m = 0.0;
  output.mapping_flags = 0;
  output.compensation_case = {};
  output.boosting = 0;
  output.adaptive_active = 0;
  output.reduced_speed = reduced_ ? kReducedSpeedOn : 0;
  output.q_reference_rad = q_goal_;
  output.q_target_rad = q_goal_;
  output.motor_goal_rad = goal_;
  report_adaptive(output);
  output.profile_velocity_rad_s.setConstant(params_.reversal.profile_velocity_rad_s);
  output.profile_acceleration_rad_s2.setConstant(params_.reversal.profile_acceleration_rad_s2);
  cap_profile(output);
  output.ik_status = IkStatus::kOk;

  // The wrench path runs every tick, so its filter and its tare see every reading.
  WrenchFilterInput wrench_in;
  wrench_in.sensor_W = input.sensor_W;
  wrench_in.fresh = input.wrench_fresh;
  wrench_in.base_R_sensor = actuated_last_.linear() * params_.wrench.tool_T_sensor.linear();
  WrenchFilterOutput wrench_out;
  wrench_.update(wrench_in, wrench_out);
  output.tool_W = wrench_out.tool_W;
  output.unfiltered_force_N = wrench_out.unfiltered_force_N;
  output.wrench_status = wrench_out.status;

  if (!has_goal_) {
    output.q_target_rad.setConstant(std::numeric_limits<double>::quiet_NaN());
    output.q_reference_rad = output.q_target_rad;
    output.motor_goal_rad.setConstant(std::numeric_limits<double>::quiet_NaN());
    return finish(Progress::kNoGoal, output);
  }
  if (!input.motor_position_rad.allFinite() || !std::isfinite(input.time_s)) {
    return finish(Fault::kInvalidInput, output);
  }

  JointVector q = q_goal_;
  ControllerStatus status = Progress::kOk;
  switch (mode_) {
    case ControllerMode::kHold:
      q = q_hold_;
      status = Progress::kHolding;
      break;
    case ControllerMode::kHome:
    case ControllerMode::kJog:
      status = move_step(q);
      break;
    case ControllerMode::kFollow:
      status = follow_step(input, output, q);
      if (status != Progress::kOk) return finish(status, output);
      break;
  }
  if (mode_ != ControllerMode::kFollow) {
    output.q_reference_rad = q;
    output.base_T_tool_target = ik_.kinematics().base_T_tool(q);
    output.base_T_tool_actuated = output.base_T_tool_target;
  }
  return send(q, status, input, output);
}

ControllerStatus Controller::send(const JointVector& q, ControllerStatus status,
                                  const ControllerInput& input, ControllerOutput& output) noexcept {
  // The reduced speed's caps on every moving goal; a move they hold back has not arrived yet
  // (its plan repeats its target, so the goal catches up).
  JointVector capped = q;
  if (mode_ != ControllerMode::kHold && cap_speed(q_goal_, capped)) {
    output.reduced_speed |= kReducedSpeedLimited;
    if (status == Progress::kHomed) status = Progress::kHoming;
    if (status == Progress::kJogged) status = Progress::kJogging;
  }
  return guard(capped, status, input, output);
}

ControllerStatus Controller::guard(const JointVector& q, ControllerStatus status,
                                   const ControllerInput& input,
                                   ControllerOutput& output) noexcept {
  // The guard on every goal, whatever the mode.
  if ((q - q_goal_).cwiseAbs().maxCoeff() > params_.max_joint_step_rad) {
    output.q_target_rad = q;  // logged for diagnosis; the motors still get the last goal
    return finish(Fault::kStepTooLarge, output);
  }
  // A goal at the captured joints is the captured γ itself, not its round trip through the
  // transmission: a hold sends the measured position bit for bit.
  const JointVector goal = q == q_hold_ ? goal_hold_ : transmission_.motor_from_joint(q);
  // A hold is always allowed (it is where the arm is); a moving goal must be within the URDF.
  if (mode_ != ControllerMode::kHold) {
    if (const std::optional<Fault> fault = safety_.check_goal(q, goal)) {
      output.q_target_rad = q;
      return finish(*fault, output);
    }
  }
  q_goal_ = q;
  q_reference_ = output.q_reference_rad;
  goal_ = goal;
  output.q_target_rad = q_goal_;
  output.motor_goal_rad = goal_;
  if (mode_ == ControllerMode::kFollow) {
    ReversalBoostOutput boost;
    reversal_.update(goal_, input.motor_position_rad, boost);
    output.profile_velocity_rad_s = boost.profile_velocity_rad_s;
    output.profile_acceleration_rad_s2 = boost.profile_acceleration_rad_s2;
    output.boosting = boost.boosting;
    cap_profile(output);
  }
  return finish(status, output);
}

}  // namespace teleop::core
