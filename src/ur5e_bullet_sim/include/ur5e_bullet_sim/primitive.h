// A solid the camera can see and the arm can hit: a box or a z-axis cylinder, centred on its pose.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>

namespace ur5e_bullet_sim {

struct Primitive {
  enum class Type { kBox, kCylinder };
  Type type = Type::kBox;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre in base_link; cylinder axis = z
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box: half sizes; cylinder: (r, r, h/2)
  uint32_t label = 0;                                      // camera label (0 = walls, floor)
  std::string name;                                        // "cabinet_left_wall", object name, ...
};

}  // namespace ur5e_bullet_sim
