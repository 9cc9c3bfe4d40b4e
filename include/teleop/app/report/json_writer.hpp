#pragma once
// A small JSON writer for the run summary: indented output, commas handled, doubles in their
// shortest round-trip form, NaN and infinities written as null.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace teleop::app {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  /// The key of the next value (inside an object).
  JsonWriter& key(std::string_view name);
  JsonWriter& value(double x);
  JsonWriter& value(std::uint64_t x);
  JsonWriter& value(std::int64_t x);
  JsonWriter& value(int x) { return value(static_cast<std::int64_t>(x)); }
  JsonWriter& value(bool x);
  JsonWriter& value(std::string_view s);
  JsonWriter& value(const char* s) { return value(std::string_view(s)); }
  JsonWriter& null();
  /// A complete JSON value written elsewhere (e.g. another component's summary section).
  JsonWriter& raw(std::string_view json);

  [[nodiscard]] const std::string& str() const noexcept { return out_; }

 private:
  void before_value();
  void open(char bracket);
  void close(char bracket);

  std::string out_;
  std::vector<bool> has_items_;  // per open container
  bool after_key_{false};
};

}  // namespace teleop::app
