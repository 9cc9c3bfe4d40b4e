// A master that jumps, through the whole daemon: a replay recording that stands still, then
// jumps 0.5 mm and later 5 mm along x (as a network master's sample after a gap does). The slave
// follows each jump at the joints' guarded speed and settles on it: no fault the controller
// caused itself (0.5 mm in a tick was joint_velocity_limit, 5 mm at the mapping's 2 mm a tick
// step_too_large).

#include <cmath>
#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace teleop::e2e
