// tools/fit-compensation as a user runs it (Debian's /usr/bin/python3): on a synthetic log with
// known per-quadrant gains, on the logs of the plant's uncompensated and compensated tracking
// runs, and its printed block loaded by teleopd --check-config as printed.

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_teleopd.hpp"

namespace teleop::e2e {
namespace {

std::string tool_path() {
  return std::string(TELEOP_SOURCE_DIR) + "/tools/fit-compensation";
}

struct ToolRun {
  int exit_code{-1};
  std::string out;  ///< stdout and stderr
};

ToolRun run_tool(const std::string& args) {
  ToolRun r;
  const std::string command = "/usr/bin/python3 " + tool_path() + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    r.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// The printed table's row `row` of k1..k4 (NaN when absent): "k1: [a, b]" lines.
std::array<double, 4> printed_k(const std::string& out, std::size_t row = 0) {
  std::array<double, 4> k{NAN, NAN, NAN, NAN};
  for (std::size_t q = 0; q < 4; ++q) {
    const std::string key = "        k" + std::to_string(q + 1) + ": [";
    const auto at = out.find(key);
    if (at == std::string::npos) continue;
    std::istringstream in(out.substr(at + key.size()));
    char comma = 0;
    for (std::size_t r = 0; r <= row; ++r) {
      if (r > 0) in >> comma;
      in >> k[q];
    }
  }
  return k;
}

/// The printed block from its "compensation:" line on (the comments before it are the fit's).
std::string printed_block(const std::string& out) {
  const auto at = out.find("compensation:\n");
  return at == std::string::npos ? std::string() : out.substr(at);
}

/// An experiment's config with its own compensation section (if any) replaced by `block`, the
/// URDF made absolute, written to dir; its path.
std::string with_compensation(const std::string& experiment, const std::string& block,
                              const std::string& dir) {
  std::istringstream in(
      read_file(std::string(TELEOP_SOURCE_DIR) + "/config/experiments/" + experiment + ".yaml"));
  std::string text;
  bool skipping = false;
  for (std::string line; std::getline(in, line);) {
    const bool top = !line.empty() && line[0] != ' ' && line[0] != '#';
    if (top) skipping = line == "compensation:";
    if (skipping) continue;
    const auto urdf = line.find("../../urdf/");
    if (urdf != std::string::npos) {
      line.replace(urdf, 11, std::string(TELEOP_SOURCE_DIR) + "/urdf/");
    }
    text += line + "\n";
  }
  const std::string path = dir + "/" + experiment + "-fitted.yaml";
  std::ofstream(path) << text << block;
  return path;
}

// A run with Eq. 8 applied (k_used) on an "arm" that keeps the share g_q of the command in each
// quadrant: the fit must give back 1/g_q − 1 (the command that makes it track), and a damped
// step k_used + L·(1/g_q − 1 − k_used), to the printed three decimals.
TEST(FitCompensation, RecoversKnownQuadrantGainsFromASyntheticLog) {
  const std::string dir = make_temp_dir();
  const std::string log = dir + "/synthetic.csv";
  constexpr std::array<double, 4> kUsed{1.9, 1.2, 1.3, 0.6};
  constexpr std::array<double, 4> kKept{0.4, 0.5, 0.45, 0.7};
  {
    std::ofstream f(log);
    f.precision(17);
    f << "time_s,state,reference_m,tool_target_x,tool_target_y,tool_target_z,"
         "actuated_x,actuated_y,actuated_z,tool_true_x,tool_true_y,tool_true_z\n";
    double last = 0.0;
    for (int i = 0; i < 40000; ++i) {  // 40 s of a 5 mm sine at 0.5 rad/s along −z
      const double t = i * 0.001;
      const double x = 0.005 * std::sin(0.5 * t);
      const bool rising = x - last >= 0.0;
      const int q = x >= 0.0 ? (rising ? 0 : 2) : (rising ? 3 : 1);
      last = x;
      const double x_a = (1.0 + kUsed[static_cast<std::size_t>(q)]) * x;
      const double m = kKept[static_cast<std::size_t>(q)] * x_a;
      // X_s in tool_target, X_a in actuated (the column table's meanings), along −z.
      f << t << ",2," << x << ",0.1,0," << 0.2 - x << ",0.1,0," << 0.2 - x_a << ",0.1,0," << 0.2 - m
        << "\n";
    }
  }
  const ToolRun r = run_tool(log);
  const ToolRun half = run_tool(log + " --damping 0.5");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("compensation:\n  mode: static\n  axes:\n    z:\n      enabled: true\n"
                       "      sign: -1\n      table:\n        amplitude_m: [0.005]\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("k used by the run [1.900, 1.200, 1.300, 0.600]"), std::string::npos)
      << r.out;
  const auto k = printed_k(r.out);
  const auto kh = printed_k(half.out);
  for (std::size_t q = 0; q < 4; ++q) {
    const double tracking = 1.0 / kKept[q] - 1.0;
    EXPECT_NEAR(k[q], tracking, 1e-3) << q;
    EXPECT_NEAR(kh[q], kUsed[q] + 0.5 * (tracking - kUsed[q]), 1e-3) << q;
  }
}

// The plant before the shapes' re-fit (issue 20): its uncompensated loop straddles the contact
// zero, which Eq. 8's fit through the zero needs. The re-fitted plant's slack lets the encoder's
// spring push the tool back past the start once it moves, so its uncompensated loop lies below
// the zero and the fit refuses it ("the arm moved against the command", docs/plant.md); these
// tests are of the tool, so they keep the plant it was written against.
std::vector<std::string> straddling_plant(std::vector<std::string> args) {
  for (const char* set :
       {"hardware.plant.tendon.stiffness_Nm_per_rad=[44.8,44.8,44.8,44.8,44.8,44.8]",
        "hardware.plant.tendon.load_play_rad_per_Nm=[0.075,0.075,0.075,0.075,0.075,0.075]",
        "hardware.plant.tendon.narrow_play_share=[0.3,0.3,0.3,0.3,0.3,0.3]",
        "hardware.plant.tendon.deadband_rad=[0.004,0.004,0.004,0.004,0.004,0.004]",
        "hardware.plant.environment.stiffness_N_per_m=1600",
        "hardware.plant.environment.preload_N=24"}) {
    args.emplace_back("--set");
    args.emplace_back(set);
  }
  return args;
}

TEST(FitCompensation, FitsThePlantsUncompensatedRunInTableIIsOrder) {
  const std::string dir = make_temp_dir();
  const std::string log = dir + "/run.csv";
  // The plant's quadrants with the servo's own loop: the experiment's velocity loop of Fig. 3
  // lags the motors by about 0.5 s, which moves loss between the quadrants of Eq. 8 (the fit
  // then gives k3 4.92 < k2 5.73; docs/plant.md).
  const RunResult run = run_teleopd(straddling_plant(
      {"--config", std::string(TELEOP_SOURCE_DIR) + "/config/experiments/tracking-5mm.yaml",
       "--fast", "--duration", "38", "--log", log, "--set",
       "hardware.plant.motor_loop.mode=position"}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const ToolRun full = run_tool(log);
  const ToolRun damped = run_tool(log + " --damping 0.1");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(full.exit_code, 0) << full.out;
  ASSERT_EQ(damped.exit_code, 0) << damped.out;
  const auto k = printed_k(full.out);
  // The paper's order: pressing in loses most (k1), then leaving the top (k3), then the return
  // stroke (k2), least coming back toward the zero (k4).
  EXPECT_GT(k[0], k[2]);
  EXPECT_GT(k[2], k[1]);
  EXPECT_GT(k[1], k[3]);
  EXPECT_GT(k[3], 0.0);
  // An uncompensated run used k = 0, so the damped step is a tenth of the full one.
  const auto kd = printed_k(damped.out);
  for (std::size_t q = 0; q < 4; ++q) EXPECT_NEAR(kd[q], 0.1 * k[q], 2e-3) << q;
}

// The two faults: on a compensated run the fit read X_a from tool_target (X_s) and
// said the run used k = 0; and its block did not load. Now it reads the run's own k back
// (Table II's 5 mm row; k3, k4 a little above it where X_c's switch is slewed) and the printed
// block, put in place of the experiment's compensation section, passes --check-config as
// printed, with the printed k in force.
TEST(FitCompensation, ReadsACompensatedRunsKAndItsBlockLoadsAsPrinted) {
  const std::string dir = make_temp_dir();
  const std::string log = dir + "/comp.csv";
  const RunResult run = run_teleopd(
      {"--config", std::string(TELEOP_SOURCE_DIR) + "/config/experiments/tracking-5mm-comp.yaml",
       "--fast", "--duration", "38", "--log", log});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const ToolRun fit = run_tool(log + " --damping 0.5");
  ASSERT_EQ(fit.exit_code, 0) << fit.out;
  const auto used_at = fit.out.find("k used by the run [");
  ASSERT_NE(used_at, std::string::npos) << fit.out;
  std::istringstream used_in(fit.out.substr(used_at + 19));
  std::array<double, 4> used{};
  char comma = 0;
  used_in >> used[0] >> comma >> used[1] >> comma >> used[2] >> comma >> used[3];
  constexpr std::array<double, 4> kTableII5mm{1.90, 1.20, 1.30, 0.60};
  constexpr double kSlewedShare = 0.05;  // the slewed k switch moves k3, k4 by < 0.05
  for (std::size_t q = 0; q < 4; ++q) EXPECT_NEAR(used[q], kTableII5mm[q], kSlewedShare) << q;

  const std::string config = with_compensation("tracking-5mm-comp", printed_block(fit.out), dir);
  const RunResult check = run_teleopd({"--config", config, "--check-config"});
  std::filesystem::remove_all(dir);
  ASSERT_EQ(check.exit_code, 0) << check.err << printed_block(fit.out);
  const auto k = printed_k(fit.out);
  const auto in_force = printed_k(check.out.substr(check.out.find("    z:\n")));
  for (std::size_t q = 0; q < 4; ++q) EXPECT_EQ(in_force[q], k[q]) << q << "\n" << check.out;
  EXPECT_NE(check.out.find("    x:\n      enabled: false\n"), std::string::npos) << check.out;
}

// Two runs give two rows (as many as the fit gives, up to 8), in amplitude order; the undamped
// fit of an uncompensated run (k1 above 20 on this plant, once refused by a bound of 10) loads.
TEST(FitCompensation, TwoRunsGiveATwoRowTableThatLoads) {
  const std::string dir = make_temp_dir();
  for (const char* amplitude : {"0.006", "0.005"}) {
    const RunResult run = run_teleopd(straddling_plant(
        {"--config", std::string(TELEOP_SOURCE_DIR) + "/config/experiments/tracking-5mm.yaml",
         "--fast", "--duration", "38", "--set", std::string("reference.amplitude_m=") + amplitude,
         "--log", dir + "/plain-" + amplitude + ".csv"}));
    ASSERT_EQ(run.exit_code, 0) << run.err;
  }
  const ToolRun fit = run_tool(dir + "/plain-0.006.csv " + dir + "/plain-0.005.csv");
  ASSERT_EQ(fit.exit_code, 0) << fit.out;
  EXPECT_NE(fit.out.find("        amplitude_m: [0.005, 0.006]\n"), std::string::npos) << fit.out;
  EXPECT_GT(printed_k(fit.out, 0)[0], 10.0);
  const std::string config = with_compensation("tracking-5mm-comp", printed_block(fit.out), dir);
  const RunResult check = run_teleopd({"--config", config, "--check-config"});
  // The same block on the uncompensated experiment, whose motors run at the highest profile:
  // refused, naming the boost, until the boost is off.
  const std::string highest = with_compensation("tracking-5mm", printed_block(fit.out), dir);
  const RunResult refused = run_teleopd({"--config", highest, "--check-config"});
  const RunResult boost_off = run_teleopd({"--config", highest, "--check-config", "--set",
                                           "compensation.reversal_boost.enabled=false"});
  std::filesystem::remove_all(dir);
  EXPECT_EQ(check.exit_code, 0) << check.err;
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("compensation.reversal_boost.enabled: the boost cannot act"),
            std::string::npos)
      << refused.err;
  EXPECT_EQ(boost_off.exit_code, 0) << boost_off.err;
}

TEST(FitCompensation, BadInputIsOneLineNamingFileAndLine) {
  const std::string dir = make_temp_dir();
  const std::string log = dir + "/bad.csv";
  {
    std::ofstream f(log);
    f << "time_s,state,reference_m,tool_target_x,tool_target_y,tool_target_z,"
         "actuated_x,actuated_y,actuated_z,tool_true_x,tool_true_y,tool_true_z\n"
         "0,2,0,0,0,0,0,0,0,0,0,0\n0.001,2,abc,0,0,0,0,0,0,0,0,0\n";
  }
  const ToolRun bad = run_tool(log);
  const ToolRun missing = run_tool(dir + "/none.csv");
  std::filesystem::remove_all(dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("bad.csv:3: "), std::string::npos) << bad.out;
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.out.find("none.csv"), std::string::npos) << missing.out;
}

}  // namespace
}  // namespace teleop::e2e
