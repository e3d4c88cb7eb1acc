// Why an object has no reach-and-retrieve (or pick) motion, in words a user can act on: too wide
// for the jaws every way (the widths), out of the arm's reach (how far the nearest grasp would need
// the wrist), or reachable only through the cabinet (what collides). f_orp calls it when no grasp
// of an object has a motion.
#pragma once

#include <string>

#include "retrieval_planner/grasp_generator.h"
#include "retrieval_planner/motion_planner.h"

namespace retrieval_planner {

enum class ReachFailure {
  kNone,
  kNoTarget,             // the map flags no target, or several
  kUngraspable,          // no grasp fits the jaws
  kOutOfReach,           // no grasp pose has an IK solution
  kNoPath,               // IK exists, but every grasp or its way in meets the cabinet
  kBlockedByUnpickable,  // every target path meets an object that cannot be picked
  kStopped,              // the budget ended or the run was cancelled first
};
const char* reachFailureName(ReachFailure failure);  // "target_ungraspable", "target_out_of_reach", ...

struct ReachDiagnosis {
  ReachFailure failure = ReachFailure::kNone;
  std::string message;
};

// `object` (named `name` in the message) has no motion with any grasp of `grasps`: which of
// kUngraspable, kOutOfReach or kNoPath it is, and the numbers behind it. `planner`'s collision
// world must hold what the failed motions were planned against.
ReachDiagnosis diagnoseNoMotion(const MotionPlanner& planner, const GraspGenerator& grasps,
                                const retrieval_core::SceneObject& object, const std::string& name);

}  // namespace retrieval_planner
