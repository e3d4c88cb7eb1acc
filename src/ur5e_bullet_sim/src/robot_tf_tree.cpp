#include "ur5e_bullet_sim/robot_tf_tree.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <stdexcept>

namespace ur5e_bullet_sim {

namespace {

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

}  // namespace

RobotTfTree::RobotTfTree(const std::string& urdf_xml) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model || !model->getRoot()) throw std::invalid_argument("the robot description does not parse as URDF");
  root_ = model->getRoot()->name;
  for (const auto& [name, joint] : model->joints_) {
    const Eigen::Isometry3d origin = toEigen(joint->parent_to_joint_origin_transform);
    switch (joint->type) {
      case urdf::Joint::FIXED:
        fixed_.push_back({joint->parent_link_name, joint->child_link_name, origin});
        break;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC: {
        const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
        if (!(axis.norm() > 0.0)) throw std::invalid_argument("joint '" + name + "' has a zero axis");
        moving_.push_back({name, joint->parent_link_name, joint->child_link_name, origin, axis.normalized(),
                           joint->type == urdf::Joint::PRISMATIC});
        break;
      }
      default:
        throw std::invalid_argument("joint '" + name + "' is floating, planar or of unknown type: no tf for it");
    }
  }
}

std::vector<std::string> RobotTfTree::movingJoints() const {
  std::vector<std::string> names;
  for (const MovingJoint& j : moving_) names.push_back(j.name);
  return names;
}

bool RobotTfTree::movingChild(const std::string& frame) const {
  for (const MovingJoint& j : moving_)
    if (j.child == frame) return true;
  return false;
}

bool RobotTfTree::movingTransforms(const std::vector<std::string>& names, const std::vector<double>& positions,
                                   std::vector<LinkTransform>* out, std::string* error) const {
  out->clear();
  for (const MovingJoint& j : moving_) {
    size_t i = 0;
    while (i < names.size() && names[i] != j.name) ++i;
    if (i >= names.size() || i >= positions.size() || !std::isfinite(positions[i])) {
      *error = "no finite position for joint '" + j.name + "'";
      return false;
    }
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.prismatic)
      motion.translation() = positions[i] * j.axis;
    else
      motion.linear() = Eigen::AngleAxisd(positions[i], j.axis).toRotationMatrix();
    out->push_back({j.parent, j.child, j.origin * motion});
  }
  return true;
}

}  // namespace ur5e_bullet_sim
