#include <fstream>

#include <urdf_parser/urdf_parser.h>

#include <teleop/model/urdf_chain.hpp>
#include <teleop/model/urdf_loader.hpp>

namespace teleop::model {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const Eigen::Quaterniond r{pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z};
  t.linear() = r.normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d{pose.position.x, pose.position.y, pose.position.z};
  return t;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw UrdfError(path + ": " + what);
}

ChainJoint to_chain_joint(const std::string& path, const urdf::Joint& joint) {
  ChainJoint out;
  out.name = joint.name;
  out.parent_T_joint = to_isometry(joint.parent_to_joint_origin_transform);
  const std::string where = "joint '" + joint.name + "': ";
  if (joint.type == urdf::Joint::FIXED) return out;
  if (joint.type != urdf::Joint::REVOLUTE) {
    fail(path, where + "type: must be revolute or fixed (the closed form has six revolute joints)");
  }
  out.revolute = true;
  const Eigen::Vector3d axis{joint.axis.x, joint.axis.y, joint.axis.z};
  if (!(axis.norm() > kStructureTolerance)) fail(path, where + "axis: zero length");
  out.axis = axis.normalized();
  if (!joint.limits) fail(path, where + "limit: missing");
  out.limits.lower_rad = joint.limits->lower;
  out.limits.upper_rad = joint.limits->upper;
  out.limits.velocity_rad_s = joint.limits->velocity;
  out.limits.effort_Nm = joint.limits->effort;
  if (!(out.limits.lower_rad < out.limits.upper_rad)) {
    fail(path, where + "limit: lower must be below upper");
  }
  if (!(out.limits.velocity_rad_s > 0.0)) fail(path, where + "limit: velocity must be positive");
  if (!(out.limits.effort_Nm > 0.0)) fail(path, where + "limit: effort must be positive");
  return out;
}

}  // namespace

std::vector<ChainJoint> load_chain(const std::string& path, const std::string& tip_link) {
  if (!std::ifstream(path).good()) fail(path, "cannot be read");
  const urdf::ModelInterfaceSharedPtr robot = urdf::parseURDFFile(path);
  if (!robot) fail(path, "not a valid URDF (urdfdom could not parse it)");
  urdf::LinkConstSharedPtr link = robot->getLink(tip_link);
  if (!link) fail(path, "link '" + tip_link + "': missing");
  if (!robot->getLink(kBaseLink)) fail(path, std::string("link '") + kBaseLink + "': missing");

  std::vector<ChainJoint> reversed;
  while (link->name != kBaseLink) {
    if (!link->parent_joint) {
      fail(path, "link '" + tip_link + "': not below " + kBaseLink);
    }
    reversed.push_back(to_chain_joint(path, *link->parent_joint));
    link = robot->getLink(link->parent_joint->parent_link_name);
    if (!link) fail(path, "joint '" + reversed.back().name + "': parent link missing");
  }
  return {reversed.rbegin(), reversed.rend()};
}

}  // namespace teleop::model
