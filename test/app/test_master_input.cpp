// The replay CSV reader and the pipeline's cross-key checks: bad input fails at start-up with one
// line naming the file, the line and the key.

#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <teleop/app/config/replay_file.hpp>
#include <teleop/app/config/validate.hpp>
#include <teleop/app/runtime/master_input.hpp>

namespace teleop::app {
namespace {

std::string error_of(const std::string& csv) {
  std::istringstream in(csv);
  try {
    (void)read_replay_csv(in, "rec.csv");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ReplayCsv, ReadsPosesClutchAndButtons) {
  std::istringstream in(
      "# a recording\n"
      "time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch,buttons\n"
      "0,0.1,0,0,0,0,0,1,0,0\n"
      "0.5,0.2,0,0,0,0,0.7071067811865476,0.7071067811865476,1,5\n"
      "0.7,0.2,0,0,0,0,0,1,0,6\n");
  const auto s = read_replay_csv(in, "rec.csv");
  ASSERT_EQ(s.size(), 3U);
  // The enable (deadman) button is bit 1 of the buttons: released in 0 and 5, pressed in 6.
  EXPECT_FALSE(s[0].enabled);
  EXPECT_FALSE(s[1].enabled);
  EXPECT_TRUE(s[2].enabled);
  EXPECT_EQ(s[1].stamp_s, 0.5);
  EXPECT_EQ(s[1].pose.translation().x(), 0.2);
  EXPECT_NEAR(Eigen::AngleAxisd(s[1].pose.linear()).angle(), M_PI / 2.0, 1e-12);
  EXPECT_TRUE(s[1].clutch);
  EXPECT_EQ(s[1].buttons, 5U);
}

TEST(ReplayCsv, NamesTheFileLineAndKeyOfABadRow) {
  const std::string head = "time_s,x_m,y_m,z_m,qx,qy,qz,qw,clutch\n0,0,0,0,0,0,0,1,0\n";
  EXPECT_EQ(error_of(head + "0.1,0,0,0,0,0,0,1\n"),
            "rec.csv:3: master.replay.path: expected 9 or 10 columns (got 0.1,0,0,0,0,0,0,1)");
  EXPECT_EQ(error_of(head + "0.1,0,0,0,0,0,0,2,0\n"),
            "rec.csv:3: master.replay.path: quaternion is not unit (got 0.1,0,0,0,0,0,0,2,0)");
  EXPECT_EQ(error_of(head + "0,0,0,0,0,0,0,1,0\n"),
            "rec.csv:3: master.replay.path: time does not increase (got 0,0,0,0,0,0,0,1,0)");
  EXPECT_EQ(error_of(head + "0.1,x,0,0,0,0,0,1,0\n"),
            "rec.csv:3: master.replay.path: not a number (got x)");
  EXPECT_EQ(error_of("time_s\n"), "rec.csv: master.replay.path: no samples (got rec.csv)");
}

TEST(PipelineChecks, RefuseWhatNoStepCouldRun) {
  const std::string cfg = std::string(TELEOP_SOURCE_DIR) + "/config/experiments/tracking-5mm.yaml";
  // The adaptive law needs joint output encoders; with them every mode is accepted.
  for (const char* mode : {"adaptive", "both"}) {
    const std::vector<std::string> adaptive{std::string("compensation.mode=") + mode};
    EXPECT_THROW(check_pipeline(load_config(cfg, adaptive)), ConfigError);
    std::vector<std::string> encoders = adaptive;
    encoders.emplace_back("hardware.plant.output_encoder.enabled=true");
    encoders.emplace_back("hardware.plant.output_encoder.joints=true");
    encoders.emplace_back("controller.profile_velocity_rad_s=0.3");  // both: the boost can act
    EXPECT_NO_THROW(check_pipeline(load_config(cfg, encoders)));
    encoders.emplace_back("compensation.adaptive.chi_initial=3");  // outside [0.5, 2]
    EXPECT_THROW(check_pipeline(load_config(cfg, encoders)), ConfigError);
  }
  try {
    check_pipeline(load_config(cfg, std::vector<std::string>{"compensation.mode=adaptive"}));
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("needs joint output encoders"), std::string::npos);
  }
  // A real rig has no output encoder in this build.
  const std::string bench = std::string(TELEOP_SOURCE_DIR) + "/config/bench.yaml";
  EXPECT_THROW(
      check_pipeline(load_config(bench, std::vector<std::string>{"compensation.mode=adaptive"})),
      ConfigError);
  // Static compensation on the bench: its boost needs a finite normal profile (bench.yaml's is 0).
  EXPECT_THROW(
      check_pipeline(load_config(bench, std::vector<std::string>{"compensation.mode=static"})),
      ConfigError);
  EXPECT_NO_THROW(check_pipeline(
      load_config(bench, std::vector<std::string>{"compensation.mode=static",
                                                  "controller.profile_velocity_rad_s=0.3"})));
  // A joint-space drive needs the reference generator.
  const std::vector<std::string> joint_replay{"master.space=joint", "master.source=replay",
                                              "master.replay.path=x.csv"};
  EXPECT_THROW(check_pipeline(load_config(cfg, joint_replay)), ConfigError);
  const std::vector<std::string> table{"compensation.axes.z.table.amplitude_m=[0.006,0.005]"};
  EXPECT_THROW(check_pipeline(load_config(cfg, table)), ConfigError);
  const std::vector<std::string> replay{"master.source=replay"};
  EXPECT_THROW(check_pipeline(load_config(cfg, replay)), ConfigError);
  EXPECT_NO_THROW(check_pipeline(load_config(cfg)));
}

}  // namespace
}  // namespace teleop::app
