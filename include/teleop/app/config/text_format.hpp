#pragma once
// Number and string formatting shared by the config printer and the JSON writer: doubles in
// their shortest form that reads back to the same bits.

#include <charconv>
#include <string>

namespace teleop::app::detail {

inline std::string shortest(double value) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc{} ? std::string(buf, end) : std::string("nan");
}

/// value as a double-quoted string with JSON escapes (also valid YAML double-quoted style).
std::string quoted(const std::string& value);

}  // namespace teleop::app::detail
