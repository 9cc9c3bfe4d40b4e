#pragma once
// One row of the fault matrix (docs/fault-matrix.md): a fault injected into a run of teleopd
// through the real drivers against rig-sim, and what reached the motors, read from rig-sim's
// wire record rather than from the daemon's counters. Each row's outcome is written to
// <bin>/fault_matrix/<id>.md, one table row, from which the document's table is generated.

#include <functional>
#include <string>
#include <vector>

#include "mini_json.hpp"
#include "run_teleopd.hpp"

namespace teleop::e2e {

/// What the daemon must do about the fault.
enum class Reaction {
  kHold,        ///< the fault latches; the goals hold; the run ends in `fault` (exit 4)
  kFollows,     ///< no fault: the run follows the reference to its end (exit 0)
  kTorqueOff,   ///< the stop sequence: hold, then torque off on every motor (exit 0)
  kRefused,     ///< the start is refused (exit 3): no goal reaches a motor
  kMasterHold,  ///< no fault: the master's watchdog holds the goals to the end (exit 0)
};

struct MatrixRow {
  std::string id;        ///< order in the table and the result's file name: "03-crc-burst"
  std::string name;      ///< the row as the issue names it
  std::string injected;  ///< how, as the table says
  Reaction expected{Reaction::kHold};
  std::string cause;  ///< the start of the fault's text ("" when none must stand)
};

/// How the row's run goes beyond rig-sim.yaml's defaults.
struct RowRun {
  std::vector<std::string> rig{};     ///< more rig-sim arguments (its faults)
  std::vector<std::string> daemon{};  ///< more teleopd arguments
  double duration_s{3.0};             ///< teleopd's --duration
  /// Done to the running teleopd once its log holds a row (a signal, a stall); may be empty.
  std::function<void(Process&)> during{};
  std::string log_dir{};  ///< where the log goes ("" = the row's folder)
  /// The log's disk fills: it ends at a whole row, the ticks after it counted as lost.
  bool log_fills{false};
  ChildSetup setup{};
};

/// What a row's run left: the summary, and whether each check held.
struct RowOutcome {
  RunResult run;
  Json summary;
  std::string seen;   ///< the reaction observed
  std::string cause;  ///< the fault's text up to "; since" ("none")
  std::string wire;   ///< "yes", or what reached a motor that must not have
  std::string hold;   ///< "yes", "n/a", or how the goal after the fault differs
  std::string log;    ///< "yes", or how the log falls short
};

/// Runs the row in dir (rig-sim, teleopd, the checks, the result file); the checks are gtest
/// expectations, so a failing row fails its test and shows in the table.
RowOutcome run_row(const MatrixRow& row, const RowRun& how, const std::string& dir);

[[nodiscard]] const char* to_string(Reaction r) noexcept;

}  // namespace teleop::e2e
