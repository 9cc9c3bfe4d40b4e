#include <cmath>
#include <numbers>

#include <teleop/core/wrench_filter.hpp>

namespace teleop::core {
namespace {

Vector6d stack(const Wrench& w) {
  Vector6d v;
  v << w.force_N, w.torque_Nm;
  return v;
}

// Shrinks a vector's length by the band: continuous, so a force crossing it does not jump.
Eigen::Vector3d deadband(const Eigen::Vector3d& v, double band) {
  const double n = v.norm();
  return n > band ? Eigen::Vector3d(v * ((n - band) / n)) : Eigen::Vector3d::Zero();
}

// 1 − exp(−2π·f_c·Δt); 1 (no filtering) for f_c = 0.
double smoothing_of(double cutoff_hz, double dt_s) noexcept {
  return cutoff_hz > 0.0 ? 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_hz * dt_s) : 1.0;
}

}  // namespace

WrenchFilter::WrenchFilter(const WrenchFilterParams& params, double dt_s) noexcept
    : params_(params), alpha_(smoothing_of(params.cutoff_hz, dt_s)) {}

void WrenchFilter::retune(double cutoff_hz, double force_deadband_N, double torque_deadband_Nm,
                          double dt_s) noexcept {
  params_.cutoff_hz = cutoff_hz;
  params_.force_deadband_N = force_deadband_N;
  params_.torque_deadband_Nm = torque_deadband_Nm;
  alpha_ = smoothing_of(cutoff_hz, dt_s);
}

void WrenchFilter::start_tare() noexcept {
  bias_.setZero();
  sum_.setZero();
  filtered_.setZero();
  taken_ = 0;
  last_ = Wrench{};
  last_unfiltered_N_.setZero();
  status_ = params_.tare_samples > 0 ? WrenchStatus::kTaring : WrenchStatus::kOk;
}

Vector6d WrenchFilter::gravity_wrench(const Eigen::Matrix3d& base_R_sensor) const noexcept {
  const Eigen::Vector3d f =
      params_.tool_mass_kg * (base_R_sensor.transpose() * params_.base_gravity_m_s2);
  Vector6d w;
  w << f, params_.sensor_p_com_m.cross(f);
  return w;
}

Vector6d WrenchFilter::to_tool(const Vector6d& sensor_w) const noexcept {
  const Eigen::Matrix3d& r = params_.tool_T_sensor.linear();
  const Eigen::Vector3d f = r * sensor_w.head<3>();
  Vector6d w;
  w << f, r * sensor_w.tail<3>() + params_.tool_T_sensor.translation().cross(f);
  return w;
}

void WrenchFilter::update(const WrenchFilterInput& input, WrenchFilterOutput& output) noexcept {
  const Vector6d raw = stack(input.sensor_W);
  const bool usable = input.fresh && raw.allFinite() && input.base_R_sensor.allFinite();
  if (status_ == WrenchStatus::kIdle || !usable) {
    // No new reading holds the last output; a broken one is flagged, and holds it too.
    const bool broken = status_ != WrenchStatus::kIdle && input.fresh;
    output.status = broken ? WrenchStatus::kInvalid : status_;
    output.tool_W = last_;
    output.unfiltered_force_N = last_unfiltered_N_;
    return;
  }
  const Vector6d unloaded = raw - gravity_wrench(input.base_R_sensor);
  if (status_ == WrenchStatus::kTaring) {
    sum_ += unloaded;
    if (++taken_ >= params_.tare_samples) {
      bias_ = sum_ / static_cast<double>(taken_);
      status_ = WrenchStatus::kOk;
    }
    output.status = WrenchStatus::kTaring;
    output.tool_W = last_;
    output.unfiltered_force_N = last_unfiltered_N_;
    return;
  }
  const Vector6d tool = to_tool(unloaded - bias_);
  last_unfiltered_N_ = tool.head<3>();
  filtered_ += alpha_ * (tool - filtered_);
  last_.force_N = deadband(filtered_.head<3>(), params_.force_deadband_N);
  last_.torque_Nm = deadband(filtered_.tail<3>(), params_.torque_deadband_Nm);
  output.tool_W = last_;
  output.unfiltered_force_N = last_unfiltered_N_;
  output.status = WrenchStatus::kOk;
}

}  // namespace teleop::core
