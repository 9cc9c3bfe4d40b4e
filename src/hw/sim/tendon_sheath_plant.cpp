#include <algorithm>
#include <cmath>

#include <teleop/hw/sim/tendon_sheath_plant.hpp>

namespace teleop::hw::sim {

namespace {
constexpr double kLeverEpsilon_m = 1e-9;  // a joint with a smaller lever takes no axis load
constexpr int kSettleIterations = 50;     // reset(): fixed-point steps to rest on the preload
}  // namespace

TendonSheathPlant::TendonSheathPlant(const core::KinematicModel& model,
                                     const TendonSheathPlantParams& params)
    : params_(params),
      kinematics_(model),
      transmission_(params.transmission),
      tool_T_sensor_(model.wrist_T_tool.inverse() * model.wrist_T_sensor),
      env_(params.environment),
      ft_(params.ft_sensor) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    servos_[i] = ServoModel(params.servos[i]);
    joints_[i] = TendonSheathJoint(params.tendons[i]);
  }
  reset(params.initial_q_rad);
}

void TendonSheathPlant::set_bend_angles(const JointVector& bend_angle_rad) noexcept {
  for (int i = 0; i < kJointCount; ++i) {
    joints_[static_cast<std::size_t>(i)].set_bend_angle(bend_angle_rad[i]);
  }
}

void TendonSheathPlant::reset(const JointVector& q_rad) noexcept {
  set_bend_angles(params_.bend_angle_rad);
  const JointVector gamma_wanted = transmission_.motor_from_joint(q_rad);
  truth_ = PlantTruth{};
  for (int i = 0; i < kJointCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    servos_[k].reset(gamma_wanted[i]);
    truth_.motor_position_rad[i] = servos_[k].position_rad();
  }
  truth_.q_rad = transmission_.joint_from_motor(truth_.motor_position_rad);
  for (int i = 0; i < kJointCount; ++i) joints_[static_cast<std::size_t>(i)].reset(truth_.q_rad[i]);
  truth_.base_p_tool_m = kinematics_.base_T_tool(truth_.q_rad).translation();
  env_.anchor(truth_.base_p_tool_m);
  update_outputs();
  // Let the cables stretch under the preload, re-linearising each time, before time starts.
  for (int n = 0; n < kSettleIterations; ++n) {
    solve_joints();
    update_outputs();
  }
  truth_.base_p_tool_rest_m = truth_.base_p_tool_m;
}

void TendonSheathPlant::command(const MotorCommand& command) noexcept {
  for (int i = 0; i < kJointCount; ++i) {
    servos_[static_cast<std::size_t>(i)].command(command.goal_position_rad[i],
                                                 command.profile_velocity_rad_s[i],
                                                 command.profile_acceleration_rad_s2[i]);
  }
}

void TendonSheathPlant::step(double dt_s) noexcept {
  if (!(dt_s > 0.0)) return;
  truth_.time_s += dt_s;
  const ConfigurationChange& change = params_.configuration_change;
  if (!truth_.configuration_changed && truth_.time_s >= change.time_s) {
    const double elapsed = truth_.time_s - change.time_s;
    const double share = change.duration_s > 0.0 ? std::min(1.0, elapsed / change.duration_s) : 1.0;
    set_bend_angles(params_.bend_angle_rad +
                    share * (change.bend_angle_rad - params_.bend_angle_rad));
    truth_.configuration_changed = share >= 1.0;
  }
  for (int i = 0; i < kJointCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    servos_[k].step(dt_s);
    truth_.motor_position_rad[i] = servos_[k].position_rad();
  }
  const JointVector u = transmission_.joint_from_motor(truth_.motor_position_rad);
  // The load of the last step widens the loaded plays: the cables are quasi-static, the load
  // changes little in a tick, and an explicit load keeps the solve below a scalar one.
  for (int i = 0; i < kJointCount; ++i) {
    joints_[static_cast<std::size_t>(i)].drive(u[i], truth_.joint_load_Nm[i]);
  }
  solve_joints();
  update_outputs();
}

void TendonSheathPlant::solve_joints() noexcept {
  const JointVector& q_prev = truth_.q_rad;
  const JointVector& a = axis_lever_;
  JointVector q_free;
  JointVector q_edge;  // each joint at its dead band's edge, facing the axis load τ_i = −f·a_i
  double compliance = 0.0;  // Σ a_i²/k_i: the cables' compliance seen along n [m/N]
  for (int i = 0; i < kJointCount; ++i) {
    TendonSheathJoint& joint = joints_[static_cast<std::size_t>(i)];
    q_free[i] = joint.free_output_rad(q_prev[i]);
    const bool loaded = std::abs(a[i]) > kLeverEpsilon_m;
    q_edge[i] = loaded ? joint.loaded_edge_rad(-a[i]) : q_free[i];
    compliance += a[i] * a[i] * joint.compliance_rad_per_Nm();
  }
  const double k_env = env_.stiffness_N_per_m();
  const double d_prev = truth_.penetration_m;
  const double f_free = env_.affine_force_N(d_prev + a.dot(q_free - q_prev));
  if (!(f_free > 0.0)) {  // out of contact: the joints hold wherever their slack lets them
    truth_.q_rad = q_free;
    return;
  }
  // q = q_edge − f·a/k and f = F(d_prev + a·(q − q_prev)), linear in f:
  const double f_edge = env_.affine_force_N(d_prev + a.dot(q_edge - q_prev));
  const double f = f_edge / (1.0 + k_env * compliance);
  if (!(f > 0.0)) {
    truth_.q_rad = q_free;
    return;
  }
  for (int i = 0; i < kJointCount; ++i) {
    truth_.q_rad[i] =
        q_edge[i] - f * a[i] * joints_[static_cast<std::size_t>(i)].compliance_rad_per_Nm();
  }
}

void TendonSheathPlant::update_outputs() noexcept {
  const Eigen::Isometry3d base_T_tool = kinematics_.base_T_tool(truth_.q_rad);
  const Matrix6d jacobian = kinematics_.jacobian(truth_.q_rad);
  const Eigen::Vector3d& n = env_.axis();
  truth_.base_p_tool_m = base_T_tool.translation();
  truth_.penetration_m = env_.penetration_m(truth_.base_p_tool_m);
  const double f = env_.force_magnitude_N(truth_.penetration_m);
  truth_.environment_force_N = -f * n;
  truth_.base_p_plunger_m =
      truth_.base_p_tool_m + (env_.reading_m(truth_.penetration_m) - truth_.penetration_m) * n;
  axis_lever_ = jacobian.topRows<3>().transpose() * n;
  truth_.joint_load_Nm = -f * axis_lever_;

  // The sensor carries the contact force and its moment about the sensor's origin.
  const Eigen::Isometry3d base_T_sensor = base_T_tool * tool_T_sensor_;
  const Eigen::Matrix3d sensor_R_base = base_T_sensor.linear().transpose();
  const Eigen::Vector3d lever = truth_.base_p_tool_m - base_T_sensor.translation();
  Wrench sensor_W;
  sensor_W.force_N = sensor_R_base * truth_.environment_force_N;
  sensor_W.torque_Nm = sensor_R_base * lever.cross(truth_.environment_force_N);
  ft_.sample(sensor_W, truth_.time_s);
}

void TendonSheathPlant::motor_state(MotorState& state) const noexcept {
  for (int i = 0; i < kJointCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    state.position_rad[i] = servos_[k].reported_position_rad();
    state.velocity_rad_s[i] = servos_[k].velocity_rad_s();
    // The motor holds the cable's load, grown by the sheath's friction e^(μφ) on the way.
    const double motor_torque =
        -truth_.joint_load_Nm[i] * joints_[k].capstan_gain() / params_.transmission.ratio[i];
    state.current_A[i] = motor_torque / kXm430TorqueConstant_Nm_per_A;
    state.hardware_error[k] = 0;
  }
  state.stamp_s = truth_.time_s;
}

}  // namespace teleop::hw::sim
