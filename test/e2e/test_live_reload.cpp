// SIGHUP through the built binary: the daemon re-reads its config file's live keys while it runs
// (the run goes on to its --duration), applies the changed stiffness bumplessly and names the
// start-up key it did not apply, on stderr.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "encoder_contact.hpp"
#include "output_checks.hpp"

namespace teleop::e2e {
namespace {

// The tool rests against the simulated linear encoder (encoder_contact.hpp).
std::string config_yaml(const std::string& rate, const std::string& k) {
  return encoder_contact_yaml(rate, k);
}

// The imp_z column of every row.
std::vector<double> impedance_z(const std::string& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::size_t column = 0;
  {
    std::stringstream header(line);
    std::string name;
    for (std::size_t i = 0; std::getline(header, name, ','); ++i) {
      if (name == "imp_z") column = i;
    }
  }
  std::vector<double> z;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= column; ++i) std::getline(row, cell, ',');
    z.push_back(std::stod(cell));
  }
  return z;
}

// Waits (at most 30 s) until the log has more than rows rows.
bool wait_for_rows(const std::string& csv, std::size_t rows) {
  for (int i = 0; i < 3000; ++i) {
    std::ifstream in(csv);
    const auto lines = static_cast<std::size_t>(
        std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
    if (lines > rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// The largest X_f change in one tick a continuous X_f makes here (see test_live_tuning.cpp); a
// reset would step by the whole X_f (≈ 0.6 mm).
constexpr double kMaxXfStepM = 1e-4;

TEST(LiveReload, SighupAppliesTheFilesNewStiffnessAndTheRunGoesOn) {
  const std::string dir = make_temp_dir();
  const std::string config = dir + "/live.yaml";
  std::ofstream(config) << config_yaml("1000", "1000");
  Process run({"--config", config, "--duration", "5", "--log", dir + "/run.csv", "--summary-json",
               dir + "/run.json"});
  ASSERT_TRUE(wait_for_rows(dir + "/run.csv", 1500));   // X_f settled at F/K
  std::ofstream(config) << config_yaml("2000", "250");  // a live key and a start-up one
  run.signal(SIGHUP);
  const RunResult r = run.wait(60.0);
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("teleopd: SIGHUP: reload " + config +
                       ": applied impedance.stiffness; "
                       "not applied (start-up only, restart to change): loop.rate_hz\n"),
            std::string::npos)
      << r.err;
  const Json s = parse_summary(dir + "/run.json");
  EXPECT_TRUE(s["stop_signal"].is_null());
  EXPECT_EQ(s["ticks"].number, 5000.0);  // the whole --duration at the rate it started with
  EXPECT_EQ(s["state"].text, "following");

  const std::vector<double> z = impedance_z(dir + "/run.csv");
  ASSERT_EQ(z.size(), 5000U);
  double max_step = 0.0;
  for (std::size_t i = 1; i < z.size(); ++i)
    max_step = std::max(max_step, std::abs(z[i] - z[i - 1]));
  EXPECT_LE(max_step, kMaxXfStepM);
  // K went to a quarter: X_f ends well beyond where the stiffer K held it.
  const double early = z[1000];
  EXPECT_GT(std::abs(z.back()), 2.0 * std::abs(early)) << early << " → " << z.back();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace teleop::e2e

namespace teleop::e2e {
namespace {

// With layered --config files a reload re-reads all of them, in order: a change in the later
// file is applied, and the earlier file's keys stay as they were.
TEST(LiveReload, SighupReReadsEveryLayeredFile) {
  const std::string dir = make_temp_dir();
  const std::string base = dir + "/base.yaml";
  const std::string layer = dir + "/layer.yaml";
  const auto stiffness = [](const std::string& k) {
    return "impedance:\n  stiffness: [" + k + ", " + k + ", " + k + ", " + k + ", " + k + ", " + k +
           "]\n";
  };
  std::ofstream(base) << config_yaml("1000", "1000");
  std::ofstream(layer) << stiffness("500");
  Process run({"--config", base, "--config", layer, "--duration", "4", "--log", dir + "/run.csv"});
  ASSERT_TRUE(wait_for_rows(dir + "/run.csv", 1500));
  std::ofstream(layer) << stiffness("250");
  run.signal(SIGHUP);
  const RunResult r = run.wait(60.0);
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("teleopd: SIGHUP: reload " + base + ", " + layer +
                       ": applied impedance.stiffness\n"),
            std::string::npos)
      << r.err;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace teleop::e2e
