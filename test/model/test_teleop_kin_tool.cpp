// teleop-kin as a script would run it: JSON on stdout, errors on stderr with exit code 2.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

struct ToolRun {
  std::string out;
  int exit_code{-1};
};

ToolRun run(const std::string& args) {
  const std::string cmd = std::string(TELEOP_BINARY_DIR) + "/teleop-kin " + args + " 2>/dev/null";
  ToolRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), static_cast<int>(buf.size()), pipe) != nullptr) r.out += buf.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// The numbers of the JSON array after "key":[ (flat arrays only).
std::vector<double> array_after(const std::string& json, const std::string& key) {
  std::vector<double> v;
  auto at = json.find("\"" + key + "\":[");
  if (at == std::string::npos) return v;
  const char* p = json.c_str() + at + key.size() + 4;
  while (*p != ']' && *p != '\0') {
    char* end = nullptr;
    v.push_back(std::strtod(p, &end));
    p = (*end == ',') ? end + 1 : end;
  }
  return v;
}

constexpr double kPrintTol = 1e-15;  // %.17g round-trips doubles [m]

std::string symmetric() {
  return std::string(" --urdf ") + TELEOP_SOURCE_DIR + "/urdf/dental_symmetric.urdf";
}

TEST(TeleopKin, FkPrintsPositionAndQuaternion) {
  const ToolRun r = run("fk 0 0 0 0 0 0");
  ASSERT_EQ(r.exit_code, 0);
  // Zero pose of the asymmetric arm: (l3 + l4 + l5, 0, l0 + l2 − l6), drill down (x-turn by π).
  const std::vector<double> p = array_after(r.out, "position");
  ASSERT_EQ(p.size(), 3U) << r.out;
  EXPECT_NEAR(p[0], 0.0775 + 0.0975 + 0.07402, kPrintTol);
  EXPECT_NEAR(p[1], 0.0, kPrintTol);
  EXPECT_NEAR(p[2], 0.100 + 0.0905 - 0.11839, kPrintTol);
  const std::vector<double> q = array_after(r.out, "quaternion");
  ASSERT_EQ(q.size(), 4U) << r.out;
  EXPECT_NEAR(std::abs(q[0]), 1.0, kPrintTol);
  const ToolRun s = run("fk 0 0 0 0 0 0" + symmetric());
  ASSERT_EQ(s.exit_code, 0);
  const std::vector<double> ps = array_after(s.out, "position");
  ASSERT_EQ(ps.size(), 3U) << s.out;
  EXPECT_NEAR(ps[0], 0.0535 + 0.0978 + 0.1784, kPrintTol);
  EXPECT_NEAR(ps[2], 0.100, kPrintTol);
}

TEST(TeleopKin, IkStatusesAndSelection) {
  const ToolRun ok = run("ik 0.24902 0 0.07211 1 0 0 0");
  ASSERT_EQ(ok.exit_code, 0);
  EXPECT_THAT(ok.out, StartsWith("{\"status\":\"ok\",\"solutions\":[["));
  EXPECT_THAT(ok.out, Not(HasSubstr("\"selected\":null")));
  EXPECT_THAT(run("ik 1 0 0 0 0 0 1").out, HasSubstr("\"status\":\"unreachable\""));
  const ToolRun bad = run("ik 0.24902 0 0.07211 1 0 0 0.1");
  EXPECT_THAT(bad.out,
              HasSubstr("\"status\":\"invalid_target\",\"solutions\":[],\"selected\":null"));
  // A pure-w quaternion of norm 2: a unit-norm formula would turn it into the identity.
  EXPECT_THAT(run("ik 0.24902 0 0.07211 0 0 0 2").out, HasSubstr("\"status\":\"invalid_target\""));
  EXPECT_THAT(run("ik 0.24902 0 0.07211 0 0 0 1.000001").out,
              HasSubstr("\"status\":\"invalid_target\""));
  EXPECT_THAT(run("ik 0.2 0 0.2 0 0 0 1 --seed 0 0 0 0 0.5 0" + symmetric()).out,
              HasSubstr("\"status\""));
}

TEST(TeleopKin, JacobianAndWorkspace) {
  EXPECT_THAT(run("jacobian 0 0.1 0.2 0.3 0.4 0.5").out, HasSubstr("\"jacobian\":[["));
  const ToolRun w = run("workspace --plane xz --samples 16");
  ASSERT_EQ(w.exit_code, 0);
  EXPECT_THAT(w.out, StartsWith("q2_rad,q3_rad,wrist_x_m,wrist_z_m,tool_x_m,tool_z_m\n"));
  EXPECT_EQ(std::count(w.out.begin(), w.out.end(), '\n'), 17);
}

TEST(TeleopKin, ErrorsExitTwo) {
  EXPECT_EQ(run("fk 1 2").exit_code, 2);
  EXPECT_EQ(run("fk 0 0 0 0 0 zero").exit_code, 2);
  EXPECT_EQ(run("bogus").exit_code, 2);
  EXPECT_EQ(run("fk 0 0 0 0 0 0 --urdf /nonexistent.urdf").exit_code, 2);
  EXPECT_EQ(run("workspace --plane xy").exit_code, 2);
  EXPECT_EQ(run("fk 0 0 0 0 0 0 --urdf /nonexistent.urdf").out, "");
}

}  // namespace
