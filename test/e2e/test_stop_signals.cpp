// Every signal that would end teleopd runs its stop sequence, through the built binary: the exit
// code, a complete summary JSON naming the signal, and a log of whole rows, one per tick.

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "output_checks.hpp"

namespace teleop::e2e {
namespace {

const std::string kSimConfig = std::string(TELEOP_SOURCE_DIR) + "/config/sim.yaml";

struct Sent {
  int signo;
  std::string name;  ///< what the summary's stop_signal must say
};

std::vector<Sent> stop_signals() {
  std::vector<Sent> all{
      {SIGINT, "SIGINT"},
      {SIGTERM, "SIGTERM"},
      {SIGQUIT, "SIGQUIT"},
      {SIGUSR1, "SIGUSR1"},
      {SIGUSR2, "SIGUSR2"},
      {SIGALRM, "SIGALRM"},
      {SIGVTALRM, "SIGVTALRM"},
      {SIGPROF, "SIGPROF"},
      {SIGXCPU, "SIGXCPU"},
      {SIGPWR, "SIGPWR"},
      {SIGSTKFLT, "SIGSTKFLT"},
      {SIGIO, "SIGIO"},
      // Program-error signals sent by another process (kill): a request to stop, not a crash.
      {SIGSEGV, "SIGSEGV"},
      {SIGBUS, "SIGBUS"},
      {SIGFPE, "SIGFPE"},
      {SIGILL, "SIGILL"},
      {SIGTRAP, "SIGTRAP"},
      {SIGSYS, "SIGSYS"},
      {SIGABRT, "SIGABRT"},
  };
  for (const int offset : {0, 1, 5})
    all.push_back({SIGRTMIN + offset, "SIGRTMIN+" + std::to_string(offset)});
  all.push_back({SIGRTMAX, "SIGRTMIN+" + std::to_string(SIGRTMAX - SIGRTMIN)});
  return all;
}

constexpr const char* kFaultState = "3";  // the state column's value for fault (telemetry.md)

// Whether a whole row of the log (being written: a cut last row is left out) has the state given.
bool logged_state(const std::string& csv_path, const std::string& state) {
  const std::string csv = read_file(csv_path);
  const auto fields = [](const std::string& line) {
    std::vector<std::string> f;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) f.push_back(cell);
    return f;
  };
  std::size_t end = csv.find('\n');
  if (end == std::string::npos) return false;
  const std::vector<std::string> names = fields(csv.substr(0, end));
  const auto column =
      static_cast<std::size_t>(std::find(names.begin(), names.end(), "state") - names.begin());
  for (std::size_t start = end + 1; (end = csv.find('\n', start)) != std::string::npos;
       start = end + 1) {
    const std::vector<std::string> row = fields(csv.substr(start, end - start));
    if (column < row.size() && row[column] == state) return true;
  }
  return false;
}

class StopSignals : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = make_temp_dir(); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  [[nodiscard]] std::string file(const std::string& name) const { return dir_ + "/" + name; }
  [[nodiscard]] std::vector<std::string> run_args(const std::string& tag,
                                                  const std::string& duration) const {
    return {"--config",       kSimConfig,          "--duration", duration,
            "--set",          "loop.realtime=off", "--log",      file(tag + ".csv"),
            "--summary-json", file(tag + ".json")};
  }
  std::string dir_;
};

// All at once (they sleep most of each period), so the suite stays short.
TEST_F(StopSignals, EachStopSignalEndsTheRunWithTheStopSequence) {
  const std::vector<Sent> sent = stop_signals();
  std::vector<std::unique_ptr<Process>> runs;
  for (const Sent& s : sent) runs.push_back(std::make_unique<Process>(run_args(s.name, "0")));
  for (std::size_t i = 0; i < sent.size(); ++i) {
    ASSERT_TRUE(wait_for_first_row(file(sent[i].name + ".csv"))) << sent[i].name;
    runs[i]->signal(sent[i].signo);
  }
  for (std::size_t i = 0; i < sent.size(); ++i) {
    SCOPED_TRACE(sent[i].name);
    const RunResult r = runs[i]->wait(30.0);
    ASSERT_FALSE(r.timed_out);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const Json s = parse_summary(file(sent[i].name + ".json"));
    EXPECT_EQ(s["exit_code"].number, 0.0);
    EXPECT_EQ(s["state"].text, "stopping");
    EXPECT_EQ(s["stop_signal"].text, sent[i].name);
    EXPECT_GT(s["ticks"].number, 0.0);
    EXPECT_EQ(s["log"]["samples_written"].number, s["ticks"].number);  // flushed whole
    expect_log_accounts_for_every_tick(s, file(sent[i].name + ".csv"));
    EXPECT_NE(r.out.find("stopped by " + sent[i].name), std::string::npos) << r.out;
  }
}

// A supervisor (systemd, a script) reads the exit code: a fault latched before the stop signal
// must show there and in the summary, not the success of a clean stop. The encoder's push
// (about 0.5 N) over a force limit of 0.2 N latches force_limit once following begins.
TEST_F(StopSignals, AFaultLatchedBeforeSigtermEndsTheRunInThatFault) {
  std::vector<std::string> args = run_args("fault", "0");
  for (const char* set : {"safety.force_limit_N=0.2", "wrench.tare_samples=0",
                          "hardware.plant.environment.kind=linear_encoder",
                          "hardware.plant.environment.axis=[0, 0, -1]",
                          "hardware.plant.environment.stiffness_N_per_m=100",
                          "hardware.plant.environment.preload_N=1.5", "reference.waveform=hold"}) {
    args.emplace_back("--set");
    args.emplace_back(set);
  }
  Process run(args);
  // The fault latches a few ticks after following begins: wait until the log shows it.
  bool faulted = false;
  for (int i = 0; i < 3000 && !faulted; ++i) {
    faulted = logged_state(file("fault.csv"), kFaultState);
    if (!faulted) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(faulted) << "no fault in the log";
  run.signal(SIGTERM);
  const RunResult r = run.wait(30.0);
  ASSERT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  const Json s = parse_summary(file("fault.json"));
  EXPECT_EQ(s["exit_code"].number, 4.0);
  EXPECT_EQ(s["stop_signal"].text, "SIGTERM");
  ASSERT_EQ(s["faults"].items.size(), 1U) << r.out;
  EXPECT_EQ(s["faults"].items[0].text.rfind("force_limit", 0), 0U) << r.out;
  EXPECT_EQ(s["state"].text, "fault") << r.out;
  expect_log_accounts_for_every_tick(s, file("fault.csv"));
}

// SIGPIPE and SIGXFSZ are ignored: the write they report fails with EPIPE or EFBIG instead, and
// that is handled where it happens. Sent on their own, they do not shorten the run.
TEST_F(StopSignals, IgnoredSignalsLeaveTheRunToItsEnd) {
  const std::vector<Sent> sent{{SIGPIPE, "SIGPIPE"}, {SIGXFSZ, "SIGXFSZ"}};
  std::vector<std::unique_ptr<Process>> runs;
  for (const Sent& s : sent) runs.push_back(std::make_unique<Process>(run_args(s.name, "1")));
  for (std::size_t i = 0; i < sent.size(); ++i) {
    ASSERT_TRUE(wait_for_first_row(file(sent[i].name + ".csv"))) << sent[i].name;
    runs[i]->signal(sent[i].signo);
  }
  for (std::size_t i = 0; i < sent.size(); ++i) {
    SCOPED_TRACE(sent[i].name);
    const RunResult r = runs[i]->wait(30.0);
    ASSERT_FALSE(r.timed_out);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const Json s = parse_summary(file(sent[i].name + ".json"));
    EXPECT_EQ(s["ticks"].number, 1000.0);  // the whole --duration
    EXPECT_TRUE(s["stop_signal"].is_null());
    EXPECT_EQ(expect_whole_rows(file(sent[i].name + ".csv")), 1000U);
  }
}

}  // namespace
}  // namespace teleop::e2e
