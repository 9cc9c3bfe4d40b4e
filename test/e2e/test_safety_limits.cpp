// The safety limits through the built binary, as an operator could defeat them (issue 18): no
// filter or deadband setting hides the force limit, an impedance that cannot be discretised is
// refused naming its key, and a start refused at the hardware leaves a summary JSON that says so.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "encoder_contact.hpp"
#include "output_checks.hpp"

namespace teleop::e2e {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kBenchConfig = std::string(TELEOP_SOURCE_DIR) + "/config/bench.yaml";

// The encoder's steady push (about 0.5 N) over a force limit of 0.2 N.
std::string contact_yaml() {
  return encoder_contact_yaml("1000", "1000") + "safety:\n  force_limit_N: 0.2\n";
}

class SafetyLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir();
    std::ofstream(file("contact.yaml")) << contact_yaml();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  [[nodiscard]] std::string file(const std::string& name) const { return dir_ + "/" + name; }

  /// A 2 s --fast run of the contact with the --set pairs given; its summary.
  Json contact_run(const std::vector<std::string>& sets, RunResult& r) const {
    std::vector<std::string> args{"--config", file("contact.yaml"), "--fast",      "--duration",
                                  "2",        "--summary-json",     file("s.json")};
    for (const std::string& s : sets) {
      args.emplace_back("--set");
      args.push_back(s);
    }
    r = run_teleopd(args, 60.0);
    return parse_summary(file("s.json"));
  }

  std::string dir_;
};

// Main's code ran these to exit 0: a deadband of 1000 N or a corner of 1e-9 Hz zeroed the force
// the limit looked at, while the limit itself could only be lowered.
TEST_F(SafetyLimits, NoFilterOrDeadbandSettingHidesTheForceLimit) {
  for (const std::vector<std::string>& sets : std::vector<std::vector<std::string>>{
           {},
           {"wrench.force_deadband_N=1000"},
           {"wrench.cutoff_hz=1e-9"},
           {"wrench.force_deadband_N=1000", "wrench.cutoff_hz=1e-9"}}) {
    std::string shown;
    for (const std::string& s : sets) shown += s + " ";
    SCOPED_TRACE(shown);
    RunResult r;
    const Json s = contact_run(sets, r);
    EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
    ASSERT_EQ(s["faults"].items.size(), 1U) << r.out;
    EXPECT_THAT(s["faults"].items[0].text, StartsWith("force_limit")) << r.out;
    EXPECT_LT(s["ticks"].number, 2000.0);  // --fast ends at the fault
  }
}

// M = 1e-300 with K = 1e10 overflowed e^{AΔt}: main's code took it and faulted ik_failed on the
// first tick of contact. Now it is a config error naming the key, for --check-config and a run.
TEST_F(SafetyLimits, AnImpedanceThatCannotBeDiscretisedIsRefusedNamingItsKey) {
  const std::vector<std::string> sets{
      "--set", "impedance.mass=[1e-300, 1e-300, 1e-300, 1e-300, 1e-300, 1e-300]", "--set",
      "impedance.stiffness=[1e10, 1e10, 1e10, 1e10, 1e10, 1e10]"};
  for (const bool check : {true, false}) {
    SCOPED_TRACE(check ? "--check-config" : "run");
    std::vector<std::string> args{"--config", file("contact.yaml"), "--fast", "--duration", "1"};
    args.insert(args.end(), sets.begin(), sets.end());
    if (check) args.emplace_back("--check-config");
    const RunResult r = run_teleopd(args, 60.0);
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_THAT(r.err, StartsWith("--set: impedance.mass: "));
    EXPECT_THAT(r.err, HasSubstr("cannot be discretised"));
  }
}

// Main's code left the file it had opened (truncating it) empty when the motors' port was
// missing: a supervisor found 0 bytes, or, without the truncation, the last run's summary.
TEST_F(SafetyLimits, AStartRefusedAtTheHardwareWritesASummarySayingWhy) {
  std::ofstream(file("s.json")) << R"({"exit_code": 0, "state": "following"})";  // a stale one
  const RunResult r =
      run_teleopd({"--config", kBenchConfig, "--duration", "0.1", "--summary-json", file("s.json"),
                   "--set", "hardware.motors.port=" + file("no-such-tty")});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const Json s = parse_summary(file("s.json"));
  EXPECT_EQ(s["state"].text, "start_refused");
  EXPECT_EQ(s["exit_code"].number, 3.0);
  EXPECT_EQ(s["ticks"].number, 0.0);
  EXPECT_THAT(s["error"].text, StartsWith("hardware.motors.port: "));
  EXPECT_EQ(s["error"].text + "\n", r.err);  // the same line as on stderr
}

}  // namespace
}  // namespace teleop::e2e
