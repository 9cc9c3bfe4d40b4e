#include <algorithm>

#include <teleop/hw/sim/ft_sensor_model.hpp>

namespace teleop::hw::sim {

FtSensorModel::FtSensorModel(const FtSensorParams& params) : params_(params), rng_(params.seed) {}

void FtSensorModel::sample(const Wrench& sensor_W_true, double stamp_s) noexcept {
  Vector6d w;
  w << sensor_W_true.force_N, sensor_W_true.torque_Nm;
  last_clean_ = w + params_.bias;
  bool saturated = false;
  for (int i = 0; i < 6; ++i) {
    double v = last_clean_[i] + params_.noise_stddev[i] * unit_normal_(rng_);
    // The transducer clips at its range before the box subtracts its bias.
    if (v > params_.range[i] || v < -params_.range[i]) {
      saturated = true;
      v = std::clamp(v, -params_.range[i], params_.range[i]);
    }
    w[i] = v - tare_[i];
  }
  reading_.sensor_W.force_N = w.head<3>();
  reading_.sensor_W.torque_Nm = w.tail<3>();
  reading_.stamp_s = stamp_s;
  reading_.status = saturated ? (kFtStatusErrorSummary | kFtStatusSaturation) : 0U;
  ++reading_.sequence;
  reading_.fresh = true;
}

void FtSensorModel::tare() noexcept {
  tare_ = last_clean_;
}

FtReading FtSensorModel::take() noexcept {
  FtReading r = reading_;
  reading_.fresh = false;
  return r;
}

}  // namespace teleop::hw::sim
