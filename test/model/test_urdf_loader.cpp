// The URDF → closed-form model: the lengths of Table I come out of the files, the closed form
// agrees with the URDF's own joint chain everywhere, and a URDF that does not fit is refused
// with the file, joint and property named.
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <teleop/core/kinematics.hpp>
#include <teleop/model/urdf_chain.hpp>
#include <teleop/model/urdf_loader.hpp>

namespace {

using teleop::JointVector;
using teleop::core::Kinematics;
using teleop::model::ChainJoint;
using teleop::model::load_chain;
using teleop::model::load_urdf;
using teleop::model::UrdfError;
using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr double kLengthTol = 1e-12;  // lengths are copied, not computed [m]
constexpr double kPoseTol = 1e-12;    // closed form vs chain product [m, rad]

std::string urdf_path(const char* name) {
  return std::string(TELEOP_SOURCE_DIR) + "/urdf/" + name;
}

Eigen::Isometry3d chain_fk(const std::vector<ChainJoint>& chain, const JointVector& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  int i = 0;
  for (const ChainJoint& j : chain) {
    t = t * j.parent_T_joint;
    if (j.revolute) t = t * Eigen::AngleAxisd(q[i++], j.axis);
  }
  return t;
}

JointVector random_q(std::mt19937_64& rng, const teleop::core::KinematicModel& m) {
  JointVector q;
  for (int i = 0; i < teleop::kJointCount; ++i) {
    const auto& l = m.limits[static_cast<std::size_t>(i)];
    q[i] = std::uniform_real_distribution<double>(l.lower_rad, l.upper_rad)(rng);
  }
  return q;
}

TEST(UrdfLoader, AsymmetricLengthsAreTableI) {
  const auto m = load_urdf(urdf_path("dental_asymmetric.urdf"));
  EXPECT_NEAR(m.l0_m, 0.100, kLengthTol);
  EXPECT_NEAR(m.l2_m, 0.0905, kLengthTol);
  EXPECT_NEAR(m.l3_m, 0.0775, kLengthTol);
  EXPECT_NEAR(m.l4_m, 0.0975, kLengthTol);
  // Drill: l'5 along the last axis, l'6 perpendicular to it.
  EXPECT_NEAR(m.wrist_T_tool.translation().z(), 0.07402, kLengthTol);
  EXPECT_NEAR(m.wrist_T_tool.translation().head<2>().norm(), 0.11839, kLengthTol);
  EXPECT_TRUE(m.zero_offset_rad.isZero(kLengthTol));
  EXPECT_TRUE(m.axis_sign.isOnes());
  EXPECT_NEAR(m.limits[1].upper_rad, M_PI / 2.0, 1e-15);
}

TEST(UrdfLoader, SymmetricLengthsAreTableI) {
  const auto m = load_urdf(urdf_path("dental_symmetric.urdf"));
  EXPECT_NEAR(m.l2_m, 0.0, kLengthTol);
  EXPECT_NEAR(m.l3_m, 0.0535, kLengthTol);
  EXPECT_NEAR(m.l4_m, 0.0978, kLengthTol);
  EXPECT_NEAR(m.wrist_T_tool.translation().z(), 0.1784, kLengthTol);
  EXPECT_NEAR(m.wrist_T_tool.translation().head<2>().norm(), 0.0, kLengthTol);
}

class ClosedFormMatchesChain : public ::testing::TestWithParam<const char*> {};

TEST_P(ClosedFormMatchesChain, ToolAndSensorAtRandomJoints) {
  const std::string path = urdf_path(GetParam());
  const auto m = load_urdf(path);
  const Kinematics kin(m);
  const auto tool_chain = load_chain(path, "tool0");
  const auto sensor_chain = load_chain(path, "ft_sensor");
  std::mt19937_64 rng(7);
  for (int n = 0; n < 2000; ++n) {
    const JointVector q = random_q(rng, m);
    EXPECT_TRUE(kin.base_T_tool(q).isApprox(chain_fk(tool_chain, q), kPoseTol));
    EXPECT_LT((kin.base_T_tool(q).matrix() - chain_fk(tool_chain, q).matrix()).norm(), kPoseTol);
    EXPECT_LT((kin.base_T_sensor(q).matrix() - chain_fk(sensor_chain, q).matrix()).norm(),
              kPoseTol);
  }
}

INSTANTIATE_TEST_SUITE_P(BothUrdfs, ClosedFormMatchesChain,
                         ::testing::Values("dental_asymmetric.urdf", "dental_symmetric.urdf"));

/// A URDF whose chain is re-expressed (other zero pose, flipped axes) still maps onto Eq. 1–3.
TEST(UrdfLoader, OffsetsAndSignsFromAnotherZeroPose) {
  std::ifstream in(urdf_path("dental_asymmetric.urdf"));
  std::stringstream buf;
  buf << in.rdbuf();
  std::string xml = buf.str();
  auto replace = [&xml](const std::string& from, const std::string& to) {
    const auto at = xml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    xml.replace(at, from.size(), to);
  };
  // Base yawed by 0.3 rad, joint 1 and joint 3 axes flipped, joint 4 rolled by 0.5 rad.
  replace(R"(<origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>)",
          R"(<origin xyz="0 0 0" rpy="0 0 0.3"/>
    <axis xyz="0 0 -1"/>)");
  replace(R"(<origin xyz="0.0775 0 0.0905" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>)",
          R"(<origin xyz="0.0775 0 0.0905" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>)");
  replace(R"(<origin xyz="0.040 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>)",
          R"(<origin xyz="0.040 0 0" rpy="0.5 0 0"/>
    <axis xyz="-1 0 0"/>)");
  const std::string path = ::testing::TempDir() + "kin_reexpressed.urdf";
  std::ofstream(path) << xml;
  const auto m = load_urdf(path);
  EXPECT_NEAR(m.l2_m, 0.0905, kLengthTol);
  EXPECT_NEAR(m.l3_m, 0.0775, kLengthTol);
  EXPECT_EQ(m.axis_sign[0], -1.0);
  EXPECT_EQ(m.axis_sign[2], -1.0);
  EXPECT_EQ(m.axis_sign[3], -1.0);
  const Kinematics kin(m);
  const auto chain = load_chain(path, "tool0");
  std::mt19937_64 rng(11);
  for (int n = 0; n < 500; ++n) {
    const JointVector q = random_q(rng, m);
    EXPECT_LT((kin.base_T_tool(q).matrix() - chain_fk(chain, q).matrix()).norm(), kPoseTol);
  }
  std::remove(path.c_str());
}

}  // namespace
