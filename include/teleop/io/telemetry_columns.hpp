#pragma once
// The one place that defines the telemetry CSV columns: their names, their order and which
// sample field each one holds. The header, the rows and any reader all go through
// visit_telemetry_columns, so they cannot disagree. Add a column by adding one line here.

#include <cstddef>
#include <cstdint>
#include <string>

#include <teleop/io/telemetry_sample.hpp>

namespace teleop::io {

/// A column name as two static parts (no allocation on the writer's hot path).
struct Prefixed {
  const char* head;  ///< first part, never null
  const char* tail;  ///< appended part, or null
  [[nodiscard]] std::string str() const {
    return tail == nullptr ? head : std::string(head) + tail;
  }
};

/// Calls visit(name, value) for every column in order; value is std::uint64_t or double.
template <class Visitor>
void visit_telemetry_columns(const TelemetrySample& s, Visitor&& visit) {
  constexpr const char* kJoint[] = {"1", "2", "3", "4", "5", "6"};
  auto joints = [&](const char* prefix, const JointVector& v) {
    for (int i = 0; i < kJointCount; ++i) visit(Prefixed{prefix, kJoint[i]}, v[i]);
  };
  auto xyz = [&](const char* prefix, const Eigen::Vector3d& v) {
    visit(Prefixed{prefix, "x"}, v.x());
    visit(Prefixed{prefix, "y"}, v.y());
    visit(Prefixed{prefix, "z"}, v.z());
  };
  visit(Prefixed{"tick", nullptr}, s.tick);
  visit(Prefixed{"time_s", nullptr}, s.time_s);
  visit(Prefixed{"state", nullptr}, std::uint64_t{s.state});
  visit(Prefixed{"controller_status", nullptr}, std::uint64_t{s.controller_status});
  visit(Prefixed{"ik_status", nullptr}, std::uint64_t{s.ik_status});
  visit(Prefixed{"reference_m", nullptr}, s.reference_m);
  joints("q_target_", s.q_target_rad);
  joints("motor_goal_", s.motor_goal_rad);
  joints("motor_position_", s.motor_position_rad);
  joints("q_measured_", s.q_measured_rad);
  constexpr const char* kWrench[] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  for (int i = 0; i < 6; ++i) visit(Prefixed{kWrench[i], nullptr}, s.sensor_wrench[i]);
  joints("q_true_", s.q_true_rad);
  xyz("tool_true_", s.base_p_tool_true_m);
  xyz("plunger_true_", s.base_p_plunger_true_m);
  xyz("tool_target_", s.base_p_tool_target_m);
  xyz("env_f", s.environment_force_N);
  xyz("master_", s.master_p_m);
  xyz("master_r", s.master_r_rad);
  xyz("comp_", s.compensation_m);
  xyz("imp_", s.impedance.head<3>());
  xyz("imp_r", s.impedance.tail<3>());
  xyz("actuated_", s.base_p_tool_actuated_m);
  for (int i = 0; i < 6; ++i) visit(Prefixed{"tool_", kWrench[i]}, s.tool_wrench[i]);
  constexpr const char* kAxis[] = {"comp_case_x", "comp_case_y", "comp_case_z"};
  for (std::size_t i = 0; i < 3; ++i)
    visit(Prefixed{kAxis[i], nullptr}, std::uint64_t{s.compensation_case[i]});
  visit(Prefixed{"boosting", nullptr}, std::uint64_t{s.boosting});
  visit(Prefixed{"mapping_flags", nullptr}, std::uint64_t{s.mapping_flags});
  visit(Prefixed{"wrench_status", nullptr}, std::uint64_t{s.wrench_status});
  joints("profile_velocity_", s.profile_velocity_rad_s);
  joints("profile_acceleration_", s.profile_acceleration_rad_s2);
  joints("q_reference_", s.q_reference_rad);
  joints("q_output_", s.q_output_rad);
  joints("chi_", s.adaptive_chi);
  joints("d_hat_", s.adaptive_disturbance_rad);
  visit(Prefixed{"adaptive_active", nullptr}, std::uint64_t{s.adaptive_active});
  visit(Prefixed{"reduced_speed", nullptr}, std::uint64_t{s.reduced_speed});
  visit(Prefixed{"compute_us", nullptr}, s.compute_us);
}

/// The CSV header line, without the newline.
[[nodiscard]] std::string telemetry_csv_header();
/// Number of columns.
[[nodiscard]] std::size_t telemetry_column_count();
/// Writes one CSV row (with '\n') into out; returns the bytes written, 0 if cap is too small.
/// Numbers are shortest round-trip decimal (std::to_chars).
std::size_t format_telemetry_row(const TelemetrySample& sample, char* out,
                                 std::size_t cap) noexcept;

/// Bytes a row can need: generous bound (24 characters per column plus separators).
inline constexpr std::size_t kTelemetryRowMaxBytes = 4096;

}  // namespace teleop::io
