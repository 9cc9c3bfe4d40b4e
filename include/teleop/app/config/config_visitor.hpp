#pragma once
// How a config section is described: one visit function per section names every key with its
// type, range, unit and meaning, and that single description is used three ways — to read and
// validate YAML (unknown keys, types, ranges, finiteness, with FILE:LINE), to print the resolved
// config (--check-config), and to generate docs/configuration.md's reference. The defaults
// are the struct's member initialisers and live nowhere else.
//
// Adding a section (e.g. the simulated plant's):
//   1. In its own header, a struct with documented defaults, e.g. `struct PlantConfig {...}`,
//      and `void visit_plant(ConfigVisitor& v, PlantConfig& c);` in its own .cpp:
//        v.number("backlash_rad", c.backlash_rad, {.unit = "rad", .doc = "...", .min = 0.0});
//        v.section("environment", [&](ConfigVisitor& s) { ... });
//   2. Add the struct as a member of app::Config (config.hpp).
//   3. Call it from its parent: a top-level section from visit_config() (config.cpp), a nested
//      one from its parent's visit function (e.g. v.section("sim", ...) in config_hardware.cpp).
// Nothing else changes: reading, printing, --set and the reference table follow.

#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include <teleop/core/types.hpp>

namespace teleop::app {

inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();

/// Everything known about one key besides its name and value. Use designated initialisers.
struct Field {
  const char* unit{""};       ///< SI unit shown in comments and the reference ("" = none)
  const char* doc{""};        ///< one-line meaning for the reference
  bool required{false};       ///< the key must be present (there is no sensible default)
  double min{-kUnbounded};    ///< smallest allowed value (numbers, integers, list elements)
  double max{kUnbounded};     ///< largest allowed value (integers: also the type's own range)
  bool min_exclusive{false};  ///< min itself is not allowed (a strictly positive value)
  bool nonzero{false};        ///< zero is not allowed (e.g. a signed gear ratio)
  bool normalise{false};      ///< number lists: scaled to unit length (zero vector rejected)
  bool path{false};           ///< text: a file path, resolved against the config file's folder
  const char* absent{""};     ///< optional keys: what applies when the key is not given
  bool live{false};           ///< live-tunable: `set`/`reload` change it while the loop runs
};

class ConfigVisitor {
 public:
  virtual ~ConfigVisitor() = default;
  ConfigVisitor() = default;
  ConfigVisitor(const ConfigVisitor&) = delete;
  ConfigVisitor& operator=(const ConfigVisitor&) = delete;
  ConfigVisitor(ConfigVisitor&&) = delete;
  ConfigVisitor& operator=(ConfigVisitor&&) = delete;

  /// A finite real number.
  virtual void number(std::string_view key, double& value, const Field& field) = 0;
  /// A signed integer, parsed as int64 and checked against field's bounds (integer_bounds()),
  /// never truncated. Use the integer() helper below for narrower types.
  virtual void integer(std::string_view key, std::int64_t& value, const Field& field) = 0;
  /// An unsigned integer, parsed as uint64 and checked against field's bounds.
  virtual void unsigned_integer(std::string_view key, std::uint64_t& value, const Field& field) = 0;
  virtual void boolean(std::string_view key, bool& value, const Field& field) = 0;
  virtual void text(std::string_view key, std::string& value, const Field& field) = 0;
  /// One of names; index is the position in names.
  virtual void choice(std::string_view key, std::size_t& index, std::span<const char* const> names,
                      const Field& field) = 0;
  /// A list of exactly values.size() finite numbers.
  virtual void numbers(std::string_view key, std::span<double> values, const Field& field) = 0;
  /// A list of exactly values.size() finite numbers that may be left out: present says whether
  /// it is given (read: set from the YAML; values are only meaningful when present).
  virtual void optional_numbers(std::string_view key, std::span<double> values, bool& present,
                                const Field& field) = 0;
  /// A list of 1 … storage.size() finite numbers (a table's column, as long as a fit gives):
  /// count is how many are in use; the storage is fixed, so nothing grows at run time.
  virtual void number_list(std::string_view key, std::span<double> storage, std::size_t& count,
                           const Field& field) = 0;
  /// A list of exactly values.size() signed integers, each as integer().
  virtual void integers(std::string_view key, std::span<std::int64_t> values,
                        const Field& field) = 0;
  /// A nested mapping; an absent or empty one leaves every key at its default.
  virtual void section(std::string_view key, const std::function<void(ConfigVisitor&)>& body,
                       const Field& field = {}) = 0;
};

/// The integers a Field allows, in the 64-bit type of its sign (min_exclusive applied).
template <class T>
struct IntegerBounds {
  T min;  ///< smallest allowed value
  T max;  ///< largest allowed value
};
[[nodiscard]] IntegerBounds<std::int64_t> signed_bounds(const Field& field) noexcept;
[[nodiscard]] IntegerBounds<std::uint64_t> unsigned_bounds(const Field& field) noexcept;

/// field narrowed to T's own range, so that an integer key is read in its real type.
template <std::integral T>
[[nodiscard]] Field within_type(Field field) noexcept {
  if constexpr (sizeof(T) < sizeof(std::int64_t)) {  // T's limits are exact as doubles
    field.min = std::max(field.min, static_cast<double>(std::numeric_limits<T>::min()));
    field.max = std::min(field.max, static_cast<double>(std::numeric_limits<T>::max()));
  }
  return field;
}

/// An integer key of any integral type, read in that type's range: never truncated.
template <std::integral T>
void integer(ConfigVisitor& v, std::string_view key, T& value, const Field& field) {
  if constexpr (std::is_signed_v<T>) {
    std::int64_t wide = value;
    v.integer(key, wide, within_type<T>(field));
    value = static_cast<T>(wide);
  } else {
    std::uint64_t wide = value;
    v.unsigned_integer(key, wide, within_type<T>(field));
    value = static_cast<T>(wide);
  }
}

/// A fixed-size list of signed integers of any width, each read in its type's range.
template <std::signed_integral T, std::size_t N>
void integers(ConfigVisitor& v, std::string_view key, std::array<T, N>& values,
              const Field& field) {
  std::array<std::int64_t, N> wide{};
  std::copy(values.begin(), values.end(), wide.begin());
  v.integers(key, wide, within_type<T>(field));
  for (std::size_t i = 0; i < N; ++i) values[i] = static_cast<T>(wide[i]);
}

/// An enum read as one of its names: table pairs each name with its value.
template <class E, std::size_t N>
void choice(ConfigVisitor& v, std::string_view key, E& value,
            const std::array<std::pair<const char*, E>, N>& table, const Field& field) {
  std::array<const char*, N> names{};
  std::size_t index = 0;
  for (std::size_t i = 0; i < N; ++i) {
    names[i] = table[i].first;
    if (table[i].second == value) index = i;
  }
  v.choice(key, index, names, field);
  value = table[index].second;
}

/// The name of value in table ("?" when absent).
template <class E, std::size_t N>
const char* name_of(E value, const std::array<std::pair<const char*, E>, N>& table) {
  for (const auto& [name, e] : table) {
    if (e == value) return name;
  }
  return "?";
}

/// A fixed-size Eigen vector as a list of numbers.
template <int Rows>
void numbers(ConfigVisitor& v, std::string_view key, Eigen::Matrix<double, Rows, 1>& value,
             const Field& field) {
  v.numbers(key, std::span<double>(value.data(), static_cast<std::size_t>(Rows)), field);
}

/// An optional fixed-size Eigen vector: std::nullopt when the key is not given.
template <int Rows>
void numbers(ConfigVisitor& v, std::string_view key,
             std::optional<Eigen::Matrix<double, Rows, 1>>& value, const Field& field) {
  Eigen::Matrix<double, Rows, 1> values = value.value_or(Eigen::Matrix<double, Rows, 1>::Zero());
  bool present = value.has_value();
  v.optional_numbers(key, std::span<double>(values.data(), static_cast<std::size_t>(Rows)), present,
                     field);
  value = present ? std::optional(values) : std::nullopt;
}

}  // namespace teleop::app
