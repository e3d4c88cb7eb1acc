// The scene model: a cabinet (the known workspace box) and the objects standing in it.
// Frames: the robot base frame `base_link` (= `world` here); the cabinet frame has its origin at the
// centre of the front edge of the inner floor, x pointing into the cabinet, y to the left, z up.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "retrieval_core/types.h"

namespace retrieval_core {

enum class ShapeType { kBox, kCylinder };

const char* shapeName(ShapeType shape);

struct Cabinet {
  // Cabinet frame in the robot base frame (x, y, z, yaw only: the cabinet stands level).
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
  double depth = 0.6;           // inner size along cabinet x (into the cabinet)
  double width = 0.9;           // inner size along cabinet y
  double height = 0.4;          // inner size along cabinet z
  double wall_thickness = 0.03;

  Eigen::Isometry3d pose() const;  // cabinet frame -> base frame
  // True when a cabinet-frame point lies inside the inner box (with an optional inward margin).
  bool containsInner(const Eigen::Vector3d& p_cabinet, double margin = 0.0) const;
};

struct SceneObject {
  std::string name;       // unique in the scene
  std::string cls;        // class name, e.g. "soup_can"
  ShapeType shape = ShapeType::kCylinder;
  // Box: full extents along the object's x, y, z. Cylinder: (2r, 2r, h).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Pose2D pose;            // in the cabinet frame; the object stands upright on the floor
  bool target = false;

  double radius() const { return 0.5 * size.x(); }   // cylinders only
  double height() const { return size.z(); }
  // Radius of the smallest vertical cylinder holding the object (its footprint's bounding circle).
  double footprintRadius() const;
  // Object frame (centre of its bottom face) in the cabinet frame.
  Eigen::Isometry3d poseInCabinet() const;
  // True when the point (x, y) of the cabinet floor lies inside the footprint, grown by `margin`.
  bool footprintContains(double x, double y, double margin = 0.0) const;
};

// `o` grown by `margin` on every side but its bottom (it still stands on the floor).
SceneObject grownBy(SceneObject o, double margin);

struct Scene {
  std::string name;
  Cabinet cabinet;
  std::vector<SceneObject> objects;

  // Object label as the camera reports it: index in `objects` + 1 (0 means "no object").
  static int labelOf(size_t index) { return static_cast<int>(index) + 1; }
  const SceneObject* target() const;  // nullptr when there is none
  int targetIndex() const;            // -1 when there is none
  const SceneObject* find(const std::string& name) const;
};

// Exact test for two footprints (box/box by separating axes, cylinder/box and cylinder/cylinder
// exactly), grown by `clearance` on each side.
bool footprintsOverlap(const SceneObject& a, const SceneObject& b, double clearance = 0.0);

}  // namespace retrieval_core
