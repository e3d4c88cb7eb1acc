#include "retrieval_planner/reach_diagnosis.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include "retrieval_core/gripper.h"

namespace retrieval_planner {

namespace {

std::string mm(double metres) { return std::to_string(static_cast<int>(std::lround(1000.0 * metres))) + " mm"; }

std::string metres(double m) {
  std::ostringstream s;
  s.precision(2);
  s << std::fixed << m << " m";
  return s.str();
}

}  // namespace

const char* reachFailureName(ReachFailure failure) {
  switch (failure) {
    case ReachFailure::kNone: return "none";
    case ReachFailure::kNoTarget: return "no_target";
    case ReachFailure::kUngraspable: return "target_ungraspable";
    case ReachFailure::kOutOfReach: return "target_out_of_reach";
    case ReachFailure::kNoPath: return "no_target_path";
    case ReachFailure::kBlockedByUnpickable: return "blocked_by_unpickable";
    case ReachFailure::kStopped: return "stopped";
  }
  return "unknown";
}

ReachDiagnosis diagnoseNoMotion(const MotionPlanner& planner, const GraspGenerator& grasps,
                                const retrieval_core::SceneObject& object, const std::string& name) {
  using retrieval_core::Gripper2F85;
  using retrieval_core::UR5eModel;
  ReachDiagnosis d;
  const auto candidates = grasps.grasps(object);
  if (candidates.empty()) {
    d.failure = ReachFailure::kUngraspable;
    d.message = name + " is too wide for the jaws: " + mm(retrieval_core::narrowestFootprintWidth(object)) +
                " across its narrowest side, the 2F-85 closes on at most " + mm(Gripper2F85::maxWidth());
    return d;
  }
  const auto& robot = planner.world().robot();
  const Eigen::Isometry3d cabinet = planner.world().cabinet().pose();
  const Eigen::Vector3d shoulder(0.0, 0.0, UR5eModel::kD1);
  const double arm_reach = std::abs(UR5eModel::kA2) + std::abs(UR5eModel::kA3);
  int with_ik = 0, free_end = 0;
  double nearest_wrist = std::numeric_limits<double>::infinity();
  std::map<std::string, int> collisions;
  for (const auto& g : candidates) {
    const Eigen::Isometry3d tool0 = cabinet * g.grasp_in_cabinet * robot.tool0ToGrasp().inverse();
    const Eigen::Vector3d wrist = tool0.translation() - UR5eModel::kD6 * tool0.linear().col(2);
    nearest_wrist = std::min(nearest_wrist, (wrist - shoulder).norm());
    const auto sols = planner.graspIK(g.grasp_in_cabinet, robot.homeConfiguration());
    if (sols.empty()) continue;
    ++with_ik;
    const HeldObject held{object, g.grasp_in_cabinet.inverse() * object.poseInCabinet()};
    bool any_free = false;
    std::vector<std::string> hits;
    for (const auto& q : sols) {
      const std::string hit = planner.world().firstCollision(q, &held);
      any_free = any_free || hit.empty();
      hits.push_back(hit);
    }
    if (any_free) {
      ++free_end;
    } else {
      // Over every IK branch: "forearm_link (shape 4) vs top" -> "forearm_link vs top".
      for (const auto& hit : hits) ++collisions[std::regex_replace(hit, std::regex(" \\(shape [0-9]+\\)"), "")];
    }
  }
  const Eigen::Vector3d at = cabinet * object.poseInCabinet().translation();
  if (with_ik == 0) {
    d.failure = ReachFailure::kOutOfReach;
    d.message = "no grasp of " + name + " has an IK solution: it stands " + metres(std::hypot(at.x(), at.y())) +
                " from the robot base, " + metres(object.pose.x) + " into the cabinet; its nearest grasp needs the wrist " +
                metres(nearest_wrist) + " from the shoulder, the UR5e reaches " + metres(arm_reach);
    if (nearest_wrist < arm_reach)
      d.message += " (within that, its grasps are too close to the base axis or turned away from the arm)";
    return d;
  }
  d.failure = ReachFailure::kNoPath;
  d.message = "the arm reaches " + std::to_string(with_ik) + " of the " + std::to_string(candidates.size()) +
              " grasps of " + name + ", but ";
  if (free_end == 0) {
    const auto worst = std::max_element(collisions.begin(), collisions.end(),
                                        [](const auto& a, const auto& b) { return a.second < b.second; });
    d.message += "every one collides at the grasp (most often " + worst->first + ", in " +
                 std::to_string(worst->second) + " of the IK solutions)";
  } else {
    d.message += std::to_string(free_end) + " free at the grasp have no collision-free way in through the opening" +
                 (free_end < with_ik ? " and the others collide at the grasp" : "");
  }
  return d;
}

}  // namespace retrieval_planner
