// The linear encoder's contact: a sample counts as off when the plunger's tip is ahead of the
// tool along the encoder's axis (the tool retracted past the plunger's end); stretches, the
// longest one and the furthest gap are counted only while following.

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include <teleop/app/report/contact_section.hpp>

namespace teleop::app {
namespace {

// The section's JSON without its layout, for finding a key and its value.
std::string compact(const std::string& json) {
  std::string out;
  for (const char ch : json) {
    if (ch != ' ' && ch != '\n') out += ch;
  }
  return out;
}

TEST(EncoderContact, CountsTheStretchesTheToolSpendsPastThePlungersEnd) {
  const Eigen::Vector3d n(0.0, 0.0, -1.0);  // pressing is −z
  EncoderContact c(2.0 * n);                // any length: the axis is normalised
  const Eigen::Vector3d tool(0.1, 0.2, 0.3);
  const auto past = [&](double gap_m) { return Eigen::Vector3d(tool + gap_m * n); };
  c.add(0.000, tool, past(0.002), false);  // homing: not counted
  c.add(0.001, tool, tool, true);          // touching
  c.add(0.002, tool, past(0.001), true);   // off: stretch 1 begins
  c.add(0.003, tool, past(0.003), true);
  c.add(0.004, tool, past(0.002), true);
  c.add(0.005, tool, past(-0.001), true);   // the tool pressed ahead of the tip: in contact
  c.add(0.006, tool, past(0.0005), true);   // stretch 2
  c.add(0.007, tool, past(0.0005), false);  // following stopped: the stretch ends there
  c.add(0.008, tool, past(0.0005), true);   // stretch 3
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.add(0.009, tool, Eigen::Vector3d::Constant(nan), true);  // no truth (real hardware): skipped
  EXPECT_EQ(c.samples(), 7U);
  EXPECT_EQ(c.off_samples(), 5U);
  EXPECT_EQ(c.stretches(), 3U);
  EXPECT_NEAR(c.longest_off_s(), 0.002, 1e-12);
  EXPECT_NEAR(c.furthest_past_m(), 0.003, 1e-12);
  const SummarySection s = contact_section(c);
  EXPECT_EQ(s.name, "encoder_contact");
  const std::string json = compact(s.json);
  EXPECT_NE(json.find("\"off_samples\":5"), std::string::npos) << json;
  EXPECT_NE(json.find("\"stretches\":3"), std::string::npos) << json;
  EXPECT_NE(s.text.find("3 times"), std::string::npos) << s.text;
}

TEST(EncoderContact, AToolThatNeverLeavesReportsNothingOff) {
  EncoderContact c(Eigen::Vector3d::UnitZ());
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p(0.0, 0.0, 0.001 * std::sin(0.01 * i));
    c.add(0.001 * i, p, p, true);
  }
  EXPECT_EQ(c.samples(), 1000U);
  EXPECT_EQ(c.off_samples(), 0U);
  EXPECT_EQ(c.stretches(), 0U);
  EXPECT_EQ(c.longest_off_s(), 0.0);
  const std::string json = compact(contact_section(c).json);
  EXPECT_NE(json.find("\"off_share\":0,"), std::string::npos) << json;
}

}  // namespace
}  // namespace teleop::app
