#pragma once
// The master source the config names (master.source), built at start-up, and the replay CSV's
// reader. The format, one sample a row after a header line:
//   time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch[,buttons]
// time from 0 and increasing [s], the master's position [m] and a unit quaternion, clutch 0/1,
// buttons an optional unsigned bit mask (bit 1: the enable button); '#' lines are comments. The UDP
// master (master.source: udp) is built here too; master_section.cpp reports its counters.

#include <functional>
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include <teleop/app/config/config.hpp>
#include <teleop/app/report/run_summary.hpp>
#include <teleop/core/master_source.hpp>

namespace teleop::app {

/// Reads a replay CSV; throws ConfigError naming the file and line of the first bad row.
[[nodiscard]] std::vector<core::MasterSample> read_replay_csv(std::istream& in,
                                                              const std::string& name);

/// The configured master; throws ConfigError (bad replay file, or settings that do not fit).
[[nodiscard]] std::unique_ptr<core::MasterSource> make_master(const LoadedConfig& config);

/// The master's own part of the run summary (the "master" section: a UDP master's datagram and
/// sample counts by reason); an empty function for a source with nothing to count.
[[nodiscard]] std::function<SummarySection()> master_report(const core::MasterSource& master);

/// The samples of master.replay.path; throws ConfigError (the file cannot be opened, or a bad
/// row). validate() reads it once before the run, make_master() again to replay it.
[[nodiscard]] std::vector<core::MasterSample> read_replay(const LoadedConfig& config);

}  // namespace teleop::app
