#pragma once
// The papers' experiments scored on a run: which statistics a config asks for (a simulated run
// with a moving reference: tracking, compliance under impedance, the reversal boost's count; a
// joint-space run: joint tracking), as an observer of the telemetry log and the summary sections
// that report them. The daemon is handed this (teleopd's main); it knows no statistic itself.

#include <cstdint>
#include <functional>
#include <vector>

#include <teleop/app/config/config.hpp>
#include <teleop/app/report/run_summary.hpp>
#include <teleop/io/telemetry_log.hpp>

namespace teleop::app {

struct RunScoring {
  /// Each logged sample, on the log's writer thread (never the loop's); empty: nothing scored.
  io::TelemetryLog::Observer observer;
  /// The scores' summary sections, in the summary's order, called once the log is flushed.
  std::vector<std::function<SummarySection()>> sections;
};

/// following_state: the telemetry's state value while following (State::kFollowing), the only
/// samples scored.
[[nodiscard]] RunScoring experiment_scoring(const Config& config, std::uint8_t following_state);

}  // namespace teleop::app
