// compensation.axes and the reversal boost in the config: each axis on or off with its own table
// of 1 … 8 rows (a fit's), refused with one line naming the file, the line and the key when the
// columns disagree or the boost cannot act; loaded into the controller's parameters unchanged.

#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <teleop/app/config/config.hpp>
#include <teleop/app/config/domain_params.hpp>
#include <teleop/app/config/validate.hpp>
#include <teleop/app/runtime/master_input.hpp>

#include "../support/temp_dir.hpp"
#include "minimal_config.hpp"

namespace teleop::app {
namespace {

class CompensationConfigTest : public ::testing::Test {
 protected:
  /// Loads the minimal config plus `extra` and runs the cross-key checks; the error or "".
  std::string error_of(const std::string& extra, const std::vector<std::string>& overrides = {}) {
    try {
      check_compensation(load(extra, overrides));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  LoadedConfig load(const std::string& extra, const std::vector<std::string>& overrides = {}) {
    const std::string path = (tmp_.path() / "c.yaml").string();
    std::ofstream(path) << test::kMinimalConfig << extra;
    return load_config(path, overrides);
  }
  teleop::test::TempDir tmp_{"teleop_compensation_config_"};
};

// A finite normal profile and static compensation (lines 9-12 after the minimal config's 1-8).
constexpr const char* kStatic =
    "controller: {profile_velocity_rad_s: 0.3}\n"  // 9
    "compensation:\n"                              // 10
    "  mode: static\n"                             // 11
    "  axes:\n";                                   // 12

TEST_F(CompensationConfigTest, ByDefaultOnlyTableIIsAxisIsCompensated) {
  const core::ControllerParams p = controller_params(load("").config);
  EXPECT_FALSE(p.compensation.axes[0].enabled);
  EXPECT_FALSE(p.compensation.axes[1].enabled);
  EXPECT_TRUE(p.compensation.axes[2].enabled);
  EXPECT_EQ(p.compensation.axes[2].direction, -Eigen::Vector3d::UnitZ());
  EXPECT_EQ(p.compensation.axes[2].table.row_count, 2U);
  EXPECT_EQ(p.compensation.axes[2].table.at(0.005), core::CompensationTable::table_ii().at(0.005));
}

TEST_F(CompensationConfigTest, EachAxisTakesItsOwnTableOfAsManyRowsAsGiven) {
  const LoadedConfig c = load(std::string(kStatic) +
                              "    x:\n"
                              "      enabled: true\n"
                              "      sign: -1\n"
                              "      table:\n"
                              "        amplitude_m: [0.004]\n"
                              "        k1: [25.5]\n"  // an undamped fit's: above the old 10
                              "        k2: [0.5]\n"
                              "        k3: [0.4]\n"
                              "        k4: [-0.5]\n"
                              "    y:\n"
                              "      enabled: true\n"
                              "      table:\n"
                              "        amplitude_m: [0.001, 0.002, 0.003, 0.004, 0.005, 0.006, "
                              "0.007, 0.008]\n"
                              "        k1: [1, 2, 3, 4, 5, 6, 7, 8]\n"
                              "        k2: [1, 1, 1, 1, 1, 1, 1, 1]\n"
                              "        k3: [1, 1, 1, 1, 1, 1, 1, 1]\n"
                              "        k4: [1, 1, 1, 1, 1, 1, 1, 1]\n"
                              "    z: {enabled: false}\n");
  EXPECT_NO_THROW(check_compensation(c));
  const core::StaticCompensationParams p = controller_params(c.config).compensation;
  EXPECT_TRUE(p.axes[0].enabled);
  EXPECT_EQ(p.axes[0].direction, -Eigen::Vector3d::UnitX());
  EXPECT_EQ(p.axes[0].table.row_count, 1U);
  EXPECT_EQ(p.axes[0].table.at(0.01), (core::CompensationCoefficients{25.5, 0.5, 0.4, -0.5}));
  EXPECT_EQ(p.axes[1].table.row_count, core::kMaxCompensationRows);
  EXPECT_EQ(p.axes[1].table.at(0.0075)[0], 7.5);
  EXPECT_FALSE(p.axes[2].enabled);
}

TEST_F(CompensationConfigTest, ColumnsThatDisagreeOrDoNotIncreaseNameTheKey) {
  const std::string z = std::string(kStatic) +
                        "    z:\n"                               // 13
                        "      table:\n"                         // 14
                        "        amplitude_m: [0.005, 0.006]\n"  // 15
                        "        k1: [1.9]\n";                   // 16
  EXPECT_EQ(error_of(z),
            (tmp_.path() / "c.yaml").string() +
                ":16: compensation.axes.z.table.k1: needs one value per row of amplitude_m (2) "
                "(got 1 values)");
  const std::string down = std::string(kStatic) +
                           "    z:\n"
                           "      table:\n"
                           "        amplitude_m: [0.006, 0.005]\n";  // 15
  EXPECT_NE(error_of(down).find(":15: compensation.axes.z.table.amplitude_m: rows must have "
                                "increasing amplitudes"),
            std::string::npos)
      << error_of(down);
  // More rows than the fixed maximum, or none, are refused by the reader.
  const std::string nine = std::string(kStatic) +
                           "    z:\n"
                           "      table:\n"
                           "        amplitude_m: [1, 2, 3, 4, 5, 6, 7, 8, 9]\n";
  EXPECT_NE(error_of(nine).find("expected a list of 1 to 8 numbers"), std::string::npos);
  EXPECT_NE(error_of("", {"compensation.axes.z.table.k1=[]"}).find("expected a list of 1 to 8"),
            std::string::npos);
  // k = −1 commands no motion at all, and below it the arm would move against X_s.
  EXPECT_NE(error_of("", {"compensation.axes.z.table.k2=[-1, 1]"}).find("must be greater than -1"),
            std::string::npos);
  EXPECT_NE(error_of("", {"compensation.axes.x.sign=0"}).find("must not be zero"),
            std::string::npos);
}

// The boost raises the profile at a reversal: with a normal profile velocity of 0 (the
// highest) it changes nothing, so static and both refuse it; with a finite acceleration it
// hands a fast motor to an acceleration that cannot stop it, so that is refused too.
TEST_F(CompensationConfigTest, TheBoostIsRefusedWhenItCannotAct) {
  const std::string highest = "compensation:\n  mode: static\n";  // lines 9-10
  const std::string err = error_of(highest);
  EXPECT_EQ(err.rfind((tmp_.path() / "c.yaml:").string(), 0), 0U) << err;
  EXPECT_NE(err.find(": compensation.reversal_boost.enabled: the boost cannot act: "
                     "controller.profile_velocity_rad_s is 0"),
            std::string::npos)
      << err;
  EXPECT_NE(error_of(highest, {"compensation.mode=both"}), "");
  EXPECT_EQ(error_of(highest, {"compensation.reversal_boost.enabled=false"}), "");
  EXPECT_EQ(error_of(highest, {"controller.profile_velocity_rad_s=0.3"}), "");
  EXPECT_EQ(error_of(highest, {"compensation.mode=none"}), "");
  EXPECT_EQ(error_of(highest, {"compensation.mode=adaptive"}), "");  // the boost is static's
  EXPECT_NE(error_of(highest, {"controller.profile_velocity_rad_s=0.3",
                               "controller.profile_acceleration_rad_s2=5"})
                .find("needs controller.profile_acceleration_rad_s2 0"),
            std::string::npos);
  // The run's check (check_pipeline) is the same.
  EXPECT_THROW(check_pipeline(load(highest)), ConfigError);
}

}  // namespace
}  // namespace teleop::app
