#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/io/telemetry_columns.hpp>
#include <teleop/io/telemetry_log.hpp>

#include "../support/allocation_probe.hpp"

namespace teleop::io {
namespace {

// The process id in the name: these tests run twice at once under ctest -j (the plain and the
// TSan copy), and a shared file made one copy read the other's rows.
std::string temp_path(const std::string& name) {
  std::string path = ::testing::TempDir();
  path.append("teleop_telemetry_").append(std::to_string(::getpid())).append("_");
  return path.append(name).append(".csv");
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
  return fields;
}

TelemetrySample random_sample(std::mt19937_64& rng, std::uint64_t tick) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  auto value = [&] { return std::ldexp(unit(rng), exponent(rng)); };  // 1e-90 .. 1e90
  TelemetrySample s;
  s.tick = tick;
  s.time_s = static_cast<double>(tick) / 1000.0;
  s.state = static_cast<std::uint8_t>(tick % 5);
  s.controller_status = 255;
  s.ik_status = static_cast<std::uint8_t>(tick % 3);
  s.reference_m = value();
  for (int i = 0; i < kJointCount; ++i) {
    s.q_target_rad[i] = value();
    s.motor_goal_rad[i] = value();
    s.motor_position_rad[i] = value();
    s.q_measured_rad[i] = value();
    s.q_true_rad[i] = (tick % 2 == 0) ? value() : kNotMeasured;
  }
  for (int i = 0; i < 6; ++i) s.sensor_wrench[i] = value();
  s.base_p_tool_true_m = Eigen::Vector3d(value(), value(), std::numeric_limits<double>::min());
  s.base_p_tool_target_m = Eigen::Vector3d(value(), -0.0, 1e-310);  // denormal survives too
  s.environment_force_N = Eigen::Vector3d(value(), value(), std::numeric_limits<double>::max());
  s.compute_us = value();
  return s;
}

TEST(TelemetryColumns, HeaderIsThePinnedColumnList) {
  const std::string expected =
      "tick,time_s,state,controller_status,ik_status,reference_m,"
      "q_target_1,q_target_2,q_target_3,q_target_4,q_target_5,q_target_6,"
      "motor_goal_1,motor_goal_2,motor_goal_3,motor_goal_4,motor_goal_5,motor_goal_6,"
      "motor_position_1,motor_position_2,motor_position_3,motor_position_4,motor_position_5,"
      "motor_position_6,"
      "q_measured_1,q_measured_2,q_measured_3,q_measured_4,q_measured_5,q_measured_6,"
      "fx,fy,fz,tx,ty,tz,"
      "q_true_1,q_true_2,q_true_3,q_true_4,q_true_5,q_true_6,"
      "tool_true_x,tool_true_y,tool_true_z,plunger_true_x,plunger_true_y,plunger_true_z,"
      "tool_target_x,tool_target_y,tool_target_z,"
      "env_fx,env_fy,env_fz,"
      "master_x,master_y,master_z,master_rx,master_ry,master_rz,comp_x,comp_y,comp_z,"
      "imp_x,imp_y,imp_z,imp_rx,imp_ry,imp_rz,actuated_x,actuated_y,actuated_z,"
      "tool_fx,tool_fy,tool_fz,tool_tx,tool_ty,tool_tz,comp_case_x,comp_case_y,comp_case_z,"
      "boosting,mapping_flags,wrench_status,"
      "profile_velocity_1,profile_velocity_2,profile_velocity_3,profile_velocity_4,"
      "profile_velocity_5,profile_velocity_6,"
      "profile_acceleration_1,profile_acceleration_2,profile_acceleration_3,"
      "profile_acceleration_4,profile_acceleration_5,profile_acceleration_6,"
      "q_reference_1,q_reference_2,q_reference_3,q_reference_4,q_reference_5,q_reference_6,"
      "q_output_1,q_output_2,q_output_3,q_output_4,q_output_5,q_output_6,"
      "chi_1,chi_2,chi_3,chi_4,chi_5,chi_6,d_hat_1,d_hat_2,d_hat_3,d_hat_4,d_hat_5,d_hat_6,"
      "adaptive_active,reduced_speed,compute_us";
  EXPECT_EQ(telemetry_csv_header(), expected);
  EXPECT_EQ(telemetry_column_count(), 123U);
}

TEST(TelemetryColumns, RowTooSmallForBufferIsRefused) {
  char tiny[8];
  EXPECT_EQ(format_telemetry_row(TelemetrySample{}, tiny, sizeof(tiny)), 0U);
}

TEST(TelemetryLog, WritesHeaderAndOneRowPerSample) {
  const std::string path = temp_path("rows");
  constexpr std::uint64_t kSamples = 5000;
  {
    TelemetryLog log(path);
    log.start();
    TelemetrySample sample;
    for (std::uint64_t i = 0; i < kSamples; ++i) {
      sample.tick = i;
      ASSERT_TRUE(log.push(sample));  // below the ring's capacity: never full
    }
    log.stop_and_flush();
    EXPECT_EQ(log.samples_written(), kSamples);
    EXPECT_EQ(log.samples_dropped(), 0U);
  }
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), kSamples + 1);
  EXPECT_EQ(lines.front(), telemetry_csv_header());
  for (std::uint64_t i = 0; i < kSamples; ++i) {
    const auto fields = split(lines[i + 1]);
    ASSERT_EQ(fields.size(), telemetry_column_count());
    ASSERT_EQ(fields[0], std::to_string(i));
  }
  std::remove(path.c_str());
}

// Every value parses back to the same bits (NaN as NaN): the log is lossless.
TEST(TelemetryLog, ValuesRoundTripExactly) {
  const std::string path = temp_path("roundtrip");
  std::mt19937_64 rng(2024);
  std::vector<TelemetrySample> sent;
  for (std::uint64_t i = 0; i < 500; ++i) sent.push_back(random_sample(rng, i));
  {
    TelemetryLog log(path);
    log.start();
    for (const auto& s : sent) ASSERT_TRUE(log.push(s));
    log.stop_and_flush();
  }
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), sent.size() + 1);
  for (std::size_t row = 0; row < sent.size(); ++row) {
    const auto fields = split(lines[row + 1]);
    std::size_t column = 0;
    visit_telemetry_columns(sent[row], [&](const Prefixed& name, auto expected) {
      ASSERT_LT(column, fields.size());
      const std::string& text = fields[column++];
      if constexpr (std::is_same_v<decltype(expected), std::uint64_t>) {
        EXPECT_EQ(std::strtoull(text.c_str(), nullptr, 10), expected) << name.str();
      } else {
        const double parsed = std::strtod(text.c_str(), nullptr);
        if (std::isnan(expected)) {
          EXPECT_TRUE(std::isnan(parsed)) << name.str() << " " << text;
        } else {
          EXPECT_EQ(std::memcmp(&parsed, &expected, sizeof(double)), 0)
              << name.str() << " " << text << " vs " << expected;
        }
      }
    });
    EXPECT_EQ(column, fields.size());
  }
  std::remove(path.c_str());
}

// With no writer running the ring fills: pushes beyond its capacity are refused and counted,
// and what was queued is still written at stop.
TEST(TelemetryLog, FullRingDropsAndCounts) {
  const std::string path = temp_path("full");
  constexpr std::uint64_t kExtra = 100;
  TelemetryLog log(path);
  TelemetrySample sample;
  std::uint64_t accepted = 0;
  for (std::uint64_t i = 0; i < TelemetryLog::kRingCapacity + kExtra; ++i) {
    sample.tick = i;
    if (log.push(sample)) ++accepted;
  }
  EXPECT_EQ(accepted, TelemetryLog::kRingCapacity);
  EXPECT_EQ(log.samples_dropped(), kExtra);
  log.start();
  log.stop_and_flush();
  EXPECT_EQ(log.samples_written(), TelemetryLog::kRingCapacity);
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), TelemetryLog::kRingCapacity + 1);
  EXPECT_EQ(split(lines.back())[0],
            std::to_string(TelemetryLog::kRingCapacity - 1));  // oldest kept
  std::remove(path.c_str());
}

TEST(TelemetryLog, WaitPolicyKeepsEverySampleBeyondTheRingsCapacity) {
  // Four ring-fulls pushed faster than any writer drains them: simulated time loses nothing.
  constexpr std::uint64_t kSamples = 4 * TelemetryLog::kRingCapacity;
  std::uint64_t next = 0;
  bool in_order = true;
  TelemetryLog log(
      "", [&](const TelemetrySample& s) { in_order = in_order && s.tick == next++; },
      TelemetryLog::Overflow::kWait);
  log.start();
  TelemetrySample sample;
  for (std::uint64_t i = 0; i < kSamples; ++i) {
    sample.tick = i;
    EXPECT_TRUE(log.push(sample));
  }
  log.stop_and_flush();
  EXPECT_EQ(log.samples_dropped(), 0U);
  EXPECT_EQ(log.samples_written(), kSamples);
  EXPECT_EQ(next, kSamples);
  EXPECT_TRUE(in_order);
}

TEST(TelemetryLog, EmptyPathFeedsTheObserverOnly) {
  std::vector<std::uint64_t> seen;  // touched on the writer thread only until stop_and_flush()
  TelemetryLog log("", [&](const TelemetrySample& s) { seen.push_back(s.tick); });
  log.start();
  TelemetrySample sample;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    sample.tick = i;
    ASSERT_TRUE(log.push(sample));
  }
  log.stop_and_flush();
  EXPECT_EQ(log.samples_written(), 1000U);
  ASSERT_EQ(seen.size(), 1000U);
  for (std::uint64_t i = 0; i < 1000; ++i) ASSERT_EQ(seen[i], i);
}

TEST(TelemetryLog, UnopenablePathThrowsNamingIt) {
  const std::string path = ::testing::TempDir() + "no_such_dir_teleop/x.csv";
  try {
    TelemetryLog log(path);
    FAIL() << "expected a throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(TelemetryLog, PushDoesNotAllocate) {
  TelemetryLog log("");
  log.start();
  TelemetrySample sample;
  test::g_armed_allocations = 0;
  test::t_allocation_probe_armed = true;
  for (std::uint64_t i = 0; i < 20000; ++i) {  // beyond capacity, so the drop path runs too
    sample.tick = i;
    log.push(sample);
  }
  test::t_allocation_probe_armed = false;
  EXPECT_EQ(test::g_armed_allocations.load(), 0U);
  log.stop_and_flush();
  EXPECT_EQ(log.samples_written() + log.samples_dropped(), 20000U);
}

TEST(TelemetryLog, DestructorFlushes) {
  const std::string path = temp_path("dtor");
  {
    TelemetryLog log(path);
    log.start();
    TelemetrySample sample;
    sample.tick = 7;
    log.push(sample);
  }
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 2U);
  EXPECT_EQ(split(lines[1])[0], "7");
  std::remove(path.c_str());
}

}  // namespace
}  // namespace teleop::io
