#pragma once
// What every run must leave behind, however it ended: a summary JSON that parses and a telemetry
// log of whole rows (the header, then one full row per tick written, ticks in order).

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "mini_json.hpp"
#include "run_teleopd.hpp"

namespace teleop::e2e {

inline constexpr std::size_t kTelemetryColumns = 123;

/// Rows of the log at path (header excluded); a failed expectation for a half row, a row with
/// the wrong number of fields or a tick out of order.
inline std::size_t expect_whole_rows(const std::string& path) {
  const std::string csv = read_file(path);
  if (csv.empty()) return 0;
  EXPECT_EQ(csv.back(), '\n') << path << ": the last row is cut";
  EXPECT_EQ(csv.rfind("tick,time_s,", 0), 0U) << path << ": no header";
  std::size_t rows = 0;
  std::size_t start = csv.find('\n') + 1;
  while (start < csv.size()) {
    const std::size_t end = std::min(csv.find('\n', start), csv.size());
    const std::string row = csv.substr(start, end - start);
    const auto fields = static_cast<std::size_t>(std::count(row.begin(), row.end(), ',')) + 1;
    EXPECT_EQ(fields, kTelemetryColumns) << path << " row " << rows;
    EXPECT_EQ(row.substr(0, row.find(',')), std::to_string(rows)) << path << " row " << rows;
    ++rows;
    start = end + 1;
  }
  return rows;
}

/// The summary at path, parsed (an empty or partial file fails the test).
inline Json parse_summary(const std::string& path) {
  const std::string text = read_file(path);
  EXPECT_FALSE(text.empty()) << path << " is empty";
  return parse_json(text);
}

/// Every tick's sample is accounted for exactly once, and "written" is what the file holds.
inline void expect_log_accounts_for_every_tick(const Json& s, const std::string& csv) {
  const Json& log = s["log"];
  EXPECT_EQ(log["samples_written"].number, static_cast<double>(expect_whole_rows(csv)));
  EXPECT_EQ(log["samples_written"].number + log["samples_dropped"].number +
                log["samples_lost"].number + log["samples_cut"].number,
            s["ticks"].number);
}

/// Waits (without asserting any time) until the log at path holds a row: the loop is ticking.
inline bool wait_for_first_row(const std::string& path) {
  for (int i = 0; i < 4000; ++i) {
    const std::string csv = read_file(path);
    if (std::count(csv.begin(), csv.end(), '\n') >= 2) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace teleop::e2e
