// What a hostile user feeds the config loader: duplicate keys and sections, a second document,
// overflowing axes, huge or binary syntax errors, directories and special files, duplicate
// motor IDs, and fuzzed --set arguments and command lines. Each is one ConfigError line (exit 2),
// never another exception (exit 1).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <tuple>
#include <unistd.h>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <teleop/app/config/command_line.hpp>
#include <teleop/app/config/config.hpp>
#include <teleop/app/config/robot_model.hpp>
#include <teleop/app/runtime/daemon.hpp>

#include "../support/temp_dir.hpp"
#include "minimal_config.hpp"

namespace teleop::app {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr const char* kValid = test::kMinimalConfig;  // lines 1-8

/// One line, printable, short: what every error must be.
void expect_one_short_line(const std::string& message) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_LT(message.size(), 600U) << message.substr(0, 600);
  for (const char ch : message) {
    const auto byte = static_cast<unsigned char>(ch);
    ASSERT_TRUE(byte >= 0x20 && byte < 0x7f) << "byte " << int(byte) << " in " << message;
  }
}

class ConfigHardening : public ::testing::Test {
 protected:
  void SetUp() override { path_ = (dir_ / "c.yaml").string(); }

  std::string error_at(const std::string& path, const std::vector<std::string>& overrides = {}) {
    try {
      (void)load_config(path, overrides);
    } catch (const ConfigError& e) {
      expect_one_short_line(e.what());
      return e.what();
    }
    return "";
  }
  std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
    std::ofstream(path_, std::ios::binary) << text;
    return error_at(path_, overrides);
  }

  teleop::test::TempDir tmp_{"teleop_hardening_"};
  const fs::path& dir_ = tmp_.path();
  std::string path_;
};

TEST_F(ConfigHardening, DuplicateKeysAndSectionsNameBothLines) {
  EXPECT_EQ(error_of(std::string(kValid) + "loop:\n  rate_hz: 500\n"),
            path_ + ":9: loop: duplicate key; first at line 1 (got {rate_hz: 500})");
  EXPECT_EQ(error_of("loop:\n  rate_hz: 1000\n  rate_hz: 2000\n" + std::string(kValid).substr(22)),
            path_ + ":3: loop.rate_hz: duplicate key; first at line 2 (got 2000)");
  EXPECT_THAT(error_of(std::string(kValid) + "  ft: {driver: sim}\n"),
              HasSubstr(":9: hardware.ft: duplicate key; first at line 8"));
  EXPECT_THAT(error_of(std::string(kValid) + "reference: {axis: [0, 0, 1], axis: [1, 0, 0]}\n"),
              HasSubstr(":9: reference.axis: duplicate key; first at line 9"));
  EXPECT_THAT(error_of(std::string(kValid).replace(84, 0, "    driver: sim\n")),
              HasSubstr("hardware.motors.driver: duplicate key; first at line 7"));
}

TEST_F(ConfigHardening, ASecondDocumentIsAnError) {
  EXPECT_EQ(error_of(std::string(kValid) + "---\nloop: {rate_hz: 5}\n"),
            path_ +
                ":9: (document): a second YAML document; the config is one document (the "
                "first starts at line 1) (got {loop: {rate_hz: 5}})");
  EXPECT_THAT(error_of("---\n" + std::string(kValid) + "---\n"),
              HasSubstr(":10: (document): a second YAML document"));
  EXPECT_THAT(error_of(std::string(kValid) + "...\n---\n- 1\n"),
              HasSubstr("a second YAML document"));
  EXPECT_EQ(error_of("---\n" + std::string(kValid) + "...\n"), "");  // one document, marked
}

TEST_F(ConfigHardening, AxesNormaliseWithoutOverflow) {
  for (const char* big : {"1e155", "1e300", "1.7976931348623157e308", "1e-300", "4.9e-324",
                          "2.2250738585072014e-308", "1e-170"}) {
    for (const int at : {0, 2}) {
      std::string axis = at == 0 ? std::string("[") + big + ", 0, 0]"
                                 : std::string("[") + big + ", 0, " + big + "]";
      std::ofstream(path_) << kValid << "reference:\n  axis: " << axis << "\n";
      const LoadedConfig c = load_config(path_);
      const Eigen::Vector3d a = c.config.reference.base_axis;
      EXPECT_NEAR(a.norm(), 1.0, 1e-15) << axis;
      EXPECT_NEAR(a.x(), at == 0 ? 1.0 : std::sqrt(0.5), 1e-15) << axis;
    }
  }
  EXPECT_THAT(error_of(std::string(kValid) + "reference:\n  axis: [0, -0.0, 0]\n"),
              HasSubstr("must not be the zero vector"));
}

// Found by fuzz_config_loader (CI's fresh clone): reference.axis [70, 0, -1] normalised to a unit
// vector whose next normalisation moved its last bit (…850144 → …850146), so the printed config
// did not read back as itself. Seeded directions: the printed config reloads to the same text.
TEST_F(ConfigHardening, ANormalisedAxisReadsBackAsItself) {
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> component(-100.0, 100.0);
  for (int n = 0; n < 300; ++n) {
    char axis[160];
    std::snprintf(axis, sizeof axis, "[%.17g, %.17g, %.17g]", n == 0 ? 70.0 : component(rng),
                  n == 0 ? 0.0 : component(rng), n == 0 ? -1.0 : component(rng));
    std::ofstream(path_) << kValid << "reference:\n  axis: " << axis << "\n";
    const std::string printed = to_yaml(load_config(path_).config);
    std::ofstream(path_) << printed;
    ASSERT_EQ(to_yaml(load_config(path_).config), printed) << axis;
  }
}

TEST_F(ConfigHardening, SyntaxErrorsQuoteAShortPrintableExcerpt) {
  // Half a megabyte on the line the error is found on (a key beyond yaml-cpp's 1024 chars).
  const std::string huge(1 << 19, 'x');
  const std::string msg = error_of(std::string(kValid) + "log:\n  " + huge + ": 1\n");
  EXPECT_THAT(msg, StartsWith(path_ + ":10: (yaml): syntax error"));
  EXPECT_THAT(msg, HasSubstr("(got " + std::string(37, 'x') + "...)"));
  const std::string bin_msg = error_of(std::string(kValid) + "log:\n  \x01\x02\xff\xfe" +
                                       std::string(2000, '\x7f') + ": 1\n");
  EXPECT_THAT(bin_msg, HasSubstr(":10: (yaml): syntax error"));
  EXPECT_THAT(bin_msg, HasSubstr("(got \\x01\\x02\\xff\\xfe\\x7f"));
}

// Found by fuzzing (docs/fuzzing.md, config_loader): a file whose document opens with ',' made
// yaml-cpp 0.7's LoadAll loop for ever, allocating until the process was killed (teleopd at
// start, or mid-run on a reload). Run in a child with a watchdog, which ends a loop that never
// returns; the child exits 0 only with the expected one-line error.
TEST_F(ConfigHardening, ADocumentOpeningWithACommaIsASyntaxErrorNotAHang) {
  for (const std::string text : {",\n", "# a comment\n,*\n", ", te_h*05\n"}) {
    std::ofstream(path_, std::ios::binary) << text;
    EXPECT_EXIT(
        {
          ::alarm(20);
          const std::string msg = error_at(path_);
          const bool expected =
              msg.rfind(path_ + ":", 0) == 0 &&
              msg.find(": (yaml): syntax error: no YAML node starts at column 1") !=
                  std::string::npos;
          std::fprintf(stderr, "%s\n", msg.c_str());
          std::exit(expected ? 0 : 1);
        },
        ::testing::ExitedWithCode(0), "syntax error")
        << text;
  }
}

// Found by fuzzing too: a --set key's part is quoted in the reason ("has no item ..."), and a
// newline in it broke the error over two lines.
TEST_F(ConfigHardening, ASetKeysPartQuotedInTheReasonStaysOnOneLine) {
  const std::string msg =
      error_of(std::string(kValid) + "controller:\n  home_q_rad: [0, 0, 0, 0, 0, 0]\n",
               {"controller.home_q_rad.1\nx=0"});
  EXPECT_THAT(msg, HasSubstr("controller.home_q_rad has no item 1\\x0ax"));
}

TEST_F(ConfigHardening, HugeAndBinaryValuesAreQuotedShortAndPrintable) {
  EXPECT_THAT(error_of(std::string(kValid) + "log:\n  " + std::string(1000, 'k') + ": 1\n"),
              HasSubstr(": log." + std::string(100, 'k')));
  EXPECT_THAT(error_of(kValid, {"loop.rate_hz=" + std::string(100000, '7')}),
              StartsWith("--set: loop.rate_hz: "));
  EXPECT_THAT(error_of(kValid, {std::string("loop.\x1b[31m=1")}), HasSubstr("\\x1b"));
}

TEST_F(ConfigHardening, ADirectoryOrSpecialFileIsRefusedInOneLine) {
  EXPECT_EQ(
      error_at(dir_.string()),
      dir_.string() + ": --config: is a directory, not a regular file (got " + dir_.string() + ")");
  const std::string fifo = (dir_ / "fifo.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT(error_at(fifo), HasSubstr(": --config: is a FIFO, not a regular file"));
  EXPECT_THAT(error_at("/dev/zero"), HasSubstr("/dev/zero: --config: is a character device"));
  EXPECT_THAT(error_at("/dev/urandom"), HasSubstr("is a character device"));
  std::ofstream(path_) << kValid << "#" << std::string(1 << 20, ' ') << "\n";
  EXPECT_THAT(error_at(path_), HasSubstr(": --config: is larger than the limit of 1048576 bytes"));
}

TEST_F(ConfigHardening, AUrdfThatIsADirectoryOrFifoIsNamedSo) {
  std::ofstream(path_) << kValid;
  fs::create_directories(dir_ / "robot.urdf");
  const LoadedConfig c = load_config(path_);
  try {
    (void)load_robot_model(c);
    FAIL() << "a directory loaded as a URDF";
  } catch (const ConfigError& e) {
    expect_one_short_line(e.what());
    EXPECT_THAT(e.what(), HasSubstr(":4: robot.urdf: "));
    EXPECT_THAT(e.what(), HasSubstr("is a directory, not a regular file"));
  }
  const std::string fifo = (dir_ / "fifo.urdf").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const LoadedConfig f = load_config(path_, std::vector<std::string>{"robot.urdf=" + fifo});
  EXPECT_THROW((void)load_robot_model(f), ConfigError);
}

TEST_F(ConfigHardening, AnInitialPoseOutsideTheUrdfLimitsIsRefusedNamingTheKey) {
  std::ofstream(path_) << kValid;
  const std::string urdf =
      "robot.urdf=" + std::string(TELEOP_SOURCE_DIR) + "/urdf/dental_asymmetric.urdf";
  EXPECT_NO_THROW((void)load_robot_model(load_config(
      path_,
      std::vector<std::string>{urdf, "hardware.plant.initial_q_rad=[0, 0.3, -0.4, 0, -0.8, 0]"})));
  const LoadedConfig c = load_config(
      path_,
      std::vector<std::string>{urdf, "hardware.plant.initial_q_rad=[0, 0.3, -0.4, 9, -0.8, 0]"});
  try {
    (void)load_robot_model(c);
    FAIL() << "joint 4 at 9 rad accepted";
  } catch (const ConfigError& e) {
    expect_one_short_line(e.what());
    EXPECT_THAT(e.what(), StartsWith("--set: hardware.plant.initial_q_rad: joint 4 at 9 rad is "
                                     "outside the URDF's limits "));
    EXPECT_THAT(e.what(), HasSubstr("(got 9)"));
  }
}

TEST_F(ConfigHardening, DuplicateMotorIdsAreRefusedNamingBothPositions) {
  const CommandLine cli;
  std::ofstream(path_) << kValid;
  for (const auto& [ids, first, second] :
       std::vector<std::tuple<std::string, int, int>>{{"[1, 2, 3, 3, 5, 6]", 2, 3},
                                                      {"[7, 2, 3, 4, 5, 7]", 0, 5},
                                                      {"[0, 0, 0, 0, 0, 0]", 0, 1}}) {
    const LoadedConfig c =
        load_config(path_, std::vector<std::string>{"hardware.motors.ids=" + ids});
    try {
      check_run_options(cli, c);
      ADD_FAILURE() << ids << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), StartsWith("--set: hardware.motors.ids: ids[" + std::to_string(first) +
                                       "] and ids[" + std::to_string(second) + "] are both"));
    }
  }
  EXPECT_NO_THROW(check_run_options(
      cli, load_config(path_, std::vector<std::string>{"hardware.motors.ids=[6, 5, 4, 3, 2, 1]"})));
}

TEST_F(ConfigHardening, AnIndexBeyondSizeTIsAConfigError) {
  for (const char* index :
       {"18446744073709551616", "99999999999999999999999999", "6", "-1", "0x1", "1e3", " 1"}) {
    EXPECT_THAT(error_of(std::string(kValid) + "transmission:\n  ratio: [2, 2, 2, 2, 2, 2]\n",
                         {std::string("transmission.ratio.") + index + "=3"}),
                StartsWith(std::string("--set: transmission.ratio.") + index +
                           ": transmission.ratio has no item " + index))
        << index;
  }
}

/// A seeded generator of hostile --set arguments: key fragments, separators, indices far beyond
/// any size, and YAML values of every kind. Every outcome is a loaded config or a ConfigError.
TEST_F(ConfigHardening, FuzzedSetArgumentsNeverEscapeAsAnotherException) {
  std::ofstream(path_) << kValid;
  const std::vector<std::string> keys{"loop",
                                      "rate_hz",
                                      "transmission",
                                      "ratio",
                                      "reference",
                                      "axis",
                                      "hardware",
                                      "motors",
                                      "dynamixel",
                                      "ids",
                                      "robot",
                                      "urdf",
                                      "log",
                                      "path",
                                      "",
                                      "x",
                                      "0",
                                      "5",
                                      "6",
                                      "18446744073709551616",
                                      "-1",
                                      "[0]",
                                      "*a",
                                      "&a",
                                      "~"};
  const std::vector<std::string> values{"",
                                        "1",
                                        "-1",
                                        "1e400",
                                        "nan",
                                        ".inf",
                                        "abc",
                                        "[1,2]",
                                        "[1, 2, 3, 4, 5, 6]",
                                        "{a: 1}",
                                        "[",
                                        "{",
                                        "!!binary x",
                                        "*x",
                                        "&x 1",
                                        "18446744073709551616",
                                        "\"\\x00\"",
                                        "~",
                                        "[[[[[[[[",
                                        "- a\n- b",
                                        "a: b: c",
                                        "'",
                                        "? x",
                                        "%YAML"};
  std::mt19937_64 rng(8);
  int errors = 0;
  for (int n = 0; n < 3000; ++n) {
    std::vector<std::string> overrides;
    const int count = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < count; ++k) {
      std::string arg;
      const int depth = 1 + static_cast<int>(rng() % 4);
      for (int d = 0; d < depth; ++d) arg += (d ? "." : "") + keys[rng() % keys.size()];
      if (rng() % 10 != 0) arg += "=" + values[rng() % values.size()];
      overrides.push_back(arg);
    }
    try {
      (void)load_config(path_, overrides);
    } catch (const ConfigError& e) {
      expect_one_short_line(e.what());
      ++errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not a ConfigError: " << e.what() << " from " << overrides[0];
    }
  }
  EXPECT_GT(errors, 1000);  // the generator is hostile enough to matter
}

/// Random command lines: parse_command_line answers with a code (0 or 2) or a CommandLine,
/// and never throws.
TEST(CommandLineFuzz, EveryParseEndsInZeroTwoOrARun) {
  const std::vector<std::string> words{"--config",
                                       "--duration",
                                       "--fast",
                                       "--set",
                                       "--log",
                                       "--summary-json",
                                       "--check-config",
                                       "--help",
                                       "--version",
                                       "-x",
                                       "--",
                                       "1",
                                       "-1",
                                       "nan",
                                       "inf",
                                       "1e400",
                                       "0x10",
                                       "a=b",
                                       "c.yaml",
                                       "",
                                       "--duration=5",
                                       "--set=a=1",
                                       "-h",
                                       "--config=",
                                       "\xff\xfe",
                                       "18446744073709551616"};
  std::mt19937_64 rng(9);
  for (int n = 0; n < 3000; ++n) {
    std::vector<std::string> args{"teleopd"};
    const int count = static_cast<int>(rng() % 7);
    for (int k = 0; k < count; ++k) args.push_back(words[rng() % words.size()]);
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    std::ostringstream out, err;
    try {
      const CommandLine cli =
          parse_command_line(static_cast<int>(argv.size()), argv.data(), out, err);
      if (cli.exit_now) {
        EXPECT_TRUE(*cli.exit_now == 0 || *cli.exit_now == 2) << *cli.exit_now;
      } else {
        EXPECT_TRUE(std::isfinite(cli.duration_s) && cli.duration_s >= 0.0);
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "threw " << e.what();
    }
  }
}

}  // namespace
}  // namespace teleop::app
