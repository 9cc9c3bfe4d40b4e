// The config loader: malformed configs fail with exactly one line naming the file, the line, the
// key and the value; valid ones resolve defaults, --set overrides and relative paths.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/app/config/config.hpp>
#include <teleop/app/config/domain_params.hpp>

#include "../support/temp_dir.hpp"
#include "minimal_config.hpp"

namespace teleop::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kValid = test::kMinimalConfig;  // lines 1-8

class ConfigLoader : public ::testing::Test {
 protected:
  void SetUp() override { path_ = (dir_ / "c.yaml").string(); }

  std::string write(const std::string& text, const std::string& name = "c.yaml") {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  /// The error message of loading text (with overrides), or "" when it loads.
  std::string error_of(const std::string& text, std::vector<std::string> overrides = {}) {
    write(text);
    try {
      (void)load_config(path_, overrides);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  std::string replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }

  teleop::test::TempDir tmp_{"teleop_config_test_"};
  const fs::path& dir_ = tmp_.path();
  std::string path_;
};

TEST_F(ConfigLoader, ValidConfigLoadsWithDefaults) {
  const LoadedConfig c = load_config(write(kValid));
  EXPECT_EQ(c.config.loop.rate_hz, 1000.0);
  EXPECT_EQ(c.config.loop.realtime, RealtimeMode::kOff);
  EXPECT_EQ(c.config.loop.priority, LoopConfig{}.priority);
  EXPECT_EQ(c.config.hardware.motors.driver, MotorDriver::kSim);
  EXPECT_EQ(c.config.controller.max_joint_step_rad, ControllerConfig{}.max_joint_step_rad);
  EXPECT_TRUE(c.config.transmission.ratio.isApprox(JointVector::Ones()));
}

TEST_F(ConfigLoader, UnknownKeyNamesItAndSuggests) {
  EXPECT_EQ(error_of(replace(kValid, "  rate_hz: 1000", "  rate_hzz: 1000")),
            path_ + ":2: loop.rate_hzz: unknown key; did you mean rate_hz? (got 1000)");
}

TEST_F(ConfigLoader, UnknownTopLevelSection) {
  EXPECT_EQ(error_of(std::string(kValid) + "plant_x:\n  a: 1\n"),
            path_ + ":9: plant_x: unknown key (got {a: 1})");
}

TEST_F(ConfigLoader, WrongType) {
  EXPECT_EQ(error_of(replace(kValid, "1000", "fast")),
            path_ + ":2: loop.rate_hz: expected a number (got fast)");
}

TEST_F(ConfigLoader, EmptyValueIsReportedOnItsKeyLine) {
  EXPECT_EQ(error_of(replace(kValid, " 1000", "")),
            path_ + ":2: loop.rate_hz: expected a number (got null)");
}

TEST_F(ConfigLoader, NaNIsRejected) {
  EXPECT_EQ(error_of(replace(kValid, "1000", ".nan")),
            path_ + ":2: loop.rate_hz: must be finite (got .nan)");
}

TEST_F(ConfigLoader, InfinityIsRejected) {
  EXPECT_EQ(error_of(replace(kValid, "1000", ".inf")),
            path_ + ":2: loop.rate_hz: must be finite (got .inf)");
}

TEST_F(ConfigLoader, NegativeRate) {
  EXPECT_EQ(error_of(replace(kValid, "1000", "-5")),
            path_ + ":2: loop.rate_hz: must be at least 1 (got -5)");
}

TEST_F(ConfigLoader, OutOfRange) {
  EXPECT_EQ(error_of(replace(kValid, "1000", "20000")),
            path_ + ":2: loop.rate_hz: must be at most 10000 (got 20000)");
  EXPECT_EQ(error_of(replace(kValid, "  rate_hz: 1000", "  priority: 100")),
            path_ + ":2: loop.priority: must be at most 99 (got 100)");
}

TEST_F(ConfigLoader, StrictlyPositive) {
  EXPECT_EQ(error_of(std::string(kValid) + "controller:\n  max_joint_step_rad: 0\n"),
            path_ + ":10: controller.max_joint_step_rad: must be greater than 0 (got 0)");
}

TEST_F(ConfigLoader, IntegerExpected) {
  EXPECT_EQ(error_of(replace(kValid, "  rate_hz: 1000", "  priority: 1.5")),
            path_ + ":2: loop.priority: expected an integer (got 1.5)");
}

TEST_F(ConfigLoader, BooleanExpected) {
  EXPECT_EQ(error_of(std::string(kValid) + "safety:\n  torque_off_on_stop: maybe\n"),
            path_ + ":10: safety.torque_off_on_stop: expected true or false (got maybe)");
}

TEST_F(ConfigLoader, BadEnum) {
  EXPECT_EQ(error_of(replace(kValid, "    driver: sim", "    driver: can_bus")),
            path_ + ":7: hardware.motors.driver: must be one of sim, dynamixel (got can_bus)");
  EXPECT_EQ(error_of(replace(kValid, "  rate_hz: 1000", "  realtime: sometimes")),
            path_ + ":2: loop.realtime: must be one of off, try, require (got sometimes)");
}

TEST_F(ConfigLoader, MissingRequiredKeyIsReportedAtItsSection) {
  EXPECT_EQ(error_of(replace(kValid, "    driver: sim\n", "    sim: {}\n")),
            path_ + ":6: hardware.motors.driver: required key missing (got nothing)");
}

TEST_F(ConfigLoader, MissingRequiredSection) {
  EXPECT_EQ(error_of(replace(kValid, "robot:\n  urdf: robot.urdf\n", "")),
            path_ + ":1: robot.urdf: required key missing (got nothing)");
}

TEST_F(ConfigLoader, WrongListLength) {
  EXPECT_EQ(error_of(std::string(kValid) + "transmission:\n  ratio: [1, 2]\n"),
            path_ + ":10: transmission.ratio: expected a list of 6 numbers (got [1, 2])");
}

TEST_F(ConfigLoader, ListElementIsCheckedByIndex) {
  EXPECT_EQ(error_of(std::string(kValid) + "transmission:\n  ratio: [1, 1, 0, 1, 1, 1]\n"),
            path_ + ":10: transmission.ratio[2]: must not be zero (got 0)");
  EXPECT_EQ(error_of(std::string(kValid) +
                     "transmission:\n  offset_rad:\n    - 0\n    - x\n    - 0\n    - 0\n"
                     "    - 0\n    - 0\n"),
            path_ + ":12: transmission.offset_rad[1]: expected a number (got x)");
}

TEST_F(ConfigLoader, ZeroAxisIsRejected) {
  EXPECT_EQ(error_of(std::string(kValid) + "reference:\n  axis: [0, 0, 0]\n"),
            path_ + ":10: reference.axis: must not be the zero vector (got [0, 0, 0])");
}

TEST_F(ConfigLoader, SectionMustBeAMapping) {
  EXPECT_EQ(error_of(replace(kValid, "loop:\n  rate_hz: 1000\n", "loop: 5\n")),
            path_ + ":1: loop: expected a mapping (got 5)");
}

TEST_F(ConfigLoader, DocumentMustBeAMapping) {
  EXPECT_EQ(error_of("- 1\n- 2\n"),
            path_ + ":1: (document): expected a mapping of sections (got [1, 2])");
}

TEST_F(ConfigLoader, MissingFile) {
  const std::string missing = (dir_ / "absent.yaml").string();
  try {
    (void)load_config(missing);
    FAIL() << "loaded a missing file";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), missing +
                                         ": --config: cannot open the file: No such file or "
                                         "directory (got " +
                                         missing + ")");
    EXPECT_EQ(e.key(), "--config");
  }
}

TEST_F(ConfigLoader, YamlSyntaxErrorGivesTheLine) {
  EXPECT_EQ(error_of(replace(kValid, "  urdf: robot.urdf", "  urdf: [robot.urdf")),
            path_ + ":5: (yaml): syntax error: end of sequence flow not found (got hardware:)");
}

TEST_F(ConfigLoader, SetOverridesAreValidatedLikeTheFile) {
  EXPECT_EQ(error_of(kValid, {"loop.rat_hz=5"}),
            "--set: loop.rat_hz: unknown key; did you mean rate_hz? (got 5)");
  EXPECT_EQ(error_of(kValid, {"loop.rate_hz=-1"}),
            "--set: loop.rate_hz: must be at least 1 (got -1)");
  EXPECT_EQ(error_of(kValid, {"loop.rate_hz=abc"}),
            "--set: loop.rate_hz: expected a number (got abc)");
  EXPECT_EQ(error_of(kValid, {"nosuch.key=1"}), "--set: nosuch: unknown key (got {key: 1})");
  EXPECT_EQ(error_of(kValid, {"transmission.ratio=[1, 2]"}),
            "--set: transmission.ratio: expected a list of 6 numbers (got [1, 2])");
}

TEST_F(ConfigLoader, MalformedSetArguments) {
  EXPECT_EQ(error_of(kValid, {"loop.rate_hz"}),
            "--set: loop.rate_hz: expected KEY=VALUE (got loop.rate_hz)");
  EXPECT_EQ(error_of(kValid, {"loop.rate_hz.x=1"}),
            "--set: loop.rate_hz.x: loop.rate_hz is a value, not a section (got 1)");
  EXPECT_EQ(error_of(kValid, {"loop..rate_hz=1"}),
            "--set: loop..rate_hz: empty key segment (got 1)");
  // An item of a list the file does not hold: the list is the default's, not the file's.
  EXPECT_EQ(error_of(kValid, {"transmission.ratio.5=3"}),
            "--set: transmission.ratio.5: transmission.ratio is not in the config file, so it has "
            "no item 5 to set; set the whole list: --set transmission.ratio=[...] (got 3)");
  EXPECT_EQ(error_of(kValid, {"=1"}), "--set: expected KEY=VALUE (got =1)");
  EXPECT_EQ(
      error_of(kValid, {"loop.rate_hz=[1"}),
      "--set: loop.rate_hz: VALUE is not valid YAML: end of sequence flow not found (got [1)");
}

TEST_F(ConfigLoader, SetOverridesApplyAndCreateSections) {
  const LoadedConfig c = load_config(
      write(kValid),
      std::vector<std::string>{"loop.rate_hz=2000", "controller.autostart=false",
                               "transmission.ratio=[2, 2, 2, 2, 2, -2]", "loop.realtime=try"});
  EXPECT_EQ(c.config.loop.rate_hz, 2000.0);
  EXPECT_EQ(c.config.loop.realtime, RealtimeMode::kTry);
  EXPECT_FALSE(c.config.controller.autostart);
  EXPECT_EQ(c.config.transmission.ratio[5], -2.0);
  EXPECT_EQ(c.origins.of("loop.rate_hz"), "--set");
  EXPECT_EQ(c.origins.of("robot.urdf"), path_ + ":4");
}

TEST_F(ConfigLoader, LaterSetWins) {
  const LoadedConfig c = load_config(
      write(kValid), std::vector<std::string>{"loop.rate_hz=2000", "loop.rate_hz=3000"});
  EXPECT_EQ(c.config.loop.rate_hz, 3000.0);
}

TEST_F(ConfigLoader, UrdfIsResolvedAgainstTheConfigFolder) {
  const LoadedConfig from_file = load_config(write(kValid));
  EXPECT_EQ(from_file.config.robot.urdf, (dir_ / "robot.urdf").string());
  const LoadedConfig from_set =
      load_config(write(kValid), std::vector<std::string>{"robot.urdf=other.urdf"});
  // --set: the working directory's, made absolute (so it means the same file wherever used)
  EXPECT_EQ(from_set.config.robot.urdf, (fs::current_path() / "other.urdf").string());
}

TEST_F(ConfigLoader, AxisIsNormalised) {
  const LoadedConfig c =
      load_config(write(std::string(kValid) + "reference:\n  axis: [3, 0, 4]\n"));
  EXPECT_DOUBLE_EQ(c.config.reference.base_axis.x(), 0.6);
  EXPECT_DOUBLE_EQ(c.config.reference.base_axis.z(), 0.8);
}

TEST_F(ConfigLoader, PrintedConfigReadsBackToTheSameConfig) {
  const LoadedConfig first = load_config(
      write(kValid),
      std::vector<std::string>{"reference.waveform=triangle", "reference.amplitude_m=0.0031",
                               "controller.home_q_rad=[0.1, 0.2, 0.3, 0.4, 0.5, 0.6]"});
  const std::string yaml = to_yaml(first.config);
  const LoadedConfig second = load_config(write(yaml, "printed.yaml"));
  EXPECT_EQ(to_yaml(second.config), yaml);
  EXPECT_NE(yaml.find("waveform: triangle"), std::string::npos);
  EXPECT_NE(yaml.find("amplitude_m: 0.0031  # m"), std::string::npos);
  EXPECT_NE(yaml.find("max_consecutive_hw_errors: 10"), std::string::npos);  // a default
}

TEST_F(ConfigLoader, PlantInitialPoseDefaultsToTheHomePose) {
  const std::vector<std::string> home{"controller.home_q_rad=[0, 0.3, -0.4, 0, -0.8, 0]"};
  const LoadedConfig absent = load_config(write(kValid), home);
  EXPECT_FALSE(absent.config.hardware.plant.initial_q_rad.has_value());
  const auto plant = [](const Config& c) {
    return plant_params(c.hardware.plant, 0.01, 4.8, c.transmission, c.controller.home_q_rad);
  };
  EXPECT_EQ(plant(absent.config).initial_q_rad, absent.config.controller.home_q_rad);
  // Printed as a comment, so the printed config reads back with the key still absent.
  const std::string yaml = to_yaml(absent.config);
  EXPECT_NE(yaml.find("# initial_q_rad: not set"), std::string::npos) << yaml;
  EXPECT_FALSE(load_config(write(yaml, "printed.yaml")).config.hardware.plant.initial_q_rad);

  std::vector<std::string> set = home;
  set.emplace_back("hardware.plant.initial_q_rad=[0.2, 0.5, -0.1, 0.3, -0.6, 0.2]");
  const LoadedConfig given = load_config(write(kValid), set);
  ASSERT_TRUE(given.config.hardware.plant.initial_q_rad.has_value());
  EXPECT_EQ((*given.config.hardware.plant.initial_q_rad)[1], 0.5);
  EXPECT_EQ(plant(given.config).initial_q_rad[1], 0.5);
  const std::string printed = to_yaml(given.config);
  EXPECT_NE(printed.find("initial_q_rad: [0.2, 0.5, -0.1, 0.3, -0.6, 0.2]  # rad"),
            std::string::npos);
  EXPECT_EQ(to_yaml(load_config(write(printed, "printed.yaml")).config), printed);
}

TEST_F(ConfigLoader, BadInitialPoseNamesTheKey) {
  try {
    (void)load_config(write(kValid),
                      std::vector<std::string>{"hardware.plant.initial_q_rad=[0.1, 0.2]"});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "--set: hardware.plant.initial_q_rad: expected a list of 6 numbers (got [0.1, "
                 "0.2])");
  }
}

TEST_F(ConfigLoader, HomingLimitsReachTheController) {
  const LoadedConfig c = load_config(
      write(kValid),
      std::vector<std::string>{"controller.homing.max_velocity_rad_s=0.25",
                               "controller.homing.max_acceleration_rad_s2=3", "loop.rate_hz=500"});
  const core::ControllerParams p = controller_params(c.config);
  EXPECT_EQ(p.homing.max_velocity_rad_s, 0.25);
  EXPECT_EQ(p.homing.max_acceleration_rad_s2, 3.0);
  EXPECT_EQ(p.period_s, 1.0 / 500.0);
}

TEST(ConfigReference, EveryKeyHasATypeADefaultAndAMeaning) {
  const std::string table = config_reference_markdown();
  std::size_t rows = 0;
  std::size_t start = 0;
  while (start < table.size()) {
    const std::size_t end = table.find('\n', start);
    const std::string line = table.substr(start, end - start);
    start = end + 1;
    if (line.rfind("| `", 0) != 0) continue;
    ++rows;
    // | key | type | default | unit | meaning |: the meaning cell is not empty.
    const auto last = line.rfind(" |");
    const auto before = line.rfind("| ", last - 1);
    EXPECT_GT(last, before + 2) << line;
  }
  EXPECT_GE(rows, 25u);
  EXPECT_NE(table.find("| `loop.rate_hz` | number, 1 … 10000 | `1000` | Hz |"), std::string::npos);
}

}  // namespace
}  // namespace teleop::app
