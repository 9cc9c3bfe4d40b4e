#include <teleop/hw/sim/zero_ft_sensor.hpp>

namespace teleop::hw::sim {

void ZeroFtSensor::activate() {
  configured_ = true;
  active_ = true;
  read_sequence_ = sequence_;
}

void ZeroFtSensor::step(double dt_s) noexcept {
  if (!(dt_s > 0.0)) return;
  time_s_ += dt_s;
  if (active_) ++sequence_;  // a streaming sensor produces one record per tick
}

HwResult ZeroFtSensor::read(FtReading& reading) noexcept {
  if (!active_) return HwResult::kNotActive;
  reading.sensor_W = Wrench{};
  reading.stamp_s = time_s_;
  reading.status = 0;
  reading.sequence = sequence_;
  reading.fresh = sequence_ != read_sequence_;
  read_sequence_ = sequence_;
  return HwResult::kOk;
}

}  // namespace teleop::hw::sim
