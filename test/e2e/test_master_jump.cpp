// A replayed master through the whole daemon.
// - A master that jumps: a recording that stands still, then jumps 0.5 mm and later 5 mm along x
//   (as a network master's sample after a gap does). The slave follows each jump at the joints'
//   guarded speed and settles on it: no fault the controller caused itself (0.5 mm in a tick was
//   joint_velocity_limit, 5 mm at the mapping's 2 mm a tick step_too_large).
// - The enable (deadman) button: with master.require_enable the slave holds while it is released
//   and re-anchors when it is pressed again; without the key the recording's button is ignored.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "mini_json.hpp"
#include "run_teleopd.hpp"
#include "telemetry_csv.hpp"

namespace teleop::e2e {
namespace {

const std::string kSimConfig = std::string(TELEOP_SOURCE_DIR) + "/config/sim.yaml";
constexpr double kFollowing = 2;             // State::kFollowing
constexpr unsigned kJointSpeedLimited = 64;  // mapping_flags: the joints' step was shortened
constexpr double kTargetTol = 1e-9;          // [m] the mapping's sums

// 0 until 2 s, 0.5 mm from 2.001 s, 5.5 mm from 3.001 s, rows every 1 ms around the jumps.
void write_jumps(const std::string& path) {
  std::ofstream csv(path);
  csv << "time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch,buttons\n";
  const auto row = [&](double t, double x) { csv << t << ',' << x << ",0,0,0,0,0,1,0,2\n"; };
  row(0.0, 0.0);
  row(2.0, 0.0);
  row(2.001, 0.0005);
  row(3.0, 0.0005);
  row(3.001, 0.0055);
  row(10.0, 0.0055);
}

TEST(MasterJumpE2e, TheSlaveFollowsAJumpingMasterAtTheGuardedSpeedWithoutAFault) {
  const std::string dir = make_temp_dir();
  write_jumps(dir + "/jumps.csv");
  const RunResult r =
      run_teleopd({"--config", kSimConfig, "--fast", "--duration", "4", "--set",
                   "master.source=replay", "--set", "master.replay.path=" + dir + "/jumps.csv",
                   "--log", dir + "/run.csv", "--summary-json", dir + "/s.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json s = parse_json(read_file(dir + "/s.json"));
  EXPECT_EQ(s["state"].text, "following");
  EXPECT_EQ(s["faults"].items.size(), 0u) << read_file(dir + "/s.json");

  const Csv csv = read_csv(dir + "/run.csv");
  const std::size_t state = csv.column("state");
  const std::size_t flags = csv.column("mapping_flags");
  const std::size_t target_x = csv.column("tool_target_x");
  std::size_t first = 0;
  while (first < csv.rows.size() && csv.rows[first][state] != kFollowing) ++first;
  ASSERT_LT(first, csv.rows.size());
  int limited = 0;
  for (std::size_t i = first; i < csv.rows.size(); ++i) {
    if ((static_cast<unsigned>(csv.rows[i][flags]) & kJointSpeedLimited) != 0) ++limited;
  }
  EXPECT_GT(limited, 20) << "ticks of catching up";  // 5 mm is some 65 mrad of joint: ≥ 23 ticks
  // Settled: the target stands 5.5 mm along x from where following began, the joints' step no
  // longer shortened.
  const std::vector<double>& last = csv.rows.back();
  EXPECT_NEAR(last[target_x] - csv.rows[first][target_x], 0.0055, kTargetTol);
  EXPECT_EQ(static_cast<unsigned>(last[flags]) & kJointSpeedLimited, 0u);
  std::filesystem::remove_all(dir);
}

// A ramp of 1 mm/s along x; the enable button (bit 1) pressed except from 1.5 to 2.5 s.
void write_enable_ramp(const std::string& path) {
  std::ofstream csv(path);
  csv << "time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch,buttons\n";
  for (int ms = 0; ms <= 10000; ms += 100) {
    const double t = ms / 1000.0;
    csv << t << ',' << 0.001 * t << ",0,0,0,0,0,1,0," << (ms >= 1500 && ms < 2500 ? 0 : 2) << '\n';
  }
}

TEST(MasterEnableE2e, AReleasedEnableButtonHoldsTheSlaveWhenItIsRequired) {
  constexpr unsigned kDisabled = 32;      // mapping_flags: the enable is off, the target holds
  constexpr unsigned kReanchored = 4;     // mapping_flags: the anchors were taken this tick
  constexpr double kHeldTravelM = 0.001;  // 1 s of the 1 mm/s ramp with the button released
  constexpr double kRowTol = 2e-6;        // [m] the release and press fall between two ticks
  const std::string dir = make_temp_dir();
  write_enable_ramp(dir + "/ramp.csv");
  for (const bool required : {true, false}) {
    const std::string log = dir + (required ? "/required.csv" : "/ignored.csv");
    const RunResult r = run_teleopd(
        {"--config", kSimConfig, "--fast", "--duration", "4", "--set", "master.source=replay",
         "--set", "master.replay.path=" + dir + "/ramp.csv", "--set",
         std::string("master.require_enable=") + (required ? "true" : "false"), "--log", log});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Csv csv = read_csv(log);
    const std::size_t state = csv.column("state");
    const std::size_t flags = csv.column("mapping_flags");
    const std::size_t target_x = csv.column("tool_target_x");
    const std::size_t master_x = csv.column("master_x");
    // Following begins where the mapping first anchors (the state's first tick ends the homing).
    std::size_t first = 0;
    while (first < csv.rows.size() &&
           (csv.rows[first][state] != kFollowing ||
            (static_cast<unsigned>(csv.rows[first][flags]) & kReanchored) == 0)) {
      ++first;
    }
    ASSERT_LT(first, csv.rows.size());
    int disabled = 0;
    int reanchored = 0;
    double held_x = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = first; i < csv.rows.size(); ++i) {
      const auto f = static_cast<unsigned>(csv.rows[i][flags]);
      if ((f & kDisabled) != 0) {
        if (disabled == 0) held_x = csv.rows[i][target_x];
        ASSERT_EQ(csv.rows[i][target_x], held_x) << "tick " << i;  // held, bit for bit
        ++disabled;
      }
      if (i > first && (f & kReanchored) != 0) ++reanchored;
    }
    const std::vector<double>& last = csv.rows.back();
    const double master_travel = last[master_x] - csv.rows[first][master_x];
    const double slave_travel = last[target_x] - csv.rows[first][target_x];
    if (required) {
      EXPECT_NEAR(disabled, 1000, 2);  // the second the button was released
      EXPECT_EQ(reanchored, 1);        // pressed again: re-anchored once, no jump
      EXPECT_NEAR(slave_travel, master_travel - kHeldTravelM, kRowTol);
    } else {
      EXPECT_EQ(disabled, 0);
      EXPECT_EQ(reanchored, 0);
      EXPECT_NEAR(slave_travel, master_travel, kTargetTol);
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace teleop::e2e
