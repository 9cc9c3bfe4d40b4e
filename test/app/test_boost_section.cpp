// The reversal boost's summary: boosts counted where a motor's bit rises while following, ticks
// while it is set; nothing counted outside following.

#include <string>

#include <gtest/gtest.h>

#include <teleop/app/report/boost_section.hpp>

namespace teleop::app {
namespace {

TEST(BoostCount, CountsEachMotorsBoostsAndTheirTicksWhileFollowing) {
  BoostCount c;
  c.add(0b000101, false);  // homing: not the experiment's
  c.add(0b000001, true);   // motor 1 begins (its bit rose when following began)
  c.add(0b000001, true);
  c.add(0b000000, true);
  c.add(0b100001, true);  // motor 1 again, motor 6 begins
  c.add(0b100000, false);
  c.add(0b100000, true);  // motor 6 once more: following stopped in between
  EXPECT_EQ(c.boosts()[0], 2U);
  EXPECT_EQ(c.ticks()[0], 3U);
  EXPECT_EQ(c.boosts()[5], 2U);
  EXPECT_EQ(c.ticks()[5], 2U);
  EXPECT_EQ(c.boosts()[2], 0U);
  const SummarySection s = boost_section(c);
  EXPECT_EQ(s.name, "reversal_boost");
  std::string compact;
  for (const char ch : s.json) {
    if (ch != ' ' && ch != '\n') compact += ch;
  }
  EXPECT_EQ(compact, "{\"boosts\":[2,0,0,0,0,2],\"boosted_ticks\":[3,0,0,0,0,2]}");
}

}  // namespace
}  // namespace teleop::app
