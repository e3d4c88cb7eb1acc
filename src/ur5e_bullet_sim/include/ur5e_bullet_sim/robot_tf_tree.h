// The transforms of a URDF's kinematic tree, as robot_state_publisher publishes them: each joint's
// parent -> child link, fixed joints once, moving joints (revolute, continuous, prismatic) at given
// positions. The driver publishes the arm's tf from it at each joint state and cloud stamp. ROS-free
// (urdfdom).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace ur5e_bullet_sim {

struct LinkTransform {
  std::string parent, child;
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  // child frame in the parent frame
};

class RobotTfTree {
 public:
  // Throws std::invalid_argument when the XML is no URDF or holds a joint type tf cannot show
  // (floating, planar).
  explicit RobotTfTree(const std::string& urdf_xml);

  const std::string& root() const { return root_; }
  const std::vector<LinkTransform>& fixedTransforms() const { return fixed_; }
  // Names of the moving joints, sorted by name.
  std::vector<std::string> movingJoints() const;
  // True when a moving joint drives `frame` (frames only this tree's moving joints publish).
  bool movingChild(const std::string& frame) const;

  // Every moving joint's transform at the given named positions; false (with the joint named)
  // when one of the moving joints is not among `names` or its position is not finite.
  bool movingTransforms(const std::vector<std::string>& names, const std::vector<double>& positions,
                        std::vector<LinkTransform>* out, std::string* error) const;

 private:
  struct MovingJoint {
    std::string name, parent, child;
    Eigen::Isometry3d origin;
    Eigen::Vector3d axis;
    bool prismatic = false;
  };
  std::string root_;
  std::vector<LinkTransform> fixed_;
  std::vector<MovingJoint> moving_;
};

}  // namespace ur5e_bullet_sim
