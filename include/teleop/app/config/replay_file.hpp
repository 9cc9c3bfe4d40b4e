#pragma once
// The replay CSV master.replay.path names. The format, one sample a row after a header line:
//   time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch[,buttons]
// time from 0 and increasing [s], the master's position [m] and a unit quaternion, clutch 0/1,
// buttons an optional unsigned bit mask (bit 1: the enable button); '#' lines are comments.

#include <istream>
#include <string>
#include <vector>

#include <teleop/app/config/config.hpp>
#include <teleop/core/master_source.hpp>

namespace teleop::app {

/// Reads a replay CSV; throws ConfigError naming the file and line of the first bad row.
[[nodiscard]] std::vector<core::MasterSample> read_replay_csv(std::istream& in,
                                                              const std::string& name);

/// The samples of master.replay.path; throws ConfigError (the file cannot be opened, or a bad
/// row). validate() reads it once before the run, make_master() again to replay it.
[[nodiscard]] std::vector<core::MasterSample> read_replay(const LoadedConfig& config);

}  // namespace teleop::app
