#include <algorithm>

#include <teleop/hw/sim/ft_sensor_model.hpp>

namespace teleop::hw::sim {

namespace {
// Stamps are sums of ticks: a record latency_s old may read a rounding error younger.
constexpr double kStampTolerance_s = 1e-9;
}  // namespace

FtSensorModel::FtSensorModel(const FtSensorParams& params) : params_(params), rng_(params.seed) {
  if (params_.latency_s > 0.0) ring_.resize(kFtLatencyCapacity);
}

void FtSensorModel::sample(const Wrench& sensor_W_true, double stamp_s) noexcept {
  Record r{};
  r.clean << sensor_W_true.force_N, sensor_W_true.torque_Nm;
  r.clean += params_.bias;
  r.stamp_s = stamp_s;
  for (int i = 0; i < 6; ++i) {
    double v = r.clean[i] + params_.noise_stddev[i] * unit_normal_(rng_);
    // The transducer clips at its range before the box subtracts its bias.
    if (v > params_.range[i] || v < -params_.range[i]) {
      r.saturated = true;
      v = std::clamp(v, -params_.range[i], params_.range[i]);
    }
    r.noisy[i] = v;
  }
  if (ring_.empty()) {
    publish(r);
    return;
  }
  // Push the record, then report the newest one at least latency_s old (the oldest held while
  // none is that old yet: the rest before time started). A record at the newest one's stamp
  // replaces it (the plant settling at reset samples at t = 0 many times).
  if (held_ > 0 && !(stamp_s > ring_[newest_].stamp_s)) {
    ring_[newest_] = r;
  } else {
    push(r);
  }
  while (held_ > 1) {
    const std::size_t next = (reported_ + 1) % ring_.size();
    if (ring_[next].stamp_s > stamp_s - params_.latency_s + kStampTolerance_s) break;
    reported_ = next;
    --held_;
  }
  publish(ring_[reported_]);
}

void FtSensorModel::push(const Record& record) noexcept {
  newest_ = held_ == 0 ? 0 : (newest_ + 1) % ring_.size();
  if (held_ == ring_.size()) {
    reported_ = (reported_ + 1) % ring_.size();  // full: the oldest is overwritten
  } else {
    ++held_;
  }
  ring_[newest_] = record;
}

void FtSensorModel::publish(const Record& record) noexcept {
  last_clean_ = record.clean;
  const Vector6d w = record.noisy - tare_;
  reading_.sensor_W.force_N = w.head<3>();
  reading_.sensor_W.torque_Nm = w.tail<3>();
  reading_.stamp_s = record.stamp_s;
  reading_.status = record.saturated ? (kFtStatusErrorSummary | kFtStatusSaturation) : 0U;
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
