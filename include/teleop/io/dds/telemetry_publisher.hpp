#pragma once
// Telemetry out over DDS: the loop offers each tick (TelemetryTap); one tick in every
// loop_rate / rate is copied into a ring (a full ring drops it and counts), and a publisher
// thread turns the copies into rt/teleop/joint_states (measured), rt/teleop/joint_commands
// (the IK's joint targets), rt/teleop/wrench (the filtered wrench at tool0, in tool0),
// rt/teleop/tool_pose and rt/teleop/target_pose (forward kinematics of the measured and the
// target joints, in base_link) and, at most kDiagnosticsRateHz, rt/diagnostics. The loop never
// waits on DDS.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <teleop/core/kinematic_model.hpp>
#include <teleop/core/spsc_ring.hpp>
#include <teleop/io/dds/participant.hpp>
#include <teleop/io/telemetry_tap.hpp>

namespace teleop::io::dds {

/// Key/value pairs of the diagnostics status (diagnostic_msgs/KeyValue).
using KeyValues = std::vector<std::pair<std::string, std::string>>;

struct TelemetryOptions {
  double rate_hz{50.0};                  ///< samples published per second [Hz] (≤ loop_rate_hz)
  double loop_rate_hz{1000.0};           ///< the loop's tick rate [Hz]
  core::KinematicModel model;            ///< for tool_pose and target_pose
  std::vector<std::string> state_names;  ///< TelemetrySample::state value → name
  /// The loop's overrun count, read on the publisher thread (null: not reported).
  const std::atomic<std::uint64_t>* overruns{nullptr};
  /// More diagnostics, appended on the publisher thread (master input counts, command counts).
  std::function<void(KeyValues&)> extra;
};

class TelemetryPublisher final : public TelemetryTap {
 public:
  static constexpr double kDiagnosticsRateHz = 10.0;  ///< rt/diagnostics at most this often
  static constexpr std::size_t kRingCapacity = 256;   ///< samples queued for the publisher

  /// Creates the writers and starts the publisher thread; throws std::runtime_error.
  TelemetryPublisher(Participant& participant, TelemetryOptions options);
  ~TelemetryPublisher() override;  ///< publishes what is queued, then joins
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;
  TelemetryPublisher(TelemetryPublisher&&) = delete;
  TelemetryPublisher& operator=(TelemetryPublisher&&) = delete;

  [[nodiscard]] bool due(std::uint64_t tick) noexcept override { return tick % decimation_ == 0; }
  void offer(const TelemetrySample& sample, const TickHealth& health) noexcept override;

  /// Samples published (all topics of one tick count once).
  [[nodiscard]] std::uint64_t published() const noexcept {
    return published_.load(std::memory_order_relaxed);
  }
  /// Samples the full ring refused.
  [[nodiscard]] std::uint64_t dropped() const noexcept {
    return dropped_.load(std::memory_order_relaxed);
  }
  /// Ticks between two published samples.
  [[nodiscard]] std::uint64_t decimation() const noexcept { return decimation_; }

 private:
  struct Item {
    TelemetrySample sample;
    TickHealth health;
  };
  struct Writers;

  void publisher_main() noexcept;
  void publish(const Item& item) noexcept;
  void publish_diagnostics(const Item& item, double stamp_s) noexcept;

  TelemetryOptions options_;
  std::uint64_t decimation_{1};
  std::unique_ptr<Writers> writers_;
  std::unique_ptr<core::SpscRing<Item, kRingCapacity>> ring_;
  std::atomic<std::uint64_t> published_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace teleop::io::dds
