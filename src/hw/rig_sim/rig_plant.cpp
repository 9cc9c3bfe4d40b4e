#include <cmath>
#include <numbers>

#include <teleop/hw/rig_sim/rig_plant.hpp>

namespace teleop::hw::rigsim {

TendonPlant::TendonPlant(const core::KinematicModel& model,
                         const hw::sim::TendonSheathPlantParams& params)
    : plant_(model, params) {}

Wrench TendonPlant::wrench(std::uint32_t& status) noexcept {
  const hw::FtReading r = plant_.ft_sensor().take();
  if (r.fresh) last_ = r;
  status = last_.status;
  return last_.sensor_W;
}

ScriptedPlant::ScriptedPlant(const ScriptParams& params) : params_(params) {
  state_.position_rad = params_.start_rad;
  goal_.goal_position_rad = params_.start_rad;
}

void ScriptedPlant::step(double dt_s) noexcept {
  time_s_ += dt_s;
  const JointVector before = state_.position_rad;
  if (params_.sine) {
    state_.position_rad =
        params_.start_rad +
        JointVector::Constant(params_.amplitude_rad *
                              std::sin(2.0 * std::numbers::pi * params_.frequency_hz * time_s_));
  } else {
    const double a = 1.0 - std::exp(-dt_s / std::max(params_.time_constant_s, 1e-9));
    state_.position_rad += a * (goal_.goal_position_rad - state_.position_rad);
  }
  state_.velocity_rad_s = (state_.position_rad - before) / dt_s;
  state_.stamp_s = time_s_;
}

Wrench ScriptedPlant::wrench(std::uint32_t& status) noexcept {
  status = 0;
  const double scale =
      params_.wrench_frequency_hz > 0.0
          ? std::sin(2.0 * std::numbers::pi * params_.wrench_frequency_hz * time_s_)
          : 1.0;
  const Vector6d w = params_.wrench * scale - tare_;
  return {w.head<3>(), w.tail<3>()};
}

void ScriptedPlant::tare() noexcept {
  std::uint32_t status = 0;
  tare_.setZero();
  const Wrench w = wrench(status);
  tare_ << w.force_N, w.torque_Nm;
}

}  // namespace teleop::hw::rigsim
