// The same seed gives bit-identical logs: teleopd run twice on the plant (--fast), the CSVs
// compared column by column except compute_us, the only column that times the computation.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

// The log without its timing column, one string per row.
std::vector<std::string> rows_without_timing(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::size_t timing = header.size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "compute_us") timing = i;
  }
  std::vector<std::string> rows{line};
  while (std::getline(in, line)) {
    std::vector<std::string> cells = split(line);
    if (timing < cells.size()) cells.erase(cells.begin() + static_cast<std::ptrdiff_t>(timing));
    std::string row;
    for (const auto& c : cells) row += c + ',';
    rows.push_back(row);
  }
  return rows;
}

int run_teleopd(const fs::path& log, const std::string& extra) {
  const std::string cmd = std::string(TELEOP_BINARY_DIR) + "/teleopd --config " +
                          TELEOP_SOURCE_DIR + "/config/experiments/tracking-5mm.yaml --fast" +
                          " --duration 3 --log " + log.string() + " " + extra + " > /dev/null";
  return std::system(cmd.c_str());
}

TEST(PlantReproducibility, SameSeedGivesBitIdenticalLogs) {
  if (!fs::exists(fs::path(TELEOP_BINARY_DIR) / "teleopd")) {
    GTEST_SKIP() << "teleopd is not built in " << TELEOP_BINARY_DIR << " (build target teleopd)";
  }
  const fs::path dir = fs::temp_directory_path() / ("teleop_repro_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ASSERT_EQ(run_teleopd(dir / "a.csv", ""), 0);
  ASSERT_EQ(run_teleopd(dir / "b.csv", ""), 0);
  ASSERT_EQ(run_teleopd(dir / "c.csv", "--set hardware.plant.ft_sensor.seed=2"), 0);
  const auto a = rows_without_timing(dir / "a.csv");
  const auto b = rows_without_timing(dir / "b.csv");
  const auto c = rows_without_timing(dir / "c.csv");
  ASSERT_GT(a.size(), 2000U);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "row " << i;
  EXPECT_NE(a, c);  // another seed, other sensor noise
  fs::remove_all(dir);
}

}  // namespace
