#pragma once
// rig-sim's wire record (--wire-log) read back: what each simulated motor received, in order.

#include <array>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "run_teleopd.hpp"

namespace teleop::e2e {

struct WireRow {
  double time_s{0.0};
  std::uint64_t packet{0};
  int id{0};
  std::string kind;  ///< goal, torque, reboot
  long raw{0};
  double motor_rad{0.0};
  int result{0};  ///< the motor's result code: 0 taken
};

inline std::vector<WireRow> read_wire_log(const std::string& path) {
  std::vector<WireRow> rows;
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::array<std::string, 7> f;
    std::istringstream cells(line);
    for (std::string& cell : f) std::getline(cells, cell, ',');
    rows.push_back({std::stod(f[0]), std::stoull(f[1]), std::stoi(f[2]), f[3], std::stol(f[4]),
                    std::stod(f[5]), std::stoi(f[6])});
  }
  return rows;
}

}  // namespace teleop::e2e
