#pragma once
// A second, decimated telemetry consumer beside the log (the DDS publisher): the loop offers
// every tick's sample and the loop's health; the tap keeps what it needs at its own rate, on the
// loop thread, without allocating, locking or waiting.

#include <cstdint>

#include <teleop/core/fault.hpp>
#include <teleop/io/telemetry_sample.hpp>

namespace teleop::io {

/// The loop's health at one tick: what the daemon's diagnostics report beside the sample.
struct TickHealth {
  std::uint32_t fault_count{0};         ///< faults latched since start
  core::Fault last_fault{};             ///< the last one's kind (when fault_count > 0)
  std::uint64_t motor_read_errors{0};   ///< failed motor reads since start
  std::uint64_t motor_write_errors{0};  ///< failed motor writes since start
  std::uint64_t ft_read_errors{0};      ///< failed F/T reads since start
  double master_age_s{0.0};             ///< the master sample's age this tick [s] (inf: none)
};

class TelemetryTap {
 public:
  virtual ~TelemetryTap() = default;
  TelemetryTap() = default;
  TelemetryTap(const TelemetryTap&) = delete;
  TelemetryTap& operator=(const TelemetryTap&) = delete;
  TelemetryTap(TelemetryTap&&) = delete;
  TelemetryTap& operator=(TelemetryTap&&) = delete;

  /// Loop thread, every tick, before the sample is filled: false skips filling it this tick.
  [[nodiscard]] virtual bool due(std::uint64_t tick) noexcept = 0;
  /// Loop thread, on the ticks due() accepted: copy what is kept; never wait.
  virtual void offer(const TelemetrySample& sample, const TickHealth& health) noexcept = 0;
};

}  // namespace teleop::io
