#include <cmath>

#include <teleop/app/config/config_visitor.hpp>

namespace teleop::app {

namespace {

constexpr double kTwo63 = 9223372036854775808.0;   // 2^63, exact as a double
constexpr double kTwo64 = 18446744073709551616.0;  // 2^64

// The smallest and largest integers in [min, max] (or (min, max] when exclusive), as doubles.
double lowest_integer(const Field& f) {
  return f.min_exclusive ? std::floor(f.min) + 1.0 : std::ceil(f.min);
}

}  // namespace

IntegerBounds<std::int64_t> signed_bounds(const Field& field) noexcept {
  constexpr auto kMin = std::numeric_limits<std::int64_t>::min();
  constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
  // Outside ±2^63 the type's own limit applies; inside, the doubles are exact integers.
  const auto clamp = [&](double x) {
    if (x <= -kTwo63) return kMin;
    if (x >= kTwo63) return kMax;
    return static_cast<std::int64_t>(x);
  };
  return {clamp(lowest_integer(field)), clamp(std::floor(field.max))};
}

IntegerBounds<std::uint64_t> unsigned_bounds(const Field& field) noexcept {
  constexpr auto kMax = std::numeric_limits<std::uint64_t>::max();
  const auto clamp = [&](double x) {
    if (x <= 0.0) return std::uint64_t{0};
    if (x >= kTwo64) return kMax;
    return static_cast<std::uint64_t>(x);
  };
  const double high = std::floor(field.max);
  // A field whose max is below zero allows nothing: min 1 > max 0 says so.
  return {high < 0.0 ? std::uint64_t{1} : clamp(lowest_integer(field)), clamp(high)};
}

}  // namespace teleop::app
