// Integer keys are read in their real type: parsed as int64/uint64 and range-checked there,
// never truncated, and --check-config's output of an extreme value loads back to the same value.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/app/config/config.hpp>

#include "../support/temp_dir.hpp"

namespace teleop::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMinimal =
    "robot: {urdf: robot.urdf}\n"
    "hardware: {motors: {driver: sim}, ft: {driver: sim}}\n";

class ConfigIntegers : public ::testing::Test {
 protected:
  void SetUp() override { path_ = write("c.yaml", kMinimal); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  LoadedConfig with(const std::string& set) const {
    return load_config(path_, std::vector<std::string>{set});
  }
  std::string error_of(const std::string& set) const {
    try {
      (void)with(set);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  teleop::test::TempDir tmp_{"teleop_config_int_"};
  const fs::path& dir_ = tmp_.path();
  std::string path_;
};

constexpr std::uint64_t kMaxU64 = std::numeric_limits<std::uint64_t>::max();

TEST_F(ConfigIntegers, SeedTakesEveryUint64) {
  for (const std::uint64_t seed :
       {std::uint64_t{0}, std::uint64_t{2147483648}, std::uint64_t{4294967296},
        std::uint64_t{5000000000}, std::uint64_t{9223372036854775808U}, kMaxU64}) {
    const LoadedConfig c = with("hardware.plant.ft_sensor.seed=" + std::to_string(seed));
    EXPECT_EQ(c.config.hardware.plant.ft_sensor.seed, seed);
  }
  EXPECT_EQ(with("hardware.plant.ft_sensor.seed=0x10").config.hardware.plant.ft_sensor.seed, 16U);
}

TEST_F(ConfigIntegers, OutOfTheTypesRangeIsRefusedNotWrapped) {
  const std::string seed = "--set: hardware.plant.ft_sensor.seed: ";
  EXPECT_EQ(error_of("hardware.plant.ft_sensor.seed=18446744073709551616"),
            seed + "must be at most 18446744073709551615 (got 18446744073709551616)");
  EXPECT_EQ(error_of("hardware.plant.ft_sensor.seed=-1"), seed + "must be at least 0 (got -1)");
  EXPECT_EQ(error_of("hardware.plant.ft_sensor.seed=1e3"), seed + "expected an integer (got 1e3)");
  EXPECT_EQ(error_of("loop.priority=2147483648"),
            "--set: loop.priority: must be at most 99 (got 2147483648)");
  EXPECT_EQ(error_of("loop.cpu=-9223372036854775809"),
            "--set: loop.cpu: must be at least -1 (got -9223372036854775809)");
  EXPECT_EQ(error_of("loop.cpu=99999999999999999999999"),
            "--set: loop.cpu: must be at most 1023 (got 99999999999999999999999)");
  EXPECT_EQ(error_of("hardware.motors.ids=[1, 2, 3, 4, 5, 4294967297]"),
            "--set: hardware.motors.ids[5]: must be at most 252 (got 4294967297)");
  EXPECT_EQ(error_of("safety.max_consecutive_hw_errors=0"),
            "--set: safety.max_consecutive_hw_errors: must be at least 1 (got 0)");
}

// Each extreme value, printed by to_yaml (what --check-config prints), loads back to itself.
TEST_F(ConfigIntegers, PrintedExtremesLoadBackToTheSameValues) {
  const std::vector<std::vector<std::string>> cases{
      {"hardware.plant.ft_sensor.seed=0", "loop.cpu=-1", "loop.priority=1",
       "hardware.motors.ids=[0, 0, 0, 0, 0, 0]", "hardware.ft.port=1", "hardware.motors.baud=9600",
       "safety.max_consecutive_hw_errors=1"},
      {"hardware.plant.ft_sensor.seed=2147483648", "loop.cpu=1023", "loop.priority=99",
       "hardware.motors.ids=[252, 252, 252, 252, 252, 252]", "hardware.ft.port=65535",
       "hardware.motors.baud=10500000", "safety.max_consecutive_hw_errors=1000000"},
      {"hardware.plant.ft_sensor.seed=18446744073709551615"},
      {"hardware.plant.ft_sensor.seed=9223372036854775808"},
  };
  for (const auto& sets : cases) {
    const LoadedConfig first = load_config(path_, sets);
    const std::string yaml = to_yaml(first.config);
    const LoadedConfig second = load_config(write("printed.yaml", yaml));
    EXPECT_EQ(to_yaml(second.config), yaml) << sets.front();
    EXPECT_EQ(second.config.hardware.plant.ft_sensor.seed,
              first.config.hardware.plant.ft_sensor.seed);
    EXPECT_EQ(second.config.loop.cpu, first.config.loop.cpu);
    EXPECT_EQ(second.config.hardware.motors.ids, first.config.hardware.motors.ids);
  }
  EXPECT_NE(to_yaml(with("hardware.plant.ft_sensor.seed=18446744073709551615").config)
                .find("seed: 18446744073709551615\n"),
            std::string::npos);
}

TEST(ConfigReferenceIntegers, RangesAreTheRealTypesRanges) {
  const std::string table = config_reference_markdown();
  EXPECT_NE(table.find("| `hardware.plant.ft_sensor.seed` | integer, 0 … 18446744073709551615 |"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find("| `loop.cpu` | integer, -1 … 1023 |"), std::string::npos);
  EXPECT_NE(table.find("| `hardware.motors.ids` | 6 integers, each 0 … 252 |"), std::string::npos);
}

}  // namespace
}  // namespace teleop::app
