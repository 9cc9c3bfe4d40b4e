#pragma once
// Shared set-up of the plant tests: the shipped asymmetric arm at a home pose away from the
// wrist singularity, the linear encoder pressed along −z of base_link.

#include <string>

#include <teleop/core/controller.hpp>
#include <teleop/core/reference_master.hpp>
#include <teleop/hw/sim/simulated_rig.hpp>
#include <teleop/model/urdf_loader.hpp>

namespace teleop::hw::sim::testing {

inline constexpr double kDt = 0.001;  // [s] 1 kHz

inline core::KinematicModel asymmetric_arm() {
  return model::load_urdf(std::string(TELEOP_SOURCE_DIR) + "/urdf/dental_asymmetric.urdf");
}

/// Middle of every range, joint 5 a third of the way up (the controller tests' home).
inline JointVector home_q(const core::KinematicModel& m) {
  JointVector q;
  for (int j = 0; j < kJointCount; ++j) {
    const auto& lim = m.limits[static_cast<std::size_t>(j)];
    q[j] = 0.5 * (lim.lower_rad + lim.upper_rad);
  }
  q[4] += (m.limits[4].upper_rad - q[4]) / 3.0;
  return q;
}

inline TendonSheathPlantParams encoder_plant(const core::KinematicModel& m) {
  TendonSheathPlantParams p;
  p.initial_q_rad = home_q(m);
  p.transmission.ratio.setConstant(2.0);
  // The cable pairs are TendonSheathParams' defaults: the calibrated ones.
  p.environment.kind = EnvironmentKind::kLinearEncoder;
  p.environment.base_axis = -Eigen::Vector3d::UnitZ();
  p.environment.stiffness_N_per_m = 100.0;
  p.environment.preload_N = 0.5;
  return p;
}

inline core::ControllerParams sine_controller(const TendonSheathPlantParams& plant) {
  core::ControllerParams c;
  c.home_q_rad = plant.initial_q_rad;
  c.transmission = plant.transmission;
  c.tracking_axis = plant.environment.base_axis;
  return c;
}

/// The paper's 5 mm sine at 0.5 rad/s into the encoder.
inline core::ReferenceParams sine_reference(const TendonSheathPlantParams& plant) {
  core::ReferenceParams r;
  r.waveform = core::Waveform::kSine;
  r.amplitude_m = 0.005;
  r.angular_frequency_rad_s = 0.5;
  r.base_axis = plant.environment.base_axis;
  return r;
}

/// Steps controller and rig as the daemon does: read, update, write, step.
struct ClosedLoop {
  ClosedLoop(const core::KinematicModel& m, const TendonSheathPlantParams& p,
             const core::ControllerParams& c)
      : rig(m, p), controller(m, c), master(sine_reference(p)) {
    rig.motors().activate();
    rig.ft_sensor().activate();
    MotorState s;
    rig.motors().read(s);
    // As the daemon does: home first (the motors report whole ticks, so the measured start is
    // a tick off home), then follow from the home pose.
    controller.home(s.position_rad);
    while (step() == core::Progress::kHoming) {
    }
    controller.follow();
    time_s = 0.0;
  }
  core::ControllerStatus tick() { return step(); }
  core::ControllerStatus step() {
    MotorState s;
    rig.motors().read(s);
    core::ControllerInput in;
    in.time_s = time_s;
    in.motor_position_rad = s.position_rad;
    master.read(time_s, in.master);
    controller.update(in, out);
    MotorCommand cmd;
    cmd.goal_position_rad = out.motor_goal_rad;
    cmd.profile_velocity_rad_s = out.profile_velocity_rad_s;
    cmd.profile_acceleration_rad_s2 = out.profile_acceleration_rad_s2;
    rig.motors().write(cmd);
    rig.step(kDt);
    time_s += kDt;
    return out.status;
  }
  /// Tool displacement along the encoder's axis from its rest at start [m].
  [[nodiscard]] double measured_m() const {
    const PlantTruth& t = rig.truth();
    return rig.plant().environment().axis().dot(t.base_p_tool_m - t.base_p_tool_rest_m);
  }

  SimulatedRig rig;
  core::Controller controller;
  core::ReferenceMaster master;
  core::ControllerOutput out{};
  double time_s{0.0};
};

}  // namespace teleop::hw::sim::testing
