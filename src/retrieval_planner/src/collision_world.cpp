#include "retrieval_planner/collision_world.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace retrieval_planner {

using retrieval_core::CellState;
using retrieval_core::LinkShape;
using retrieval_core::VoxelSet;

std::shared_ptr<fcl::CollisionGeometryd> objectGeometry(const SceneObject& object, double shrink) {
  if (object.shape == retrieval_core::ShapeType::kCylinder)
    return std::make_shared<fcl::Cylinderd>(std::max(object.radius() - shrink, 1e-3),
                                            std::max(object.height() - 2 * shrink, 1e-3));
  return std::make_shared<fcl::Boxd>(std::max(object.size.x() - 2 * shrink, 1e-3),
                                     std::max(object.size.y() - 2 * shrink, 1e-3),
                                     std::max(object.size.z() - 2 * shrink, 1e-3));
}

namespace {

std::shared_ptr<fcl::CollisionObjectd> boxObject(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose) {
  auto obj = std::make_shared<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z()));
  obj->setTransform(pose);
  obj->computeAABB();
  return obj;
}

// Centre of an object's primitive (FCL shapes are centred) in the cabinet frame.
Eigen::Isometry3d objectCentre(const SceneObject& o) {
  Eigen::Isometry3d t = o.poseInCabinet();
  t.translation().z() += 0.5 * o.height();
  return t;
}

}  // namespace

CollisionWorld::CollisionWorld(const retrieval_core::UR5eModel& robot, const retrieval_core::WorldModel& map,
                               const CollisionWorldOptions& options)
    : robot_(robot), cabinet_(map.cabinet()), cabinet_pose_(map.cabinet().pose()), options_(options) {
  const auto& c = cabinet_;
  const double t = c.wall_thickness, d = c.depth, w = c.width, h = c.height;
  // The simulator's cabinet (ur5e_bullet_sim::cabinetPrimitives): parts from the opening plane
  // x = 0 backwards, as min/max corners in the cabinet frame.
  auto wall = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    Eigen::Isometry3d p = cabinet_pose_ * Eigen::Translation3d(0.5 * (lo + hi));
    walls_.push_back({boxObject(hi - lo, p), true});
  };
  wall({0, -w / 2 - t, -t}, {d + t, w / 2 + t, 0});     // floor
  wall({0, -w / 2 - t, h}, {d + t, w / 2 + t, h + t});  // top
  wall({0, w / 2, 0}, {d, w / 2 + t, h});               // left
  wall({0, -w / 2 - t, 0}, {d, -w / 2, h});             // right
  wall({d, -w / 2 - t, 0}, {d + t, w / 2 + t, h});      // back

  // Static obstacles: unknown space (WorldModel::unknownSpaceMask), and occupied cells no known
  // object explains (within the fitting margin).
  const auto& grid = map.grid();
  unknown_ = map.unknownSpaceMask();
  const std::vector<uint8_t> belongs = map.objectMask(options_.object_cell_margin);
  // The octree lives in the grid's own frame (its corner at the origin): its cells are then the
  // map's cells. In the cabinet frame they would not be: the octree's cells lie on a lattice of
  // whole multiples of the resolution, and the grid's origin is half a cell off that lattice when
  // the width spans an odd number of cells, which put every static cell half a cell aside.
  auto tree = std::make_shared<octomap::OcTree>(grid.resolution);
  auto held_tree = std::make_shared<octomap::OcTree>(grid.resolution);
  size_t held_cells = 0;
  const Eigen::Isometry3d grid_pose = cabinet_pose_ * Eigen::Translation3d(grid.origin);
  for (uint32_t cell = 0; cell < grid.size(); ++cell) {
    const bool unknown = unknown_[cell] && options_.unobserved_is_obstacle;
    if (!unknown && !(map.state(cell) == CellState::kOccupied && !belongs[cell])) continue;
    const Eigen::Vector3d p = grid.centre(cell) - grid.origin;
    tree->updateNode(octomap::point3d(p.x(), p.y(), p.z()), true, true);
    ++num_static_cells_;
    FringeCell fringe;
    if (unknown)
      for (const auto& e : map.objects)
        if (map.cellMeets(cell, e.model)) fringe.filled_by.push_back(e.model.name);
    if (fringe.filled_by.empty()) {
      held_tree->updateNode(octomap::point3d(p.x(), p.y(), p.z()), true, true);
      ++held_cells;
      continue;
    }
    fringe.box = boxObject(Eigen::Vector3d::Constant(grid.resolution), grid_pose * Eigen::Translation3d(p));
    fringe_.push_back(std::move(fringe));
  }
  auto treeObject = [&](const std::shared_ptr<octomap::OcTree>& t) {
    t->updateInnerOccupancy();
    t->prune();
    auto obj = std::make_shared<fcl::CollisionObjectd>(std::make_shared<fcl::OcTreed>(t));
    obj->setTransform(grid_pose);
    obj->computeAABB();
    return obj;
  };
  if (num_static_cells_ > 0) {
    static_index_ = static_cast<int>(walls_.size());
    walls_.push_back({treeObject(tree), true});
  }
  if (held_cells > 0) held_static_ = treeObject(held_tree);

  for (const LinkShape& s : robot_.collisionShapes()) {
    std::shared_ptr<fcl::CollisionGeometryd> g;
    if (s.type == LinkShape::Type::kCapsule)
      g = std::make_shared<fcl::Capsuled>(s.radius, s.length);
    else
      g = std::make_shared<fcl::Boxd>(s.box_size.x(), s.box_size.y(), s.box_size.z());
    robot_shapes_.push_back(std::make_shared<fcl::CollisionObjectd>(g));
  }
  std::vector<SceneObject> models;
  for (const auto& e : map.objects) models.push_back(e.model);
  setObjects(models);
}

std::shared_ptr<fcl::CollisionObjectd> CollisionWorld::makeObjectShape(const SceneObject& object, double shrink) const {
  auto obj = std::make_shared<fcl::CollisionObjectd>(objectGeometry(object, shrink));
  obj->setTransform(cabinet_pose_ * objectCentre(object));
  obj->computeAABB();
  return obj;
}

void CollisionWorld::setObjects(const std::vector<SceneObject>& objects) {
  object_models_ = objects;
  objects_.clear();
  for (const auto& o : objects) objects_.push_back({makeObjectShape(o, 0.0), true});
}

void CollisionWorld::setEnabled(size_t index, bool enabled) {
  if (index >= objects_.size()) throw std::out_of_range("CollisionWorld::setEnabled: no object " + std::to_string(index));
  objects_[index].enabled = enabled;
}

void CollisionWorld::setAllEnabled(bool enabled) {
  for (auto& o : objects_) o.enabled = enabled;
}

void CollisionWorld::setObjectPose(size_t index, const retrieval_core::Pose2D& pose) {
  if (index >= objects_.size()) throw std::out_of_range("CollisionWorld::setObjectPose: no object " + std::to_string(index));
  object_models_[index].pose = pose;
  objects_[index].object->setTransform(cabinet_pose_ * objectCentre(object_models_[index]));
  objects_[index].object->computeAABB();
}

namespace {

bool collides(fcl::CollisionObjectd& shape, const fcl::CollisionObjectd& other) {
  if (!shape.getAABB().overlap(other.getAABB())) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&shape, &other, request, result) > 0;
}

}  // namespace

int CollisionWorld::collidesWithWorld(fcl::CollisionObjectd& shape, bool static_cells) const {
  auto hit = [&](const Obstacle& o) { return o.enabled && collides(shape, *o.object); };
  for (size_t i = 0; i < walls_.size(); ++i)
    if ((static_cells || static_cast<int>(i) != static_index_) && hit(walls_[i])) return static_cast<int>(i);
  for (size_t i = 0; i < objects_.size(); ++i)
    if (hit(objects_[i])) return static_cast<int>(walls_.size() + i);
  return -1;
}

bool CollisionWorld::valid(const JointVector& q, const HeldObject* held) const {
  return firstCollision(q, held).empty();
}

std::string CollisionWorld::firstCollision(const JointVector& q, const HeldObject* held) const {
  if (!q.allFinite() || !robot_.withinLimits(q)) return "limits";
  auto name = [&](int obstacle) {
    static const char* kWalls[] = {"floor", "top", "left wall", "right wall", "back wall", "static cells"};
    if (obstacle < static_cast<int>(walls_.size())) return std::string(kWalls[std::min(obstacle, 5)]);
    return "object " + std::to_string(obstacle - static_cast<int>(walls_.size()));
  };
  const std::vector<Eigen::Isometry3d> poses = robot_.shapePoses(q);
  const auto& shapes = robot_.collisionShapes();
  for (size_t i = 0; i < poses.size() && i < robot_shapes_.size(); ++i) {
    if (shapes[i].frame == 0) continue;  // the base never moves; it stands clear of the cabinet
    robot_shapes_[i]->setTransform(poses[i]);
    robot_shapes_[i]->computeAABB();
    const int hit = collidesWithWorld(*robot_shapes_[i]);
    if (hit >= 0) return shapes[i].link + " (shape " + std::to_string(i) + ") vs " + name(hit);
  }
  if (held != nullptr) {
    fcl::CollisionObjectd obj = heldShape(q, *held);
    const int hit = collidesWithWorld(obj, false);
    if (hit >= 0) return "held object vs " + name(hit);
    if (heldMeetsStaticCells(obj, *held)) return "held object vs static cells";
  }
  return "";
}

bool CollisionWorld::heldMeetsStaticCells(fcl::CollisionObjectd& shape, const HeldObject& held) const {
  if (held_static_ && collides(shape, *held_static_)) return true;
  for (const FringeCell& f : fringe_) {
    const bool own = !held.model.name.empty() &&
                     std::find(f.filled_by.begin(), f.filled_by.end(), held.model.name) != f.filled_by.end();
    if (!own && collides(shape, *f.box)) return true;
  }
  return false;
}

fcl::CollisionObjectd CollisionWorld::heldShape(const JointVector& q, const HeldObject& held) const {
  const Eigen::Isometry3d grasp = robot_.forward(q) * robot_.tool0ToGrasp();
  fcl::CollisionObjectd obj(objectGeometry(held.model, options_.held_shrink));
  Eigen::Isometry3d centre = grasp * held.object_in_grasp;
  centre.translation() += centre.linear() * Eigen::Vector3d(0, 0, 0.5 * held.model.height() + options_.held_lift);
  obj.setTransform(centre);
  obj.computeAABB();
  return obj;
}

bool CollisionWorld::pathClearOf(const JointPath& path, const HeldObject* held, const SceneObject& object,
                                 double clearance, double max_step) const {
  auto obj = makeObjectShape(object, -clearance);
  fcl::CollisionRequestd request;
  auto clearAt = [&](const JointVector& q) {
    if (!robotMisses(q, *obj)) return false;
    if (held == nullptr) return true;
    fcl::CollisionObjectd carried = heldShape(q, *held);
    if (!carried.getAABB().overlap(obj->getAABB())) return true;
    fcl::CollisionResultd result;
    return fcl::collide(&carried, obj.get(), request, result) == 0;
  };
  const double step = std::max(max_step, 1e-4);
  for (size_t k = 0; k < path.size(); ++k) {
    const JointVector& from = k == 0 ? path[0] : path[k - 1];
    const int n = k == 0 ? 1 : std::max(1, static_cast<int>(std::ceil((path[k] - from).cwiseAbs().maxCoeff() / step)));
    for (int i = 1; i <= n; ++i)
      if (!clearAt(from + (path[k] - from) * (static_cast<double>(i) / n))) return false;
  }
  return true;
}

bool CollisionWorld::robotClearOf(const JointVector& q, const SceneObject& object, double clearance) const {
  return robotMisses(q, *makeObjectShape(object, -clearance));
}

bool CollisionWorld::robotMisses(const JointVector& q, const fcl::CollisionObjectd& obj) const {
  const std::vector<Eigen::Isometry3d> poses = robot_.shapePoses(q);
  fcl::CollisionRequestd request;
  for (size_t i = 0; i < poses.size() && i < robot_shapes_.size(); ++i) {
    robot_shapes_[i]->setTransform(poses[i]);
    robot_shapes_[i]->computeAABB();
    if (!robot_shapes_[i]->getAABB().overlap(obj.getAABB())) continue;
    fcl::CollisionResultd result;
    if (fcl::collide(robot_shapes_[i].get(), &obj, request, result) > 0) return false;
  }
  return true;
}

bool CollisionWorld::segmentValid(const JointVector& a, const JointVector& b, const HeldObject* held,
                                  double max_step) const {
  const double dist = (b - a).cwiseAbs().maxCoeff();
  const int n = std::max(1, static_cast<int>(std::ceil(dist / std::max(max_step, 1e-4))));
  for (int i = 1; i <= n; ++i)
    if (!valid(a + (b - a) * (static_cast<double>(i) / n), held)) return false;
  return true;
}

bool CollisionWorld::pathValid(const JointPath& path, const HeldObject* held, double max_step) const {
  if (path.empty()) return false;
  if (!valid(path.front(), held)) return false;
  for (size_t i = 1; i < path.size(); ++i)
    if (!segmentValid(path[i - 1], path[i], held, max_step)) return false;
  return true;
}

}  // namespace retrieval_planner
