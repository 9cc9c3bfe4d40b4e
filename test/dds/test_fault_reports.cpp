// A fault as the operator meets it on the bench: teleopd through the real drivers against
// rig-sim (motors on a pty, the Net F/T on 127.0.0.1), DDS on loopback. An overload on ID 2 is
// named with its ID, joint and bits in rt/diagnostics, `teleopctl status` and the run summary
// (text and JSON), the same text everywhere; a Net F/T that reboots mid-run faults, and
// `teleopctl clear` takes its restarted sequence up so that `start` follows again.

#include <csignal>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include <teleop/io/dds/client/topic_echo.hpp>

#include "../e2e/rig_sim_process.hpp"
#include "dds_peer.hpp"

namespace teleop::test {
namespace {

using namespace std::chrono_literals;

class FaultReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = e2e::make_temp_dir();
    rig = std::make_unique<e2e::RigSimProcess>(dir);
  }
  void TearDown() override {
    daemon.reset();
    std::filesystem::remove_all(dir);
  }

  // teleopd against the rig, with DDS on the test's domain, for duration_s. extra: --set pairs
  // of the test.
  void start_daemon(const std::vector<std::string>& extra, const std::string& duration_s = "60") {
    std::vector<std::string> args = rig->daemon_args();
    const std::vector<std::string> dds{"--set", "dds.enabled=true", "--set",
                                       "dds.domain=" + std::to_string(test_domain()), "--set",
                                       "dds.config_file=" + loopback_config(), "--set",
                                       "dds.telemetry_rate_hz=100", "--set", "loop.realtime=off",
                                       // a reply held up by the shared machine is no fault here
                                       "--set", "hardware.motors.reply_margin_s=0.5", "--duration",
                                       duration_s, "--summary-json", dir + "/s.json"};
    args.insert(args.end(), dds.begin(), dds.end());
    args.insert(args.end(), extra.begin(), extra.end());
    daemon = std::make_unique<e2e::Process>(args);
  }

  // The newest diagnostics that satisfy pred, within the timeout.
  std::optional<io::dds::DiagnosticsSnapshot> status_when(
      const std::function<bool(const io::dds::DiagnosticsSnapshot&)>& pred,
      std::chrono::milliseconds timeout = 30s) {
    return test::status_when(diagnostics, pred, timeout);
  }

  static e2e::RunResult teleopctl(const std::vector<std::string>& args) {
    e2e::Process ctl(teleopctl_args(args, 5.0), {}, teleopctl_path());
    return ctl.wait(30.0);
  }

  io::dds::Participant participant{test_options()};
  io::dds::DiagnosticsReader diagnostics{participant};
  std::string dir;
  std::unique_ptr<e2e::RigSimProcess> rig;
  std::unique_ptr<e2e::Process> daemon;
};

TEST_F(FaultReportTest, AnOverloadOnId2IsNamedTheSameEverywhereTheFaultShows) {
  ASSERT_FALSE(rig->start({"--latency", "0.0001:0.0003", "--fault", "hw-error:id=2,bits=0x20,at=3"})
                   .empty());
  start_daemon({"--set", "safety.max_consecutive_hw_errors=1000000"});  // only the alert faults
  const auto faulted = status_when([](const auto& s) { return s.message == "fault"; }, 60s);
  ASSERT_TRUE(faulted) << "no fault in rt/diagnostics";
  const std::string text = faulted->value("fault");
  EXPECT_EQ(text.rfind("motor_alert: motor ID 2 (joint 2): hardware error overload (0x20)", 0), 0U)
      << text;
  EXPECT_EQ(faulted->value("last_fault"), "motor_alert");

  const e2e::RunResult status = teleopctl({"status", "--once"});
  EXPECT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find("faults 1 (" + text + ")"), std::string::npos) << status.out;
  // The reference master sends no rejection count: the line has no label without a value.
  EXPECT_EQ(status.out.find("rejected  "), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("s | force "), std::string::npos) << status.out;

  daemon->signal(SIGINT);  // as systemctl stop does: the run still ends in the standing fault
  const e2e::RunResult r = daemon->wait(30.0);
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  const e2e::Json s = e2e::parse_json(e2e::read_file(dir + "/s.json"));
  ASSERT_EQ(s["faults"].items.size(), 1U) << r.out;
  EXPECT_EQ(s["faults"].items[0].text, text);
  EXPECT_NE(r.out.find("faults: " + text), std::string::npos) << r.out;
  rig->stop();
}

TEST_F(FaultReportTest, AnFtBoxThatRebootsFaultsAndClearTakesItUpAgain) {
  ASSERT_FALSE(
      rig->start({"--latency", "0.0001:0.0003", "--fault", "ft-reboot:at=3,for=0.5"}).empty());
  start_daemon({});
  const auto faulted = status_when([](const auto& s) { return s.message == "fault"; }, 60s);
  ASSERT_TRUE(faulted) << "the box's silence did not fault";
  const std::string text = faulted->value("fault");
  EXPECT_EQ(text.rfind("ft_read: no record, ", 0), 0U) << text;

  // While the box is still starting, recover() finds no record and the clear is refused; once
  // it is up its new count (from 1) is taken up and the clear goes through.
  e2e::RunResult clear;
  for (int attempt = 0; attempt < 20; ++attempt) {
    clear = teleopctl({"clear"});
    if (clear.exit_code == 0) break;
    std::this_thread::sleep_for(250ms);
  }
  ASSERT_EQ(clear.exit_code, 0) << clear.out << clear.err;
  EXPECT_NE(clear.out.find("hardware recovered"), std::string::npos) << clear.out;
  const e2e::RunResult start = teleopctl({"start"});
  EXPECT_EQ(start.exit_code, 0) << start.out << start.err;
  const auto again = status_when([](const auto& s) { return s.message == "following"; }, 60s);
  ASSERT_TRUE(again) << "not following after clear and start";
  // And it stays so: the records after the reboot are not stale (the fault did not come back).
  std::this_thread::sleep_for(1s);
  const auto still = status_when([](const auto&) { return true; });
  ASSERT_TRUE(still);
  EXPECT_EQ(still->message, "following");
  EXPECT_EQ(still->value("fault_count"), "1");

  daemon->signal(SIGINT);
  const e2e::RunResult r = daemon->wait(30.0);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const e2e::Json s = e2e::parse_json(e2e::read_file(dir + "/s.json"));
  EXPECT_LT(s["ft"]["stale"].number, 10.0) << r.out;
  const e2e::Json rig_counts = rig->stop();
  EXPECT_EQ(rig_counts["ft"]["reboots"].number, 1.0);
}

}  // namespace
}  // namespace teleop::test
