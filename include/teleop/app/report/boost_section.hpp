#pragma once
// The reversal boost's part of the run summary ("reversal_boost"): per motor, how many times the
// boost began and for how many ticks it held while following, counted off the loop thread from
// the telemetry's `boosting` bits. It shows that the boost acted in a run; its effect on the
// tracking is the comparison with the same run with it off (docs/compensation.md).

#include <array>
#include <cstdint>

#include <teleop/app/report/run_summary.hpp>
#include <teleop/core/types.hpp>

namespace teleop::app {

class BoostCount {
 public:
  /// One telemetry sample's `boosting` bits (bit j: motor j), counted only while following.
  void add(std::uint8_t boosting, bool following) noexcept;

  [[nodiscard]] const std::array<std::uint64_t, kJointCount>& boosts() const noexcept {
    return boosts_;
  }
  [[nodiscard]] const std::array<std::uint64_t, kJointCount>& ticks() const noexcept {
    return ticks_;
  }

 private:
  std::array<std::uint64_t, kJointCount> boosts_{};  // boosts begun, per motor
  std::array<std::uint64_t, kJointCount> ticks_{};   // ticks on the boost, per motor
  std::uint8_t last_{0};
};

/// {"boosts": [6 counts], "boosted_ticks": [6 counts]} and a one-line text.
[[nodiscard]] SummarySection boost_section(const BoostCount& count);

}  // namespace teleop::app
