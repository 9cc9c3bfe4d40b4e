#pragma once
// The master source the config names (master.source), built at start-up (a replay's file is read
// by replay_file.hpp). The UDP master (master.source: udp) is built here too;
// master_section.cpp reports its counters.

#include <functional>
#include <memory>
#include <string>

#include <teleop/app/config/config.hpp>
#include <teleop/app/report/run_summary.hpp>
#include <teleop/core/master_source.hpp>

namespace teleop::app {

/// The configured master; throws ConfigError (bad replay file, or settings that do not fit).
[[nodiscard]] std::unique_ptr<core::MasterSource> make_master(const LoadedConfig& config);

/// The master's own part of the run summary (the "master" section: a UDP master's datagram and
/// sample counts by reason); an empty function for a source with nothing to count.
[[nodiscard]] std::function<SummarySection()> master_report(const core::MasterSource& master);

}  // namespace teleop::app
