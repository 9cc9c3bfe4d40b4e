// A URDF that does not have the structure of Eq. 1–3 is refused at load time with a message
// naming the file, the joint (or link) and the property.
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <teleop/model/urdf_loader.hpp>

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::string shipped() {
  std::ifstream in(std::string(TELEOP_SOURCE_DIR) + "/urdf/dental_asymmetric.urdf");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

struct Misfit {
  const char* name;
  const char* from;      // text of the shipped URDF
  const char* to;        // its broken replacement
  const char* joint;     // expected in the message
  const char* property;  // expected in the message
};

class UrdfMisfit : public ::testing::TestWithParam<Misfit> {};

TEST_P(UrdfMisfit, NamesFileJointAndProperty) {
  const Misfit& c = GetParam();
  std::string xml = shipped();
  const auto at = xml.find(c.from);
  ASSERT_NE(at, std::string::npos) << c.from;
  xml.replace(at, std::string(c.from).size(), c.to);
  const std::string path = ::testing::TempDir() + "kin_misfit_" + c.name + ".urdf";
  std::ofstream(path) << xml;
  try {
    (void)teleop::model::load_urdf(path);
    ADD_FAILURE() << c.name << ": accepted";
  } catch (const teleop::model::UrdfError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr(path), HasSubstr(c.joint), HasSubstr(c.property)));
  }
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    Structure, UrdfMisfit,
    ::testing::Values(Misfit{"tilted_base", R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 0.1 1"/>)",
                             "joint 'joint_1'", "axis: not vertical"},
                      Misfit{"shoulder_off_axis", R"(<origin xyz="0 0 0.100" rpy="0 0 0"/>)",
                             R"(<origin xyz="0.01 0 0.100" rpy="0 0 0"/>)", "joint 'joint_2'",
                             "origin: axis does not meet joint 1's axis"},
                      Misfit{"elbow_skewed", R"(<origin xyz="0.0775 0 0.0905" rpy="0 0 0"/>)",
                             R"(<origin xyz="0.0775 0 0.0905" rpy="0.01 0 0"/>)", "joint 'joint_3'",
                             "axis: not parallel to joint 2"},
                      Misfit{"forearm_sideways", R"(<origin xyz="0.040 0 0" rpy="0 0 0"/>)",
                             R"(<origin xyz="0.040 0.01 0" rpy="0 0 0"/>)", "joint 'joint_5'",
                             "wrist centre not in the arm plane"},
                      Misfit{"wrist_not_meeting", R"(<origin xyz="0.0575 0 0" rpy="0 0 0"/>)",
                             R"(<origin xyz="0.0575 0 0.002" rpy="0 0 0"/>)", "joint 'joint_5'",
                             "origin: axis does not meet joint 4's axis"},
                      Misfit{"wrist_pitch_tilted", R"(<axis xyz="0 1 0"/>)",
                             R"(<axis xyz="0.1 1 0"/>)", "joint 'joint_5'",
                             "axis: not perpendicular to joint 4"},
                      Misfit{"prismatic", R"(<joint name="joint_4" type="revolute">)",
                             R"(<joint name="joint_4" type="prismatic">)", "joint 'joint_4'",
                             "type"},
                      Misfit{"limits_reversed",
                             R"(<limit lower="-2.6179938779914944" upper="2.6179938779914944")",
                             R"(<limit lower="2.6179938779914944" upper="-2.6179938779914944")",
                             "joint 'joint_3'", "limit: lower must be below upper"},
                      Misfit{"no_tool", R"(<child link="tool0"/>
    <origin xyz="0.07402 0 -0.11839" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="tool0"/>)",
                             R"(<child link="drill_tip"/>
    <origin xyz="0.07402 0 -0.11839" rpy="3.141592653589793 0 0"/>
  </joint>
  <link name="drill_tip"/>)",
                             "link 'tool0'", "missing"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(UrdfMisfit, UnreadableAndMalformedFiles) {
  EXPECT_THROW(
      {
        try {
          (void)teleop::model::load_urdf("/nonexistent/robot.urdf");
        } catch (const teleop::model::UrdfError& e) {
          EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.urdf: cannot be read"));
          throw;
        }
      },
      teleop::model::UrdfError);
  const std::string path = ::testing::TempDir() + "kin_malformed.urdf";
  std::ofstream(path) << "<robot name=\"x\"><link name=\"base_link\">";
  EXPECT_THROW((void)teleop::model::load_urdf(path), teleop::model::UrdfError);
  std::remove(path.c_str());
}

}  // namespace
