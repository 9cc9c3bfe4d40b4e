#include <cstddef>
#include <stdexcept>
#include <string_view>

#include <teleop/core/controller_status.hpp>
#include <teleop/io/telemetry_columns.hpp>
#include <teleop/io/telemetry_reference.hpp>

namespace teleop::io {
namespace {

// `q_target_1..6`, `tool_true_x..z`: a common prefix and one-character suffixes in a run;
// anything else is listed name by name.
std::string column_names(const std::vector<std::string>& names) {
  if (names.size() == 1) return '`' + names.front() + '`';
  std::size_t prefix = names.front().size() - 1;
  bool compact = prefix > 1;
  for (std::size_t i = 0; compact && i < names.size(); ++i) {
    compact = names[i].size() == prefix + 1 &&
              names[i].compare(0, prefix, names.front(), 0, prefix) == 0 &&
              names[i][prefix] == names.front()[prefix] + static_cast<char>(i);
  }
  if (compact) return '`' + names.front() + ".." + names.back().substr(prefix) + '`';
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "`" : ", `") + name + '`';
  return out;
}

// The progress codes from core's own names, so a new value is documented with it.
const char* controller_status_meaning() {
  static const std::string text = [] {
    std::string t = "the controller step's result: its progress (";
    for (int p = 0; p < static_cast<int>(core::Progress::kRefused); ++p) {
      const char* name = core::to_string(static_cast<core::Progress>(p));
      if (std::string_view(name) == "unknown") continue;  // a fault's code
      if (p > 0) t += ", ";
      t += std::to_string(p);
      t += ' ';
      t += name;
    }
    return t + ") or, for a refused step, its fault's code ([faults](faults.md#the-faults))";
  }();
  return text.c_str();
}

std::vector<std::string> telemetry_column_names() {
  std::vector<std::string> names;
  visit_telemetry_columns(TelemetrySample{},
                          [&](const Prefixed& name, auto) { names.push_back(name.str()); });
  return names;
}

}  // namespace

const std::vector<TelemetryColumnGroup>& telemetry_column_groups() {
  static const std::vector<TelemetryColumnGroup> groups{
      {"tick", 1, "–", "tick number from 0"},
      {"time_s", 1, "s", "nominal tick time `tick / rate_hz`"},
      {"state", 1, "–",
       "the daemon state's enum value (0 init, 1 ready, 2 following, 3 fault, 4 stopping, "
       "5 homing, 6 jogging)"},
      {"controller_status", 1, "–", controller_status_meaning()},
      {"ik_status", 1, "–", "the IK's result (enum value)"},
      {"reference_m", 1, "m", "reference signal value"},
      {"q_target_1", 6, "rad",
       "joint targets sent to the transmission: the IK's (or the joint-space reference), with "
       "the adaptive law's command u where it ran"},
      {"motor_goal_1", 6, "rad", "motor goals γ sent"},
      {"motor_position_1", 6, "rad", "motor present positions γ′ (4096 ticks a turn)"},
      {"q_measured_1", 6, "rad", "joint angles from the motors through the transmission"},
      {"fx", 3, "N", "F/T force in `ft_sensor`"},
      {"tx", 3, "N·m", "F/T torque in `ft_sensor`"},
      {"q_true_1", 6, "rad", "simulated plant's ground truth: joints (`nan` on hardware)"},
      {"tool_true_x", 3, "m",
       "simulated plant's ground truth: tool position in `base_link` (`nan` on hardware)"},
      {"plunger_true_x", 3, "m",
       "simulated plant's linear encoder: what it reads, the tool while its plunger touches it "
       "and the plunger's end once the tool has retracted past it (`nan` on hardware)"},
      {"tool_target_x", 3, "m", "target tool position X_s in `base_link`"},
      {"env_fx", 3, "N", "simulated plant's ground truth: environment force (`nan` on hardware)"},
      {"master_x", 3, "m", "master sample X_m: position"},
      {"master_rx", 3, "rad", "master sample X_m: rotation vector"},
      {"comp_x", 3, "m", "cable compensation X_c (Eq. 8) in `base_link`"},
      {"imp_x", 3, "m", "impedance displacement X_f (Eq. 9) in `base_link`: translation"},
      {"imp_rx", 3, "rad", "impedance displacement X_f (Eq. 9) in `base_link`: rotation"},
      {"actuated_x", 3, "m", "actuated target X_a = X_s + X_c + X_f (what the IK solves for)"},
      {"tool_fx", 3, "N",
       "filtered force at `tool0`, in `tool0` (tared, gravity removed, low-passed, deadband)"},
      {"tool_tx", 3, "N·m", "filtered torque at `tool0`, in `tool0`"},
      {"comp_case_x", 3, "–", "Eq. 8's case (1 … 4: k1 … k4) per compensated axis"},
      {"boosting", 1, "–", "bit j: motor j on the reversal boost"},
      {"mapping_flags", 1, "–",
       "the mapping's flags: 1 following, 2 clutched, 4 re-anchored, 8 step-limited, "
       "16 workspace-limited, 32 disabled (the master's or the operator's enable off), "
       "64 joint-speed-limited (the controller shortened the joints' step to the guards)"},
      {"wrench_status", 1, "–", "the wrench filter's state (0 idle, 1 taring, 2 ok, 3 invalid)"},
      {"profile_velocity_1", 6, "rad/s", "profile velocity sent (0 = the motor's highest)"},
      {"profile_acceleration_1", 6, "rad/s²",
       "profile acceleration sent (0 = the motor's highest)"},
      {"q_reference_1", 6, "rad",
       "y_r: the joint targets before the adaptive law (the IK's result, or the joint-space "
       "reference)"},
      {"q_output_1", 6, "rad",
       "y: the output encoder's joint angles the law closes its loop on (`nan` without one)"},
      {"chi_1", 6, "–", "the adaptive law's estimate χ̂ (≈ 1/c) per joint"},
      {"d_hat_1", 6, "rad", "the adaptive law's estimate D̂ (the backlash bound) per joint"},
      {"adaptive_active", 1, "–",
       "bit j: the law set joint j's target this tick (not set: mode, mask, or no valid "
       "reading)"},
      {"reduced_speed", 1, "–",
       "bit 0: the reduced-speed mode is on; bit 1: a cap shortened this tick's goal"},
      {"compute_us", 1, "µs",
       "tick compute time (a timing column: excluded from reproducibility checks)"},
  };
  return groups;
}

std::string telemetry_reference_markdown(const std::vector<TelemetryColumnGroup>& groups,
                                         const std::vector<std::string>& columns) {
  std::string out =
      "| column(s) | unit | meaning |\n"
      "|---|---|---|\n";
  std::size_t next = 0;
  for (const TelemetryColumnGroup& group : groups) {
    if (next >= columns.size() || columns[next] != group.first ||
        columns.size() - next < group.count) {
      throw std::logic_error(
          next < columns.size()
              ? "telemetry column '" + columns[next] + "' is not described (the next group is '" +
                    group.first + "', " + std::to_string(group.count) + " columns)"
              : std::string("telemetry group '") + group.first + "' names no column");
    }
    const std::vector<std::string> names(
        columns.begin() + static_cast<std::ptrdiff_t>(next),
        columns.begin() + static_cast<std::ptrdiff_t>(next + group.count));
    next += group.count;
    out += "| " + column_names(names) + " | " + group.unit + " | " + group.meaning + " |\n";
  }
  if (next != columns.size()) {
    throw std::logic_error("telemetry column '" + columns[next] + "' is not described");
  }
  return out;
}

std::string telemetry_reference_markdown() {
  return telemetry_reference_markdown(telemetry_column_groups(), telemetry_column_names());
}

}  // namespace teleop::io
