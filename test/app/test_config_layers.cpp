// Several --config files laid in order: later keys win key by key, every error still names the
// file and the line of the key that is wrong, and a relative path follows the file that names it.

#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <teleop/app/config/config.hpp>

#include "../support/temp_dir.hpp"
#include "minimal_config.hpp"

namespace teleop::app {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

class ConfigLayers : public ::testing::Test {
 protected:
  // The base (test::kMinimalConfig, lines 1-8) and a second file in a folder of its own, so a
  // path resolved against the wrong file's folder names a different file.
  void SetUp() override {
    fs::create_directories(tmp_.path() / "rig");
    base_ = tmp_.write("base.yaml", app::test::kMinimalConfig);
  }
  std::string layer(const std::string& text) { return tmp_.write("rig/layer.yaml", text); }
  LoadedConfig load(const std::vector<std::string>& files,
                    const std::vector<std::string>& overrides = {}) {
    return load_config(files, overrides);
  }
  std::string error_of(const std::vector<std::string>& files,
                       const std::vector<std::string>& overrides = {}) {
    try {
      (void)load(files, overrides);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }

  teleop::test::TempDir tmp_{"teleop_layers_test_"};
  std::string base_;
};

TEST_F(ConfigLayers, ALaterFileOverridesKeyByKeyAndKeepsTheRest) {
  const std::string rig = layer(
      "loop:\n"
      "  rate_hz: 500\n"
      "hardware:\n"
      "  motors:\n"
      "    ids: [11, 12, 13, 14, 15, 16]\n");
  const Config c = load({base_, rig}).config;
  EXPECT_EQ(c.loop.rate_hz, 500.0);                        // overridden
  EXPECT_EQ(c.hardware.motors.driver, MotorDriver::kSim);  // the base's, beside the override
  EXPECT_EQ(c.hardware.ft.driver, FtDriver::kSim);         // a sibling section, untouched
  EXPECT_EQ(c.hardware.motors.ids[0], 11);                 // a list replaced whole
  EXPECT_EQ(c.hardware.motors.ids[5], 16);
  // In the other order the base wins: the order on the command line is the order of layers.
  EXPECT_EQ(load({rig, base_}).config.loop.rate_hz, 1000.0);
}

TEST_F(ConfigLayers, SetAppliesAfterEveryFile) {
  const std::string rig = layer("loop:\n  rate_hz: 500\n");
  EXPECT_EQ(load({base_, rig}, {"loop.rate_hz=250"}).config.loop.rate_hz, 250.0);
}

TEST_F(ConfigLayers, AnErrorNamesTheFileAndLineThatSetTheKey) {
  const std::string rig = layer(
      "# the rig's own values\n"  // 1
      "loop:\n"                   // 2
      "  rate_hz: -5\n");         // 3
  EXPECT_THAT(error_of({base_, rig}), StartsWith(rig + ":3: loop.rate_hz: must be at least"));
  // A key of the base that the layer leaves alone is still the base's.
  const std::string bad_base = tmp_.write("bad.yaml", std::string(app::test::kMinimalConfig) +
                                                          "controller:\n"                // 9
                                                          "  max_joint_step_rad: x\n");  // 10
  EXPECT_THAT(error_of({bad_base, layer("loop:\n  rate_hz: 500\n")}),
              StartsWith(bad_base + ":10: controller.max_joint_step_rad: expected a number"));
}

TEST_F(ConfigLayers, AnUnknownKeyInTheSecondFileIsNamedThere) {
  const std::string rig = layer("hardware:\n  motors:\n    bauds: 57600\n");
  EXPECT_THAT(error_of({base_, rig}),
              StartsWith(rig + ":3: hardware.motors.bauds: unknown key; did you mean baud?"));
}

TEST_F(ConfigLayers, ADuplicateKeyInOneFileIsAnErrorTheSameKeyInTwoFilesIsTheLayering) {
  const std::string twice = layer("loop:\n  rate_hz: 500\n  rate_hz: 250\n");
  EXPECT_THAT(error_of({base_, twice}),
              StartsWith(twice + ":3: loop.rate_hz: duplicate key; first at line 2"));
  const std::string nested = layer("hardware:\n  ft: {driver: sim}\n  ft: {driver: sim}\n");
  EXPECT_THAT(error_of({base_, nested}), StartsWith(nested + ":3: hardware.ft: duplicate key"));
  EXPECT_EQ(error_of({base_, layer("loop:\n  rate_hz: 500\n")}), "");
}

TEST_F(ConfigLayers, AReplaceTaggedSectionReplacesTheEarlierOneWhole) {
  const std::string tuned = tmp_.write("tuned.yaml", std::string(app::test::kMinimalConfig) +
                                                         "controller:\n"
                                                         "  max_joint_step_rad: 0.02\n"
                                                         "  autostart: false\n");
  const ControllerConfig defaults;
  const Config merged = load({tuned, layer("controller:\n  autostart: true\n")}).config;
  EXPECT_EQ(merged.controller.max_joint_step_rad, 0.02);  // merged: the earlier value stays
  EXPECT_TRUE(merged.controller.autostart);
  const Config replaced = load({tuned, layer("controller: !replace\n  autostart: true\n")}).config;
  EXPECT_EQ(replaced.controller.max_joint_step_rad, defaults.max_joint_step_rad);  // default again
  EXPECT_TRUE(replaced.controller.autostart);
}

TEST_F(ConfigLayers, AnEmptySectionChangesNothing) {
  const Config c = load({base_, layer("hardware:\nloop:\n")}).config;
  EXPECT_EQ(c.loop.rate_hz, 1000.0);
  EXPECT_EQ(c.hardware.motors.driver, MotorDriver::kSim);
}

TEST_F(ConfigLayers, AValueOfTheWrongShapeInALaterFileIsNamedThere) {
  const std::string rig = layer("hardware:\n  motors: 3\n");
  EXPECT_THAT(error_of({base_, rig}), StartsWith(rig + ":2: hardware.motors: expected a mapping"));
}

TEST_F(ConfigLayers, ARelativePathIsTakenFromTheFolderOfTheFileThatNamesIt) {
  // The base names robot.urdf beside itself; the layer's log and replay are beside the layer.
  const std::string rig = layer(
      "log:\n  path: run.csv\n"
      "master:\n  replay:\n    path: ../recordings/a.csv\n");
  const Config c = load({base_, rig}).config;
  const fs::path dir = fs::absolute(tmp_.path());
  EXPECT_EQ(c.robot.urdf, (dir / "robot.urdf").string());
  EXPECT_EQ(c.log.path, (dir / "rig" / "run.csv").string());
  EXPECT_EQ(c.master.replay_path, (dir / "recordings" / "a.csv").string());
  // The layer names the URDF: now it is the layer's folder's.
  const Config u = load({base_, layer("robot:\n  urdf: arm.urdf\n")}).config;
  EXPECT_EQ(u.robot.urdf, (dir / "rig" / "arm.urdf").string());
}

TEST_F(ConfigLayers, PathsResolveTheSameFromAnyWorkingDirectory) {
  const fs::path before = fs::current_path();
  const std::string rig = layer("dds:\n  config_file: loopback.xml\n");
  const Config here = load({base_, rig}).config;
  fs::current_path("/");
  const Config there = load({base_, rig}).config;
  // --set's paths are the working directory's (here "/"), made absolute too.
  const Config set = load({base_, rig}, {"log.path=out/run.csv"}).config;
  fs::current_path(before);
  EXPECT_EQ(here.robot.urdf, there.robot.urdf);
  EXPECT_EQ(here.dds.config_file, there.dds.config_file);
  EXPECT_EQ(there.dds.config_file, (fs::absolute(tmp_.path()) / "rig/loopback.xml").string());
  EXPECT_EQ(set.log.path, "/out/run.csv");
}

TEST_F(ConfigLayers, TheDefaultDdsFileIsTheShippedOneWhicheverFileAndDirectory) {
  // No file names dds.config_file: --set dds.enabled=true creates the section, and the default
  // must still be a file that exists (issue 16: it was looked for in the working directory).
  const fs::path before = fs::current_path();
  fs::current_path("/");
  const Config c = load({base_}, {"dds.enabled=true"}).config;
  fs::current_path(before);
  EXPECT_TRUE(fs::path(c.dds.config_file).is_absolute()) << c.dds.config_file;
  EXPECT_TRUE(fs::is_regular_file(c.dds.config_file)) << c.dds.config_file;
  EXPECT_EQ(fs::path(c.dds.config_file).filename(), kDefaultDdsConfigName);
  EXPECT_EQ(load({base_}).config.dds.config_file, c.dds.config_file);
}

TEST_F(ConfigLayers, AMissingRequiredKeyIsReportedInTheFileOfItsSection) {
  // robot.urdf is required: a layer that replaces the robot section without it is named.
  const std::string rig = layer("\nrobot: !replace\n  ik_selection: {pose_error: 1}\n");
  EXPECT_THAT(error_of({base_, rig}), StartsWith(rig + ":2: robot.urdf: required key missing"));
}

TEST_F(ConfigLayers, AFileThatCannotBeReadIsNamedWhicheverItsPlace) {
  const std::string missing = (tmp_.path() / "nope.yaml").string();
  EXPECT_THAT(error_of({base_, missing}), StartsWith(missing + ": --config: "));
  const std::string list = layer("- 1\n- 2\n");
  EXPECT_THAT(error_of({base_, list}), StartsWith(list + ":1: (document): expected a mapping"));
}

}  // namespace
}  // namespace teleop::app
