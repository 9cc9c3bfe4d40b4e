// The summary's JSON writer: structure, escapes, and doubles that read back bit for bit.

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <teleop/app/report/json_writer.hpp>

namespace teleop::app {
namespace {

TEST(JsonWriter, WritesNestedStructure) {
  JsonWriter w;
  w.begin_object();
  w.key("a").value(std::uint64_t{1});
  w.key("b").begin_array().value(true).null().end_array();
  w.key("c").begin_object().end_object();
  w.key("d").begin_array().end_array();
  w.end_object();
  EXPECT_EQ(w.str(),
            "{\n  \"a\": 1,\n  \"b\": [\n    true,\n    null\n  ],\n  \"c\": {},\n"
            "  \"d\": []\n}\n");
}

TEST(JsonWriter, NonFiniteIsNull) {
  JsonWriter w;
  w.begin_array();
  w.value(std::numeric_limits<double>::quiet_NaN());
  w.value(std::numeric_limits<double>::infinity());
  w.end_array();
  EXPECT_EQ(w.str(), "[\n  null,\n  null\n]\n");
}

TEST(JsonWriter, EscapesStrings) {
  JsonWriter w;
  w.begin_array().value("a\"b\\c\nd\x01").end_array();
  EXPECT_EQ(w.str(), "[\n  \"a\\\"b\\\\c\\nd\\u0001\"\n]\n");
}

TEST(JsonWriter, RawValueNestsAtTheCurrentDepth) {
  JsonWriter inner;
  inner.begin_object().key("x").value(1).end_object();
  JsonWriter w;
  w.begin_object().key("tracking").raw(inner.str()).end_object();
  EXPECT_EQ(w.str(), "{\n  \"tracking\": {\n    \"x\": 1\n  }\n}\n");
}

TEST(JsonWriter, DoublesRoundTripExactly) {
  std::mt19937_64 rng(20240601);  // seeded: the same cases every run
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 10000; ++i) {
    const double x = std::ldexp(mantissa(rng), exponent(rng));
    JsonWriter w;
    w.value(x);
    EXPECT_EQ(std::strtod(w.str().c_str(), nullptr), x) << w.str();
  }
}

}  // namespace
}  // namespace teleop::app
