#pragma once
// The run summary's "tracking" section (see tracking_statistics.hpp for the definitions).

#include <teleop/app/report/run_summary.hpp>
#include <teleop/app/report/tracking_statistics.hpp>

namespace teleop::app {

[[nodiscard]] SummarySection tracking_section(const TrackingSummary& summary);

}  // namespace teleop::app
