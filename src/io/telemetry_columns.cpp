#include <charconv>
#include <cstring>
#include <system_error>

#include <teleop/io/telemetry_columns.hpp>

namespace teleop::io {

std::string telemetry_csv_header() {
  std::string header;
  visit_telemetry_columns(TelemetrySample{}, [&](const Prefixed& name, auto) {
    if (!header.empty()) header += ',';
    header += name.str();
  });
  return header;
}

std::size_t telemetry_column_count() {
  std::size_t count = 0;
  visit_telemetry_columns(TelemetrySample{}, [&](const Prefixed&, auto) { ++count; });
  return count;
}

std::size_t format_telemetry_row(const TelemetrySample& sample, char* out,
                                 std::size_t cap) noexcept {
  char* cursor = out;
  char* const end = out + cap;
  bool ok = true;
  bool first = true;
  visit_telemetry_columns(sample, [&](const Prefixed&, auto value) {
    if (!ok) return;
    if (!first) {
      if (cursor == end) {
        ok = false;
        return;
      }
      *cursor++ = ',';
    }
    first = false;
    // Shortest decimal that parses back to the same double (or integer): nan/inf as such.
    const auto result = std::to_chars(cursor, end, value);
    if (result.ec != std::errc{}) {
      ok = false;
      return;
    }
    cursor = result.ptr;
  });
  if (!ok || cursor == end) return 0;
  *cursor++ = '\n';
  return static_cast<std::size_t>(cursor - out);
}

}  // namespace teleop::io
