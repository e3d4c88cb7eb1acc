// Joint-space motion planning for the UR5e: OMPL RRTConnect with path simplification, state
// validity from a CollisionWorld, bounded by a Budget (time and cancel token) through a
// PlannerTerminationCondition; plus the straight Cartesian insertion through the cabinet opening,
// which is tried before any sampling-based plan.
#pragma once

#include <optional>

#include "retrieval_core/scene.h"
#include "retrieval_planner/cancel.h"
#include "retrieval_planner/collision_world.h"

namespace retrieval_planner {

struct MotionPlannerOptions {
  double max_time = 2.0;           // per RRTConnect run, seconds (also bounded by the budget)
  int attempts = 1;                // RRTConnect runs per call until one gives a valid path
  double check_step = 0.02;        // rad between validity checks along a motion
  double simplify_time = 0.2;      // seconds of path simplification
  double cartesian_step = 0.01;    // m between IK samples along a straight insertion
  double max_joint_jump = 0.25;    // rad between consecutive IK samples (a larger jump = a branch flip)
  double pregrasp_outside = 0.03;  // the pre-grasp TCP stands this far outside the opening (cabinet x)
  double max_seat_back = 0.025;    // a grasp may sit back along its approach this much to clear the object
  double seat_step = 0.005;
  double object_clearance = 0.003; // the hand at a grasp this far from the object it takes
};
// These rules are also those of retrieval_core's reachability check (ReachabilityParams), which
// the scene generator uses to promise pickable objects; test_generator_agreement keeps them equal.

class MotionPlanner {
 public:
  MotionPlanner(const CollisionWorld& world, const MotionPlannerOptions& options = {});

  // RRTConnect + simplification from start to goal; nullopt when no path is found in time.
  std::optional<JointPath> plan(const JointVector& start, const JointVector& goal, const HeldObject* held,
                                const Budget& budget) const;
  // The straight joint segment when it is valid, otherwise plan().
  std::optional<JointPath> connect(const JointVector& start, const JointVector& goal, const HeldObject* held,
                                   const Budget& budget) const;

  // Straight-line insertion along the grasp's approach axis (z), from the pre-grasp pose outside
  // the opening to the grasp: IK at every sample, the IK branch followed from the pre-grasp, every
  // sample and segment checked (with `held` when not null). Returns pre-grasp ... grasp.
  // Gives up (nullopt) as soon as `budget` (when given) asks to stop. With `clear_of`, a branch
  // only counts when it ends with the robot clear of that object (the one being grasped).
  std::optional<JointPath> straightInsertion(const Eigen::Isometry3d& grasp_in_cabinet, const HeldObject* held,
                                             const JointVector& seed, const Budget* budget = nullptr,
                                             const SceneObject* clear_of = nullptr) const;
  // The grasp moved back along its approach (by at most max_seat_back) until some IK solution keeps
  // the robot object_clearance clear of the object itself (retrieval_core::seatGrasp, the scene
  // generator's own rule); nullopt when none does.
  std::optional<Eigen::Isometry3d> seatGrasp(const Eigen::Isometry3d& grasp_in_cabinet, const SceneObject& object) const;
  // The pre-grasp pose (cabinet frame) of a grasp: the TCP pregrasp_outside + extra in front of the opening.
  Eigen::Isometry3d preGrasp(const Eigen::Isometry3d& grasp_in_cabinet, double extra = 0.0) const;
  // IK solutions of a grasp-frame pose in the cabinet frame, nearest to `seed` first.
  std::vector<JointVector> graspIK(const Eigen::Isometry3d& grasp_in_cabinet, const JointVector& seed) const;

  const CollisionWorld& world() const { return world_; }
  const MotionPlannerOptions& options() const { return options_; }

 private:
  const CollisionWorld& world_;
  MotionPlannerOptions options_;
};

}  // namespace retrieval_planner
