// Is the UR5e (arm, gripper, camera) at q clear of the cabinet walls and of every occupied or
// unobserved map cell (unobserved is an obstacle, paper §III)? ROS-free.
//
// Each collision shape is covered by spheres (capsules: spheres along the axis, spaced at most half
// a radius apart; boxes: one sphere per sub-box of at most 3 cm), so every test is a point-to-box
// distance: against the five wall boxes and against the cells inside each sphere's bounding box.
// Sampled spheres are inflated so that they contain the shape they stand for (conservative).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "retrieval_core/ur5e_model.h"
#include "retrieval_core/world_model.h"

namespace viewpoint_selection {

struct AlignedBox {
  Eigen::Vector3d min, max;
};

// Floor, top, two sides and back of the cabinet, in the cabinet frame (open at x = 0).
std::vector<AlignedBox> cabinetWalls(const retrieval_core::Cabinet& cabinet);

double pointBoxDistance(const Eigen::Vector3d& p, const AlignedBox& box);

class ArmCollisionChecker {
 public:
  ArmCollisionChecker(const retrieval_core::UR5eModel& model, double margin = 0.01);

  // True when no shape at q touches a wall box or an occupied/unobserved cell (within the margin).
  bool isFree(const retrieval_core::WorldModel& map, const retrieval_core::JointVector& q) const;

 private:
  struct Sphere {
    size_t shape;            // index into model.collisionShapes()
    Eigen::Vector3d centre;  // in the shape's own frame (LinkShape::local applied by shapePoses)
    double radius;
  };
  const retrieval_core::UR5eModel& model_;
  double margin_;
  std::vector<Sphere> spheres_;
};

}  // namespace viewpoint_selection
