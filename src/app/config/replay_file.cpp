#include <fstream>

#include <teleop/app/config/replay_file.hpp>
#include <teleop/io/replay_csv.hpp>

namespace teleop::app {

std::vector<core::MasterSample> read_replay_csv(std::istream& in, const std::string& name) {
  try {
    return io::read_replay_csv(in, name);
  } catch (const io::ReplayCsvError& e) {
    throw ConfigError(e.where(), "master.replay.path", e.reason(), e.got());
  }
}

std::vector<core::MasterSample> read_replay(const LoadedConfig& config) {
  const std::string& path = config.config.master.replay_path;
  std::ifstream file(path);
  if (!file) throw config.origins.error("master.replay.path", "cannot open the file", path);
  return read_replay_csv(file, path);
}

}  // namespace teleop::app
