#include "retrieval_core/reachability.h"

#include <algorithm>
#include <cmath>

namespace retrieval_core {

namespace {

// Fingertips sit this far past the TCP along the approach (see the finger boxes in ur5e_model.cpp).
constexpr double kFingertipBeyondTcp = 0.015;

// IK of a grasp-frame pose in the cabinet frame, nearest to `seed` first (as the planner orders them).
std::vector<JointVector> graspIK(const UR5eModel& model, const Cabinet& cabinet, const Eigen::Isometry3d& grasp,
                                 const JointVector& seed) {
  std::vector<JointVector> sols = model.inverse(cabinet.pose() * grasp * model.tool0ToGrasp().inverse(), seed);
  std::sort(sols.begin(), sols.end(), [&](const JointVector& a, const JointVector& b) {
    return (a - seed).squaredNorm() < (b - seed).squaredNorm();
  });
  return sols;
}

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
  return std::atan2(a.y(), a.x());
}

// The robot (and, with `carried_in_grasp`, the object in the hand) at q clear of the walls.
bool configurationClear(const UR5eModel& model, const JointVector& q, const std::vector<OrientedBox>& walls,
                        const ReachabilityParams& params, const OrientedBox* carried_in_grasp) {
  if (!armClearsBoxes(model, q, walls, params.wall_clearance)) return false;
  if (carried_in_grasp == nullptr) return true;
  OrientedBox carried = *carried_in_grasp;
  carried.pose = model.forward(q) * model.tool0ToGrasp() * carried_in_grasp->pose;
  // No margin: carry_lift keeps it off the floor it stood on, just as the planner's lift and shrink
  // do (its side walls stand at least 5 mm off the object by the generator's rule).
  for (const OrientedBox& w : walls)
    if (!boxesClear(carried, w)) return false;
  return true;
}

}  // namespace

double pregraspDistance(const Eigen::Isometry3d& grasp_in_cabinet, double margin) {
  const Eigen::Vector3d approach = grasp_in_cabinet.linear().col(2);
  if (approach.x() <= 1e-6) return 0.0;
  const double tip_x = grasp_in_cabinet.translation().x() + kFingertipBeyondTcp * approach.x();
  return std::max(0.0, (tip_x + margin) / approach.x());
}

Eigen::Isometry3d insertionPregrasp(const Eigen::Isometry3d& grasp, double outside) {
  const Eigen::Vector3d approach = grasp.linear().col(2);
  // As MotionPlanner::preGrasp: steep approaches are not followed further than 5x their depth.
  const double back = (grasp.translation().x() + outside) / std::max(approach.x(), 0.2);
  Eigen::Isometry3d pre = grasp;
  pre.translation() -= approach * std::max(back, 0.0);
  return pre;
}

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
  for (double back = 0.0; back <= params.max_seat_back + 1e-9; back += step) {
    Eigen::Isometry3d g = grasp;
    g.translation() -= grasp.linear().col(2) * back;
    for (const JointVector& q : graspIK(model, cabinet, g, model.homeConfiguration()))
      if (armClearsObject(model, cabinet, q, object, yaw, params.object_clearance)) return g;
  }
  return std::nullopt;
}

bool graspReachable(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                    const Eigen::Isometry3d& nominal, const ReachabilityParams& params, ReachableGrasp* out) {
  Eigen::Isometry3d grasp = nominal;
  if (params.seat) {
    const auto seated = seatGrasp(model, cabinet, object, nominal, params);
    if (!seated) return false;
    grasp = *seated;
  }
  const std::vector<OrientedBox> walls = cabinetWallBoxes(cabinet);
  const double yaw = approachYaw(grasp);
  // The carried object in the grasp frame.
  OrientedBox carried = objectBox(cabinet, object, yaw, params.carry_lift, 0.0);
  carried.pose = (cabinet.pose() * grasp).inverse() * carried.pose;
  const OrientedBox* carried_ptr = params.carry ? &carried : nullptr;
  const double outside = params.pregrasp_outside + (params.carry ? object.footprintRadius() + params.carry_margin : 0.0);
  const Eigen::Isometry3d pre = insertionPregrasp(grasp, outside);
  const Eigen::Vector3d d = grasp.translation() - pre.translation();
  const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / std::max(params.insertion_step, 1e-3))));
  auto clear = [&](const JointVector& q) {
    return model.withinLimits(q) && configurationClear(model, q, walls, params, carried_ptr);
  };
  // A branch ends in one of the grasp's IK solutions (the same ones whatever the seed, up to turns
  // of 2 pi, which change no shape's pose): when none of them is clear, no branch is.
  auto endClear = [&](const JointVector& q) {
    return configurationClear(model, q, walls, params, carried_ptr) &&
           (!params.seat || armClearsObject(model, cabinet, q, object, yaw, params.object_clearance));
  };
  const auto at_grasp = graspIK(model, cabinet, grasp, model.homeConfiguration());
  if (std::none_of(at_grasp.begin(), at_grasp.end(), endClear)) return false;
  // Branch by branch from the pre-grasp, as the planner does: each step takes the IK solution
  // nearest the last one; a jump means the branch is lost.
  for (const JointVector& first : graspIK(model, cabinet, pre, model.homeConfiguration())) {
    if (!clear(first)) continue;
    JointVector q = first;
    bool ok = true;
    for (int i = 1; i <= n && ok; ++i) {
      Eigen::Isometry3d p = grasp;
      p.translation() = pre.translation() + d * (static_cast<double>(i) / n);
      const auto sols = graspIK(model, cabinet, p, q);
      const double jump = sols.empty() ? 0.0 : (sols.front() - q).cwiseAbs().maxCoeff();
      ok = !sols.empty() && jump <= params.max_joint_step;
      if (!ok) break;
      const int m = std::max(1, static_cast<int>(std::ceil(jump / std::max(params.check_step, 1e-4))));
      for (int k = 1; k <= m && ok; ++k) ok = clear(q + (sols.front() - q) * (static_cast<double>(k) / m));
      if (ok) q = sols.front();
    }
    if (!ok || !endClear(q)) continue;
    if (out) {
      out->grasp.grasp_in_cabinet = grasp;
      out->pregrasp_in_cabinet = pre;
      out->q_grasp = q;
      out->q_pregrasp = first;
    }
    return true;
  }
  return false;
}

std::vector<ReachableGrasp> reachableSideGrasps(const UR5eModel& model, const Cabinet& cabinet,
                                                const SceneObject& object, const ReachabilityParams& params,
                                                bool first_only) {
  std::vector<ReachableGrasp> out;
  for (const GraspCandidate& candidate : sampleSideGrasps(object, params.grasps)) {
    for (double roll : params.rolls) {
      const Eigen::Isometry3d grasp = candidate.grasp_in_cabinet * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ());
      ReachableGrasp r;
      if (!graspReachable(model, cabinet, object, grasp, params, &r)) continue;
      const Eigen::Isometry3d frame = r.grasp.grasp_in_cabinet;
      r.grasp = candidate;
      r.grasp.grasp_in_cabinet = frame;
      r.roll = roll;
      out.push_back(r);
      if (first_only) return out;
    }
  }
  return out;
}

bool sideGraspReachable(const Scene& scene, int index, const ReachabilityParams& params, ReachableGrasp* grasp) {
  if (index < 0 || index >= static_cast<int>(scene.objects.size())) return false;
  static const UR5eModel model;
  const auto found = reachableSideGrasps(model, scene.cabinet, scene.objects[index], params, true);
  if (found.empty()) return false;
  if (grasp) *grasp = found.front();
  return true;
}

bool sideGraspReachable(const Scene& scene, int index) {
  static const ReachabilityParams defaults;
  return sideGraspReachable(scene, index, defaults);
}

}  // namespace retrieval_core
