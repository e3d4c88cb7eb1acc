#include "retrieval_core/reachability.h"

#include <algorithm>
#include <cmath>

#include "retrieval_core/gripper.h"

namespace retrieval_core {

namespace {

// An upright object as a box in the base frame: boxes as they are, cylinders as their bounding
// box square to `yaw` (cabinet frame); lifted by `lift`, grown by `grow` on every side.
OrientedBox objectBox(const Cabinet& cabinet, const SceneObject& o, double yaw, double lift, double grow) {
  Eigen::Isometry3d base = o.poseInCabinet();
  if (o.shape == ShapeType::kCylinder)
    base = Eigen::Translation3d(base.translation()) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  return OrientedBox{o.name, cabinet.pose() * base * Eigen::Translation3d(0.0, 0.0, 0.5 * o.height() + lift),
                     o.size + Eigen::Vector3d::Constant(2.0 * grow)};
}

double approachYaw(const Eigen::Isometry3d& grasp_in_cabinet) {
  const Eigen::Vector3d a = grasp_in_cabinet.linear().col(2);
  // Top grasps have no horizontal approach: square the cylinder's box to the closing direction.
  if (std::hypot(a.x(), a.y()) < 1e-6) {
    const Eigen::Vector3d c = grasp_in_cabinet.linear().col(1);
    return std::atan2(c.y(), c.x());
  }
  return std::atan2(a.y(), a.x());
}

// The robot (and, with `carried_in_grasp`, the object in the hand) at q clear of the walls.
bool configurationClear(const UR5eModel& model, const JointVector& q, const std::vector<OrientedBox>& walls,
                        const ReachabilityParams& params, const OrientedBox* carried_in_grasp) {
  if (!model.withinLimits(q) || !armClearsBoxes(model, q, walls, params.wall_clearance)) return false;
  if (carried_in_grasp == nullptr) return true;
  OrientedBox carried = *carried_in_grasp;
  carried.pose = model.forward(q) * model.tool0ToGrasp() * carried_in_grasp->pose;
  // No margin: carry_lift keeps it off the floor it stood on, just as the planner's lift and shrink do.
  for (const OrientedBox& w : walls)
    if (!boxesClear(carried, w)) return false;
  return true;
}

}  // namespace

bool armClearsObject(const UR5eModel& model, const Cabinet& cabinet, const JointVector& q, const SceneObject& object,
                     double yaw, double clearance) {
  // The object grown as CollisionWorld::robotClearOf grows it (a box by `clearance` on every side;
  // a cylinder's bounding box holds the planner's grown cylinder), the link shapes as they are.
  return armClearsBoxes(model, q, {objectBox(cabinet, object, yaw, 0.0, clearance)});
}

std::optional<Eigen::Isometry3d> seatGrasp(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                                           const Eigen::Isometry3d& grasp, const ReachabilityParams& params) {
  const double yaw = approachYaw(grasp);
  const double step = std::max(params.seat_step, 1e-4);
  for (int k = 0;; ++k) {
    Eigen::Isometry3d g = grasp;
    g.translation() -= grasp.linear().col(2) * (k * step);
    if (!jawsHold(object, g).holds) return std::nullopt;  // sat back beyond the object
    for (const JointVector& q : graspIK(model, cabinet, g, model.homeConfiguration()))
      if (armClearsObject(model, cabinet, q, object, yaw, params.object_clearance)) return g;
  }
}

bool reachFollowable(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                     const std::vector<Eigen::Isometry3d>& waypoints, const ReachabilityParams& params,
                     ReachableGrasp* out) {
  if (waypoints.empty()) return false;
  const Eigen::Isometry3d& grasp = waypoints.back();
  const std::vector<OrientedBox> walls = cabinetWallBoxes(cabinet);
  const double yaw = approachYaw(grasp);
  // The carried object in the grasp frame.
  OrientedBox carried = objectBox(cabinet, object, yaw, params.carry_lift, 0.0);
  carried.pose = (cabinet.pose() * grasp).inverse() * carried.pose;
  const OrientedBox* carried_ptr = params.carry ? &carried : nullptr;
  // Every configuration keeps the arm out of the object itself (as the planner's reaches do), the
  // grasp keeps object_clearance from it.
  auto clear = [&](const JointVector& q) {
    if (!configurationClear(model, q, walls, params, carried_ptr)) return false;
    if (params.seat && !armClearsObject(model, cabinet, q, object, yaw, 0.0)) return false;
    for (const SceneObject& ob : params.obstacles)
      if (!armClearsObject(model, cabinet, q, ob, ob.pose.yaw, params.object_clearance)) return false;
    return true;
  };
  auto clear_of_object = [&](const JointVector& q) {
    return !params.seat || armClearsObject(model, cabinet, q, object, yaw, params.object_clearance);
  };
  const auto path =
      followCartesianPath(model, cabinet, waypoints, model.homeConfiguration(), params.follow, clear, clear_of_object);
  if (!path) return false;
  if (out) {
    out->grasp.grasp_in_cabinet = grasp;
    out->waypoints = waypoints;
    out->q_grasp = path->back();
    out->q_entry = path->front();
  }
  return true;
}

bool graspReachable(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                    const Eigen::Isometry3d& nominal, const ReachabilityParams& params, ReachableGrasp* out) {
  Eigen::Isometry3d grasp = nominal;
  if (params.seat) {
    const auto seated = seatGrasp(model, cabinet, object, nominal, params);
    if (!seated) return false;
    grasp = *seated;
  } else if (!jawsHold(object, grasp).holds) {
    return false;
  }
  const double extra = params.carry ? object.footprintRadius() + params.carry_margin : 0.0;
  for (const auto& waypoints : reachWaypointOptions(cabinet, object, grasp, params.path, extra))
    if (reachFollowable(model, cabinet, object, waypoints, params, out)) return true;
  return false;
}

std::vector<ReachableGrasp> reachableGrasps(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                                            const ReachabilityParams& params, bool first_only) {
  std::vector<ReachableGrasp> out;
  for (const GraspCandidate& candidate : sampleGrasps(object, params.grasps)) {
    ReachableGrasp r;
    if (!graspReachable(model, cabinet, object, candidate.grasp_in_cabinet, params, &r)) continue;
    const Eigen::Isometry3d seated = r.grasp.grasp_in_cabinet;
    r.grasp = candidate;
    r.grasp.grasp_in_cabinet = seated;
    out.push_back(r);
    if (first_only) return out;
  }
  return out;
}

bool reachableAlone(const Scene& scene, int index, const ReachabilityParams& params, ReachableGrasp* grasp) {
  if (index < 0 || index >= static_cast<int>(scene.objects.size())) return false;
  static const UR5eModel model;
  const auto found = reachableGrasps(model, scene.cabinet, scene.objects[index], params, true);
  if (found.empty()) return false;
  if (grasp) *grasp = found.front();
  return true;
}

bool reachableAlone(const Scene& scene, int index) {
  static const ReachabilityParams defaults;
  return reachableAlone(scene, index, defaults);
}

}  // namespace retrieval_core
