// The robot as the renderer draws it: the URDF's box, cylinder and sphere primitives (visual or
// collision elements, parsed with urdfdom) with their materials' colours, and forward kinematics
// over the URDF's joints for drawing a configuration without tf (benchmark, tests). Mesh
// elements are counted and not drawn.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "retrieval_ros/marker_data.h"

namespace retrieval_viz {

struct RobotShape {
  enum class Type { kBox, kCylinder, kSphere };
  std::string link;
  Type type = Type::kBox;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();            // full extents (cylinder: 2r, 2r, length along z)
  retrieval_ros::Rgba colour{0.7f, 0.7f, 0.7f, 1.0f};
};

class RobotModel {
 public:
  // From URDF text (robot_description); false with `error` when it does not parse.
  static bool fromUrdf(const std::string& xml, bool collision, RobotModel* model, std::string* error);

  const std::vector<RobotShape>& shapes() const { return shapes_; }
  const std::string& root() const { return root_; }
  // Links that carry shapes (those whose pose a picture needs).
  std::vector<std::string> drawnLinks() const;
  size_t skippedMeshes() const { return skipped_meshes_; }
  // Every link's pose in the root frame for joint positions by name (absent joints at 0; revolute,
  // continuous and prismatic joints move, the others are fixed).
  std::map<std::string, Eigen::Isometry3d> linkPoses(const std::map<std::string, double>& joints) const;

 private:
  struct Joint {
    std::string name, parent, child;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    enum class Kind { kFixed, kRevolute, kPrismatic } kind = Kind::kFixed;
  };
  std::vector<RobotShape> shapes_;
  std::vector<Joint> joints_;  // parents before children
  std::string root_;
  size_t skipped_meshes_ = 0;
};

}  // namespace retrieval_viz
