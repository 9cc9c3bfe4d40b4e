// The start-up check of the adaptive law's gains against the motors as configured: refused with
// one line at compensation.adaptive.k naming the value and the region's bound; the shipped
// default and the paper's experiments (their own motors) pass.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/app/config/adaptive_stability_check.hpp>
#include <teleop/app/config/config.hpp>
#include <teleop/app/config/config_error.hpp>
#include <teleop/app/runtime/master_input.hpp>
#include <teleop/app/config/validate.hpp>

namespace teleop::app {
namespace {

const std::string kTracking =
    std::string(TELEOP_SOURCE_DIR) + "/config/experiments/tracking-5mm.yaml";

std::vector<std::string> adaptive_on(std::vector<std::string> more = {}) {
  std::vector<std::string> s{"compensation.mode=adaptive",
                             "hardware.plant.output_encoder.enabled=true",
                             "hardware.plant.output_encoder.joints=true"};
  s.insert(s.end(), more.begin(), more.end());
  return s;
}

TEST(AdaptiveStabilityCheck, RefusesThePapersGainOnTheDynamixelsWithTheBound) {
  try {
    check_pipeline(load_config(kTracking, adaptive_on({"compensation.adaptive.k=15"})));
    FAIL() << "k = 15 on 80 rad/s² was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "compensation.adaptive.k");
    const std::string what = e.what();
    EXPECT_NE(what.find("rings on joint 1's motors (lag 0.01 s, 80 rad/s^2, ratio 2)"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("k + Dmax/eps = 17 is over the stability region's bound 4.36, so k <= "
                        "2.36"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("(got 15)"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

TEST(AdaptiveStabilityCheck, AcceptsThePapersGainOnFasterMotorsAndTheDefaultOnDynamixels) {
  EXPECT_NO_THROW(check_pipeline(load_config(
      kTracking,
      adaptive_on({"compensation.adaptive.k=15", "hardware.plant.max_acceleration_rad_s2=3000"}))));
  EXPECT_NO_THROW(check_pipeline(load_config(kTracking, adaptive_on())));
  for (const char* name : {"adaptive-1dof", "adaptive-1dof-reconfig", "adaptive-1dof-none"}) {
    const LoadedConfig c =
        load_config(std::string(TELEOP_SOURCE_DIR) + "/config/experiments/" + name + ".yaml");
    EXPECT_DOUBLE_EQ(c.config.compensation.adaptive.k, 15.0) << name;  // the paper's
    EXPECT_NO_THROW(check_pipeline(c)) << name;
  }
}

TEST(AdaptiveStabilityCheck, OnlyTheLawsJointsAndOnlyWithTheLawOn) {
  // The law off: any gain is just a number in the file.
  EXPECT_NO_THROW(check_adaptive_stability(
      load_config(kTracking, std::vector<std::string>{"compensation.adaptive.k=15"})));
  // On joint 1 alone, a ratio only joint 2 has does not count.
  EXPECT_NO_THROW(check_adaptive_stability(load_config(
      kTracking,
      adaptive_on({"compensation.adaptive.joints=[1,0,0,0,0,0]", "compensation.adaptive.k=2.2",
                   "transmission.ratio=[2,20,2,2,2,2]"}))));
  EXPECT_THROW(check_adaptive_stability(
                   load_config(kTracking, adaptive_on({"compensation.adaptive.k=2.2",
                                                       "transmission.ratio=[2,20,2,2,2,2]"}))),
               ConfigError);
}

}  // namespace
}  // namespace teleop::app
