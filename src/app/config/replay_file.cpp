#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <teleop/app/config/replay_file.hpp>

namespace teleop::app {
namespace {

constexpr double kUnitQuaternionTol = 1e-6;  // a recorded quaternion as printed to ~7 digits

bool parse_number(const std::string& cell, double& out) {
  char* end = nullptr;
  out = std::strtod(cell.c_str(), &end);
  return end != cell.c_str() && *end == '\0' && std::isfinite(out);
}

}  // namespace

std::vector<core::MasterSample> read_replay_csv(std::istream& in, const std::string& name) {
  std::vector<core::MasterSample> samples;
  std::string line;
  int number = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // the first non-comment line names the columns
      header = false;
      continue;
    }
    const std::string where = name + ":" + std::to_string(number);
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      double x = 0.0;
      if (!parse_number(cell, x))
        throw ConfigError(where, "master.replay.path", "not a number", cell);
      v.push_back(x);
    }
    if (v.size() != 9 && v.size() != 10) {
      throw ConfigError(where, "master.replay.path", "expected 9 or 10 columns", line);
    }
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > kUnitQuaternionTol) {
      throw ConfigError(where, "master.replay.path", "quaternion is not unit", line);
    }
    if (!samples.empty() && !(v[0] > samples.back().stamp_s)) {
      throw ConfigError(where, "master.replay.path", "time does not increase", line);
    }
    core::MasterSample s;
    s.stamp_s = v[0];
    s.pose.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    s.pose.linear() = q.normalized().toRotationMatrix();
    s.clutch = v[8] != 0.0;
    s.buttons = v.size() == 10 ? static_cast<std::uint32_t>(v[9]) : 0U;
    s.enabled = (s.buttons & core::kMasterButtonEnable) != 0;
    s.valid = true;
    samples.push_back(s);
  }
  if (samples.empty()) throw ConfigError(name, "master.replay.path", "no samples", name);
  return samples;
}

std::vector<core::MasterSample> read_replay(const LoadedConfig& config) {
  const std::string& path = config.config.master.replay_path;
  std::ifstream file(path);
  if (!file) throw config.origins.error("master.replay.path", "cannot open the file", path);
  return read_replay_csv(file, path);
}

}  // namespace teleop::app
