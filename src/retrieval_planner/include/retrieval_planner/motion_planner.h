// Joint-space motion planning for the UR5e: OMPL RRTConnect with path simplification, state
// validity from a CollisionWorld, bounded by a Budget (time and cancel token) through a
// PlannerTerminationCondition; plus the Cartesian reaches through the cabinet opening
// (retrieval_core/reach_path.h), which are tried before any sampling-based plan.
#pragma once

#include <cstdint>
#include <optional>

#include "retrieval_core/reach_path.h"
#include "retrieval_core/scene.h"
#include "retrieval_planner/cancel.h"
#include "retrieval_planner/collision_world.h"

namespace retrieval_planner {

struct MotionPlannerOptions {
  // An RRTConnect run ends after max_iterations iterations: a bound that gives the same answer
  // however loaded the machine, so that a run is the same for a seed. max_time (and the budget) only
  // guard against a machine too slow to do them in time.
  int max_iterations = 4000;
  double max_time = 3.0;           // per RRTConnect run, seconds
  int attempts = 1;                // RRTConnect runs per call until one gives a valid path
  double check_step = 0.02;        // rad between validity checks along a motion
  int simplify_checks = 400;       // path simplification: at most this many of its progress checks ...
  double simplify_time = 0.5;      // ... and seconds
  double cartesian_step = 0.01;    // m between IK samples along a reach
  double max_joint_jump = 0.25;    // rad between consecutive IK samples (a larger jump = a branch flip)
  retrieval_core::ReachPathParams path;  // where reaches start outside the opening, how clear of the object they bend
  double seat_step = 0.005;        // a grasp sits back along its approach in these steps to clear the object
  double object_clearance = 0.003; // the hand at a grasp this far from the object it takes
  // The target stands still while the others are moved: their motions are checked against it grown
  // by this (about what a joint step of check_step moves the hand between two checks), instead of
  // keeping their swept cells out of its columns.
  double target_clearance = 0.01;
  // An object is in a motion's way (meets its swept volume V) only when the robot, or the object it
  // carries back out, comes within blocking_clearance of it, checked exactly (FCL) along the motion
  // every blocking_step rad. The volume's cells are padded for the grid (about 1.5 cm around the
  // robot), so an object in a gap beside a path can meet them and still be clear of the path.
  double blocking_clearance = 0.008;
  double blocking_step = 0.005;
};
// These rules are also those of retrieval_core's reachability check (ReachabilityParams), which
// the scene generator uses to promise retrievable targets; test_generator_agreement keeps them equal.

// Restarts OMPL's process-global random stream (RRTConnect's sampling) from `seed`: the planners
// OMPL creates from then on draw the same numbers for the same calls, whatever ran before.
void seedMotionPlanning(uint64_t seed);

class MotionPlanner {
 public:
  MotionPlanner(const CollisionWorld& world, const MotionPlannerOptions& options = {});

  // RRTConnect + simplification from start to goal; nullopt when no path is found in time.
  // With `avoid`, the robot (not the held object) also keeps clear of that object: the one about
  // to be grasped, standing where `held` would be picked up from.
  std::optional<JointPath> plan(const JointVector& start, const JointVector& goal, const HeldObject* held,
                                const Budget& budget, const SceneObject* avoid = nullptr) const;
  // The straight joint segment when it is valid, otherwise plan().
  std::optional<JointPath> connect(const JointVector& start, const JointVector& goal, const HeldObject* held,
                                   const Budget& budget) const;

  // The reach to a grasp of `object` through the opening (retrieval_core/reach_path.h): each reach
  // shape in turn, IK at every sample, the IK branch followed from the first waypoint, every sample
  // and segment checked (with `held` when not null: carrying, the first waypoint also leaves the
  // object's footprint outside the opening). Returns first waypoint ... grasp. Gives up (nullopt)
  // as soon as `budget` (when given) asks to stop. With `clear_of_object`, a branch only counts
  // when no link touches `object` (the one being grasped) on the way and the grasp keeps
  // object_clearance from it.
  std::optional<JointPath> reach(const Eigen::Isometry3d& grasp_in_cabinet, const SceneObject& object,
                                 const HeldObject* held, const JointVector& seed, const Budget* budget = nullptr,
                                 bool clear_of_object = false) const;
  // One Cartesian path through TCP `waypoints` (cabinet frame), checked as reach() checks it; with
  // `clear_of`, no configuration touches that object and the last keeps object_clearance from it.
  std::optional<JointPath> follow(const std::vector<Eigen::Isometry3d>& waypoints, const HeldObject* held,
                                  const JointVector& seed, const Budget* budget = nullptr,
                                  const SceneObject* clear_of = nullptr) const;
  // The TCP waypoints of those reach shapes, first outside the opening.
  std::vector<std::vector<Eigen::Isometry3d>> reachWaypoints(const Eigen::Isometry3d& grasp_in_cabinet,
                                                             const SceneObject& object, const HeldObject* held) const;
  // The grasp moved back along its approach, while the jaws still hold the object, until some IK
  // solution keeps the robot object_clearance clear of the object itself (retrieval_core::seatGrasp,
  // the scene generator's own rule); nullopt when none does.
  std::optional<Eigen::Isometry3d> seatGrasp(const Eigen::Isometry3d& grasp_in_cabinet, const SceneObject& object) const;
  // IK solutions of a grasp-frame pose in the cabinet frame, nearest to `seed` first.
  std::vector<JointVector> graspIK(const Eigen::Isometry3d& grasp_in_cabinet, const JointVector& seed) const;

  const CollisionWorld& world() const { return world_; }
  const MotionPlannerOptions& options() const { return options_; }

 private:
  const CollisionWorld& world_;
  MotionPlannerOptions options_;
};

}  // namespace retrieval_planner
