#pragma once
// The ATI mini45 (SI-290-10) as the plant's sensor: the true contact wrench in the ft_sensor
// frame, plus a constant bias, seeded Gaussian noise, clamped at the transducer's range with the
// Net F/T's saturation status. bias() tares at the current load as the box's bias command does.
// With a latency the reading handed out is the record taken latency_s before the newest (a ring
// of kFtLatencyCapacity records, allocated at construction): the age of the force the
// controller acts on, the transport from the transducer into the control loop.

#include <cstdint>
#include <random>
#include <vector>

#include <teleop/core/types.hpp>
#include <teleop/hw/force_torque_sensor.hpp>

namespace teleop::hw::sim {

inline constexpr std::uint32_t kFtStatusErrorSummary = 0x80000000U;  ///< RDT status bit 31
inline constexpr std::uint32_t kFtStatusSaturation = 0x00020000U;    ///< RDT saturation bit
/// Records the latency ring holds: 4.096 s at 1 kHz; a longer latency is cut to what it holds.
inline constexpr std::size_t kFtLatencyCapacity = 4096;

struct FtSensorParams {
  /// Offset added to every reading, Fxyz [N] Txyz [N·m].
  Vector6d bias{Vector6d::Zero()};
  /// Per-axis Gaussian noise σ, Fxyz [N] Txyz [N·m] (about the mini45's resolution).
  Vector6d noise_stddev{(Vector6d() << 0.06, 0.06, 0.06, 0.0015, 0.0015, 0.0015).finished()};
  /// Sensing range of the SI-290-10 calibration, Fxyz [N] Txyz [N·m].
  Vector6d range{(Vector6d() << 290.0, 290.0, 580.0, 10.0, 10.0, 10.0).finished()};
  std::uint64_t seed{1};  ///< noise seed: the same seed gives the same readings
  double latency_s{0.0};  ///< age of the reading when the controller gets it (0: the newest) [s]
};

class FtSensorModel {
 public:
  explicit FtSensorModel(const FtSensorParams& params = {});

  /// Takes one record of the true wrench in ft_sensor at stamp_s.
  void sample(const Wrench& sensor_W_true, double stamp_s) noexcept;
  /// Zeroes at the load the box reports (that record's level without its noise).
  void tare() noexcept;

  /// The record latency_s old (the newest without latency); reading.fresh is true once per step.
  [[nodiscard]] FtReading take() noexcept;
  [[nodiscard]] const FtSensorParams& params() const noexcept { return params_; }

 private:
  FtSensorParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  struct Record {
    Vector6d noisy{Vector6d::Zero()};  // clipped at the range, bias included, tare not subtracted
    Vector6d clean{Vector6d::Zero()};  // the same without noise
    double stamp_s{0.0};
    bool saturated{false};
  };
  void push(const Record& record) noexcept;
  void publish(const Record& record) noexcept;

  Vector6d tare_{Vector6d::Zero()};
  Vector6d last_clean_{Vector6d::Zero()};
  FtReading reading_{};
  std::vector<Record> ring_;  // the records not yet old enough, then the one reported
  std::size_t newest_{0};     // index of the newest record
  std::size_t reported_{0};   // index of the record reported
  std::size_t held_{0};       // records in the ring
};

}  // namespace teleop::hw::sim
