#include "retrieval_core/reachability.h"

#include <algorithm>
#include <cmath>

namespace retrieval_core {

namespace {

// Fingertips sit this far past the TCP along the approach (see the finger boxes in ur5e_model.cpp).
constexpr double kFingertipBeyondTcp = 0.015;

const JointVector* nearest(const std::vector<JointVector>& solutions, const JointVector& to) {
  const JointVector* best = nullptr;
  double best_d = 1e18;
  for (const JointVector& s : solutions) {
    const double d = (s - to).cwiseAbs().maxCoeff();
    if (d < best_d) best_d = d, best = &s;
  }
  return best;
}

}  // namespace

double pregraspDistance(const Eigen::Isometry3d& grasp_in_cabinet, double margin) {
  const Eigen::Vector3d approach = grasp_in_cabinet.linear().col(2);
  if (approach.x() <= 1e-6) return 0.0;
  const double tip_x = grasp_in_cabinet.translation().x() + kFingertipBeyondTcp * approach.x();
  return std::max(0.0, (tip_x + margin) / approach.x());
}

bool graspReachable(const UR5eModel& model, const Cabinet& cabinet, const Eigen::Isometry3d& grasp_in_cabinet,
                    const ReachabilityParams& params, ReachableGrasp* out) {
  const std::vector<OrientedBox> walls = cabinetWallBoxes(cabinet);
  const Eigen::Isometry3d cabinet_pose = cabinet.pose();
  const Eigen::Isometry3d grasp_to_tool0 = model.tool0ToGrasp().inverse();
  const Eigen::Vector3d approach = grasp_in_cabinet.linear().col(2);
  const double back = pregraspDistance(grasp_in_cabinet, params.pregrasp_margin);
  const double step = std::max(params.insertion_step, 1e-3);
  const int steps = static_cast<int>(std::ceil(back / step));
  auto tool0At = [&](double s) {
    Eigen::Isometry3d g = grasp_in_cabinet;
    g.translation() -= s * approach;
    return cabinet_pose * g * grasp_to_tool0;
  };
  for (const JointVector& q_grasp : model.inverse(tool0At(0.0), model.homeConfiguration())) {
    if (!armClearsBoxes(model, q_grasp, walls, params.wall_clearance)) continue;
    // Follow this branch back out of the cabinet.
    JointVector q = q_grasp;
    bool ok = true;
    for (int k = 1; k <= steps && ok; ++k) {
      const auto solutions = model.inverse(tool0At(std::min(back, k * step)), q);
      const JointVector* next = nearest(solutions, q);
      ok = next && (*next - q).cwiseAbs().maxCoeff() <= params.max_joint_step &&
           armClearsBoxes(model, *next, walls, params.wall_clearance);
      if (ok) q = *next;
    }
    if (!ok) continue;
    if (out) {
      out->grasp.grasp_in_cabinet = grasp_in_cabinet;
      out->pregrasp_in_cabinet = grasp_in_cabinet;
      out->pregrasp_in_cabinet.translation() -= back * approach;
      out->q_grasp = q_grasp;
      out->q_pregrasp = q;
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
      if (!graspReachable(model, cabinet, grasp, params, &r)) continue;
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
