// `teleopctl master` as the master station of a teleopd (master.source: dds), both their own
// processes on the test's domain with the shipped loopback config: the slave's target follows the
// published sine on its axis and a replay's move, `teleopctl status --once` shows the daemon
// following a live master, the clutch holds the slave, with master.require_enable only the
// enable button lets it follow, and without a daemon or with a bad replay file teleopctl master
// says so and exits non-zero.

#include <algorithm>
#include <cmath>
#include <csignal>
#include <fstream>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "../e2e/run_teleopd.hpp"
#include "dds_peer.hpp"

namespace teleop::test {
namespace {

using namespace std::chrono_literals;

e2e::RunResult teleopctl(const std::vector<std::string>& args, double timeout_s = 5.0) {
  e2e::Process p(teleopctl_args(args, timeout_s), {}, teleopctl_path());
  return p.wait(60.0);
}

// The spread (max − min) of the target's position per axis while it is watched [m].
class TargetWatch {
 public:
  explicit TargetWatch(io::dds::Participant& p) : poses_(p, "rt/teleop/target_pose") {}
  bool update() {
    const auto p = newest_position(poses_);
    if (!p) return false;
    for (std::size_t i = 0; i < 3; ++i) {
      low_[i] = std::min(low_[i], (*p)[i]);
      high_[i] = std::max(high_[i], (*p)[i]);
    }
    last_ = *p;
    return true;
  }
  [[nodiscard]] double spread(std::size_t axis) const { return high_[axis] - low_[axis]; }
  [[nodiscard]] const std::array<double, 3>& last() const { return last_; }

 private:
  io::dds::TopicEcho poses_;
  std::array<double, 3> low_{kInf, kInf, kInf};
  std::array<double, 3> high_{-kInf, -kInf, -kInf};
  std::array<double, 3> last_{};
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

class TeleopctlMasterTest : public ::testing::Test {
 protected:
  explicit TeleopctlMasterTest(const std::vector<std::string>& daemon_args = dds_daemon_args())
      : daemon(daemon_args) {}

  io::dds::Participant participant{test_options()};
  std::unique_ptr<TargetWatch> target;
  e2e::Process daemon;

  void SetUp() override {
    // Following (homed) before the target is watched: homing moves it too.
    io::dds::DiagnosticsReader diagnostics(participant);
    ASSERT_TRUE(wait_until(
        [&] {
          const auto s = diagnostics.next(200ms);
          return s && s->message == "following";
        },
        30s));
    target = std::make_unique<TargetWatch>(participant);
    ASSERT_TRUE(wait_until([&] { return target->update(); }, 30s));
  }

  e2e::RunResult stop_daemon() {
    daemon.signal(SIGINT);
    return daemon.wait(30.0);
  }
};

TEST_F(TeleopctlMasterTest, TheTargetFollowsTheSineAndStatusShowsALiveMaster) {
  // A 2 mm sine at 0.25 Hz: 4 mm peak to peak on x, 3 mm/s at most (far inside the guards).
  e2e::Process master(teleopctl_args({"master", "--axis", "x", "--amplitude", "0.002",
                                      "--frequency", "0.25", "--duration", "100"},
                                     30.0),
                      {}, teleopctl_path());
  EXPECT_TRUE(wait_until(
      [&] {
        (void)target->update();
        return target->spread(0) > 0.003;
      },
      60s))
      << "the target's x spread " << target->spread(0) << " m for a 4 mm peak-to-peak master";
  EXPECT_LT(target->spread(1), 1e-4) << "y moved for a sine on x";
  EXPECT_LT(target->spread(2), 1e-4) << "z moved for a sine on x";
  EXPECT_LT(target->spread(0), 0.004 + 1e-4) << "the target moved more than the master";

  const e2e::RunResult status = teleopctl({"status", "--once"});
  EXPECT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find("state following | faults 0 |"), std::string::npos) << status.out;
  const auto age_at = status.out.find("master age ");
  ASSERT_NE(age_at, std::string::npos) << status.out;
  EXPECT_TRUE(std::isfinite(std::stod(status.out.substr(age_at + 11)))) << status.out;

  master.signal(SIGINT);
  const e2e::RunResult m = master.wait(30.0);
  EXPECT_EQ(m.exit_code, 0) << m.err;
  EXPECT_NE(m.out.find(" poses, 0 failed writes"), std::string::npos) << m.out;
  const e2e::RunResult d = stop_daemon();
  EXPECT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.out.find("faults: none"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("jump 0"), std::string::npos) << d.out;
  EXPECT_EQ(d.out.find("dds master: 0 poses"), std::string::npos) << d.out;
}

// 1 mm along y over 1 s, then still for 1 s: a replay CSV.
std::string write_ramp() {
  const std::string csv = e2e::make_temp_dir() + "/ramp.csv";
  std::ofstream out(csv);
  out << "time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch\n";
  for (int i = 0; i <= 200; ++i) {
    out << i * 0.01 << ",0.1," << 0.2 + 0.001 * std::min(1.0, i * 0.01) << ",0.3,0,0,0,1,0\n";
  }
  return csv;
}

TEST_F(TeleopctlMasterTest, AReplayMovesTheTargetByItsDisplacementAndTheClutchHolds) {
  const std::string csv = write_ramp();
  const double y0 = target->last()[1];
  const e2e::RunResult r = teleopctl({"master", "--replay", csv}, 30.0);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("sent 201 poses, 0 failed writes"), std::string::npos) << r.out;
  EXPECT_TRUE(wait_until([&] {
    return target->update() && std::abs(target->last()[1] - y0 - 0.001) < 1e-4;
  })) << "the target moved "
      << target->last()[1] - y0 << " m on y for a 1 mm replay";

  // The same move with the clutch held: the slave holds where it is.
  const double y1 = target->last()[1];
  const e2e::RunResult held = teleopctl({"master", "--replay", csv, "--clutch"}, 30.0);
  EXPECT_EQ(held.exit_code, 0) << held.err;
  ASSERT_TRUE(wait_until([&] { return target->update(); }));
  EXPECT_NEAR(target->last()[1], y1, 1e-5) << "the slave moved with the clutch held\n"
                                           << held.out << held.err;
  const e2e::RunResult d = stop_daemon();
  EXPECT_NE(d.out.find("faults: none"), std::string::npos) << d.out;
}

// master.require_enable: the master station's enable button (buttons[1]) is the deadman.
class RequiredEnableTest : public TeleopctlMasterTest {
 protected:
  static std::vector<std::string> enable_required() {
    std::vector<std::string> args = dds_daemon_args();
    args.insert(args.end() - 2, {"--set", "master.require_enable=true"});
    return args;
  }
  RequiredEnableTest() : TeleopctlMasterTest(enable_required()) {}
};

TEST_F(RequiredEnableTest, TheSlaveFollowsOnlyWithTheMastersEnablePressed) {
  const std::string csv = write_ramp();
  const double y0 = target->last()[1];
  const e2e::RunResult released = teleopctl({"master", "--replay", csv}, 30.0);
  EXPECT_EQ(released.exit_code, 0) << released.err;
  ASSERT_TRUE(wait_until([&] { return target->update(); }));
  EXPECT_NEAR(target->last()[1], y0, 1e-5) << "the slave moved without the enable pressed";

  const e2e::RunResult pressed = teleopctl({"master", "--replay", csv, "--enable"}, 30.0);
  EXPECT_EQ(pressed.exit_code, 0) << pressed.err;
  EXPECT_TRUE(wait_until([&] {
    return target->update() && std::abs(target->last()[1] - y0 - 0.001) < 1e-4;
  })) << "the target moved "
      << target->last()[1] - y0 << " m on y for a 1 mm replay with the enable pressed";
  const e2e::RunResult d = stop_daemon();
  EXPECT_NE(d.out.find("faults: none"), std::string::npos) << d.out;
}

TEST(TeleopctlMaster, WithoutADaemonOrWithABadReplayItSaysSoAndFails) {
  const e2e::RunResult alone = teleopctl({"master", "--duration", "1"}, 0.5);
  EXPECT_EQ(alone.exit_code, 3) << alone.out;
  EXPECT_NE(alone.err.find("no teleopd reads rt/teleop/master_pose"), std::string::npos)
      << alone.err;

  const std::string csv = e2e::make_temp_dir() + "/bad.csv";
  std::ofstream(csv) << "time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch\n0,0,0,0,0,0,0,1,0\n0.01,0,0\n";
  const e2e::RunResult bad = teleopctl({"master", "--replay", csv}, 0.5);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find(csv + ":3"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace teleop::test
