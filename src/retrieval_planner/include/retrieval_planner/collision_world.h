// FCL collision world for motion validity: the cabinet walls as boxes, the map's static obstacles
// (unobserved cells, and occupied cells no known object explains) as an fcl::OcTree, the movable
// objects as primitives that can be switched off one by one, and the robot's link shapes (capsules,
// boxes) plus an optional held object. The OMPL state validity checker calls valid().
#pragma once

#include <fcl/fcl.h>

#include <memory>
#include <vector>

#include "retrieval_core/scene.h"
#include "retrieval_core/types.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_core/world_model.h"

namespace retrieval_planner {

using retrieval_core::JointPath;
using retrieval_core::JointVector;
using retrieval_core::SceneObject;

// An object carried by the gripper: its model and the object frame (centre of its bottom face) in
// the grasp frame.
struct HeldObject {
  SceneObject model;
  Eigen::Isometry3d object_in_grasp = Eigen::Isometry3d::Identity();
};

struct CollisionWorldOptions {
  bool unobserved_is_obstacle = true;
  // Occupied cells within this distance of a known object's primitive belong to that object
  // (they move with it) rather than to the static obstacles.
  double object_cell_margin = 0.015;
  // The held object is checked shrunk by held_shrink and lifted by held_lift, so that sliding it
  // over the floor it stood on is not a collision; anything dipping deeper than their sum is (the
  // simulator tolerates 1 mm).
  double held_shrink = 0.0003;
  double held_lift = 0.0005;
};

class CollisionWorld {
 public:
  CollisionWorld(const retrieval_core::UR5eModel& robot, const retrieval_core::WorldModel& map,
                 const CollisionWorldOptions& options = {});

  // Movable objects (cabinet frame), all enabled; replaces any previous set.
  void setObjects(const std::vector<SceneObject>& objects);
  size_t numObjects() const { return objects_.size(); }
  void setEnabled(size_t index, bool enabled);
  void setAllEnabled(bool enabled);
  // Moves object `index` (the search moves objects; the map's static part stays).
  void setObjectPose(size_t index, const retrieval_core::Pose2D& pose);

  // The map's unknown space (WorldModel::unknownSpaceMask), per cell; an obstacle when
  // unobserved_is_obstacle.
  bool unknownSpace(uint32_t cell) const { return cell < unknown_.size() && unknown_[cell]; }

  // Robot (and held object) at q: inside the joint limits and free of walls, static obstacles and
  // enabled objects.
  bool valid(const JointVector& q, const HeldObject* held = nullptr) const;
  // The robot at q keeps clear of `object` (cabinet frame), whatever is enabled: a grasp must
  // surround the object it takes, not cut into it.
  // `clearance` grows the object (the simulator's Bullet shapes carry margins).
  bool robotClearOf(const JointVector& q, const SceneObject& object, double clearance = 0.003) const;
  // The robot along `path` (joint interpolation, at most `max_step` rad apart), and `held` carried
  // along it when given, keeps `clearance` from `object`, whatever is enabled.
  bool pathClearOf(const JointPath& path, const HeldObject* held, const SceneObject& object, double clearance,
                   double max_step) const;
  // What makes q invalid, for messages ("" when valid): "limits", or "<shape index> vs <obstacle>".
  std::string firstCollision(const JointVector& q, const HeldObject* held = nullptr) const;
  // Every configuration along the linear joint interpolation, at most `max_step` rad apart.
  bool segmentValid(const JointVector& a, const JointVector& b, const HeldObject* held = nullptr,
                    double max_step = 0.02) const;
  bool pathValid(const JointPath& path, const HeldObject* held = nullptr, double max_step = 0.02) const;

  const retrieval_core::UR5eModel& robot() const { return robot_; }
  const retrieval_core::Cabinet& cabinet() const { return cabinet_; }
  size_t numStaticCells() const { return num_static_cells_; }

 private:
  struct Obstacle {
    std::shared_ptr<fcl::CollisionObjectd> object;
    bool enabled = true;
  };
  std::shared_ptr<fcl::CollisionObjectd> makeObjectShape(const SceneObject& object, double shrink) const;
  // The robot at q does not touch `obj`.
  bool robotMisses(const JointVector& q, const fcl::CollisionObjectd& obj) const;
  // The held object's shape where the gripper at q carries it.
  fcl::CollisionObjectd heldShape(const JointVector& q, const HeldObject& held) const;
  // Index of the first obstacle hit: walls/static first, then objects offset by walls_.size(); -1: none.
  // `static_cells` false leaves the static octree out.
  int collidesWithWorld(fcl::CollisionObjectd& shape, bool static_cells = true) const;
  // The held shape meets static cells, leaving out the unknown cells its own object (found by name
  // among the map's objects) partly fills where the map has it: see held_static_.
  bool heldMeetsStaticCells(fcl::CollisionObjectd& shape, const HeldObject& held) const;

  const retrieval_core::UR5eModel& robot_;
  retrieval_core::Cabinet cabinet_;
  Eigen::Isometry3d cabinet_pose_;
  CollisionWorldOptions options_;
  std::vector<uint8_t> unknown_;
  std::vector<Obstacle> walls_;  // walls and the static octree: always enabled
  int static_index_ = -1;        // the static octree's place in walls_ (-1: no static cells)
  // What a held object checks instead of the static octree. An unknown cell that an object's estimate
  // only partly fills (its centre more than half a cell outside, so unknown space) stays unknown for
  // good: the rest of it is hidden behind the object from every view, e.g. at a yawed box's back
  // corner. The held object itself cannot collide with such a cell of its own: it is standing in it,
  // and carries its own shape out of it. So a held object meets the static cells but those (the
  // fringe), and of the fringe the cells no part of it filled. The robot's links and other objects'
  // checks keep every static cell.
  struct FringeCell {
    std::shared_ptr<fcl::CollisionObjectd> box;
    std::vector<std::string> filled_by;  // names of the map's objects the cell meets
  };
  std::shared_ptr<fcl::CollisionObjectd> held_static_;  // the static cells but the fringe (may be null)
  std::vector<FringeCell> fringe_;
  std::vector<Obstacle> objects_;
  std::vector<SceneObject> object_models_;
  mutable std::vector<std::shared_ptr<fcl::CollisionObjectd>> robot_shapes_;
  size_t num_static_cells_ = 0;
};

// The object's FCL geometry (centred, as FCL wants) and the offset of its centre above its base.
std::shared_ptr<fcl::CollisionGeometryd> objectGeometry(const SceneObject& object, double shrink = 0.0);

}  // namespace retrieval_planner
