#include "retrieval_planner/place_held.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "retrieval_planner/swept_volume.h"

namespace retrieval_planner {

using retrieval_core::CellState;
using retrieval_core::Pose2D;
using retrieval_core::WorldModel;

namespace {

std::string where(const Pose2D& p) {
  std::ostringstream s;
  s.precision(3);
  s << "(" << p.x << ", " << p.y << ", yaw " << p.yaw << ")";
  return s.str();
}

// "" when `o` (the held object at its candidate pose) may stand there on what the map knows: on
// the floor inside the walls, clear of every mapped object, every cell of it known free.
std::string refusal(const WorldModel& map, const SceneObject& o, double clearance) {
  const retrieval_core::Cabinet& c = map.cabinet();
  const double r = o.footprintRadius() + clearance;
  if (!std::isfinite(o.pose.x) || !std::isfinite(o.pose.y) || !std::isfinite(o.pose.yaw))
    return "the pose must be finite";
  for (const auto& e : map.objects)
    if (retrieval_core::footprintsOverlap(o, e.model, clearance)) return "it would overlap '" + e.model.name + "'";
  if (o.pose.x - r < 0.0 || o.pose.x + r > c.depth || std::abs(o.pose.y) + r > 0.5 * c.width)
    return "it would stand (partly) outside the cabinet floor, or within " + std::to_string(clearance) + " m of a wall";
  size_t unobserved = 0, occupied = 0;
  const retrieval_core::VoxelSet cells = map.objectCells(o);  // kept: a range-for over a temporary's cells() dangles
  for (uint32_t cell : cells.cells()) {
    unobserved += map.state(cell) == CellState::kUnobserved;
    occupied += map.state(cell) == CellState::kOccupied;
  }
  if (occupied > 0) return std::to_string(occupied) + " cells there are occupied";
  if (unobserved > 0) return std::to_string(unobserved) + " cells there are unobserved (sense there first)";
  return "";
}

// Floor poses to try: the requested one, or the object's own spot first and then the lattice
// nearest to it, keeping its yaw.
std::vector<Pose2D> candidates(const WorldModel& map, const SceneObject& model, const PlaceRequest& request) {
  if (request.at_pose) return {request.pose};
  std::vector<Pose2D> out;
  const retrieval_core::Cabinet& c = map.cabinet();
  const double step = request.lattice_step;
  for (double x = 0.5 * step; x < c.depth; x += step)
    for (double y = -0.5 * c.width + 0.5 * step; y < 0.5 * c.width; y += step) out.push_back({x, y, model.pose.yaw});
  const auto distance = [&](const Pose2D& p) { return std::hypot(p.x - model.pose.x, p.y - model.pose.y); };
  std::stable_sort(out.begin(), out.end(), [&](const Pose2D& a, const Pose2D& b) { return distance(a) < distance(b); });
  out.insert(out.begin(), model.pose);
  return out;
}

// Consecutive equal waypoints (a transit that starts where the arm stands) would reach the driver
// as points with equal times, which it rejects.
JointPath withoutRepeats(const JointPath& path) {
  JointPath out;
  for (const JointVector& q : path)
    if (out.empty() || (q - out.back()).cwiseAbs().maxCoeff() > 1e-9) out.push_back(q);
  return out;
}

}  // namespace

std::optional<HeldItem> heldAfterRetrieval(const retrieval_core::UR5eModel& robot, const PipelineResult& result) {
  const PlanResult& plan = result.plan;
  if (!result.success || plan.target_reach.empty()) return std::nullopt;
  const auto it = std::find_if(result.map.objects.begin(), result.map.objects.end(),
                               [&](const retrieval_core::ObjectEstimate& e) { return e.label == plan.target_label; });
  if (it == result.map.objects.end()) return std::nullopt;
  const Eigen::Isometry3d grasp_in_cabinet =
      result.map.cabinet().pose().inverse() * robot.forward(plan.target_reach.back()) * robot.tool0ToGrasp();
  HeldItem held;
  held.label = plan.target_label;
  held.object.model = it->model;
  held.object.object_in_grasp = grasp_in_cabinet.inverse() * it->model.poseInCabinet();
  held.reach = plan.target_reach;
  return held;
}

PlaceResult placeHeldObject(const retrieval_core::UR5eModel& robot, const HeldItem& held, const PlaceRequest& request,
                            retrieval_core::ArmBackend& arm, retrieval_core::PerceptionBackend& perception,
                            const CancelToken* cancel) {
  PlaceResult res;
  const auto fail = [&](const std::string& why) {
    res.message = why;
    return res;
  };
  if (held.label <= 0) return fail("the gripper holds nothing the planner knows of");
  std::string error;
  if (!perception.refresh(&error)) return fail("no map: " + error);
  // Fusion made the object's cells unobserved when it was picked, grown by a cell (its fit may be off
  // by part of one), lest it had hidden something; joined to the small unobserved pockets around it
  // (which the planner ignores) they now form an obstacle around the spot. What the object filled
  // (two cells cover the growth and the fit's error) and what the arm swept, carrying it, along its
  // reach are free: both were just there.
  WorldModel map = perception.map();
  const retrieval_core::VoxelSet left = map.objectCells(held.object.model, 2.0 * map.grid().resolution);
  const retrieval_core::VoxelSet swept =
      SweptVolumeBuilder(robot, map.cabinet(), map.grid()).sweep(held.reach, &held.object);
  for (const retrieval_core::VoxelSet* cells : {&left, &swept})
    for (uint32_t cell : cells->cells())
      if (map.state(cell) == CellState::kUnobserved) map.setState(cell, CellState::kFree);
  const CollisionWorld world(robot, map);
  const MotionPlanner planner(world, request.motion);
  const Budget budget(request.time_limit, cancel);

  std::string first_refusal;
  size_t known_free = 0;
  for (const Pose2D& pose : candidates(map, held.object.model, request)) {
    if (budget.stopRequested() || res.spots_tried >= request.max_spots) break;
    SceneObject at = held.object.model;
    at.pose = pose;
    if (const std::string why = refusal(map, at, request.clearance); !why.empty()) {
      if (first_refusal.empty()) first_refusal = why;
      continue;
    }
    ++known_free;
    ++res.spots_tried;
    const Eigen::Isometry3d grasp = at.poseInCabinet() * held.object.object_in_grasp.inverse();
    // The IK branch seeded from home, as the retrieval's own reach (planGraspMotion) was: the arm's
    // pose now (out of the cabinet, wherever the extraction ended) may favour a branch that cannot enter.
    const auto insertion = planner.reach(grasp, at, &held.object, robot.homeConfiguration(), &budget, true);
    const JointVector start = arm.joints();
    if (!insertion) continue;
    const auto transit = planner.connect(start, insertion->front(), &held.object, budget);
    if (!transit) continue;

    // Planned: carry it over, put it down, let go, back out.
    if (!arm.executePath(withoutRepeats(*transit), &error)) return fail("the transit to " + where(pose) + " was refused: " + error);
    if (!arm.executePath(withoutRepeats(*insertion), &error)) return fail("the insertion to " + where(pose) + " was refused: " + error);
    if (!arm.release(&res.placed, &error)) return fail("the release at " + where(pose) + " failed: " + error);
    // The model goes where the insertion carried it (the spot planned for it), not to the pose the
    // arm reports for the object, whose frame may be a quarter turn from the model's (carriedPose).
    if (!perception.objectPlaced(held.label, pose, &error))
      return fail("released at " + where(res.placed) + ", but the map update failed: " + error);
    const JointPath retreat = withoutRepeats(JointPath(insertion->rbegin(), insertion->rend()));
    if (!arm.executePath(retreat, &error))
      return fail("released at " + where(res.placed) + ", but the retreat was refused: " + error);
    res.success = true;
    res.message = "placed label " + std::to_string(held.label) + " at " + where(res.placed);
    return res;
  }
  if (budget.cancelled()) return fail("cancelled; nothing moved");
  if (request.at_pose)
    return fail(where(request.pose) + ": " +
                (first_refusal.empty() ? "no collision-free motion places it there" : first_refusal));
  return fail("no free spot reachable: " + std::to_string(known_free) + " known free, " +
              std::to_string(res.spots_tried) + " planned" + (budget.expired() ? " before the time limit" : "") +
              ", none reachable");
}

}  // namespace retrieval_planner
