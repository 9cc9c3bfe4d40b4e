#pragma once
// The replay CSV master.replay.path names (io/replay_csv.hpp: the format), read with its errors
// under the key master.replay.path.

#include <istream>
#include <string>
#include <vector>

#include <teleop/app/config/config.hpp>
#include <teleop/core/master_source.hpp>

namespace teleop::app {

/// io::read_replay_csv; throws ConfigError naming the file and line of the first bad row.
[[nodiscard]] std::vector<core::MasterSample> read_replay_csv(std::istream& in,
                                                              const std::string& name);

/// The samples of master.replay.path; throws ConfigError (the file cannot be opened, or a bad
/// row). validate() reads it once before the run, make_master() again to replay it.
[[nodiscard]] std::vector<core::MasterSample> read_replay(const LoadedConfig& config);

}  // namespace teleop::app
