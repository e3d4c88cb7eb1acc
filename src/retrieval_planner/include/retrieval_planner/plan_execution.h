// Executing a retrieval plan on an arm, ROS-free: executePlan runs a
// PlanResult action by action, validates the whole plan before anything moves and stops at the
// first refusal with a message naming the stage, the step, the path and the backend's reason.
//
// The core never sees the true world: the backend (the simulator in tests, the driver's
// FollowJointTrajectory action and ~grasp/~release services in ROS) checks each path against what
// it knows and refuses it without moving, as a trajectory controller rejects a goal.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "retrieval_core/robot_ports.h"
#include "retrieval_core/trajectory_timing.h"
#include "retrieval_planner/motion_planner.h"
#include "retrieval_planner/planner.h"

namespace retrieval_planner {

// The arm (retrieval_core's port) and the driver's time parametrisation, as plan execution uses them.
using retrieval_core::ArmBackend;
using retrieval_core::TimedTrajectory;
using retrieval_core::timeParameterize;

// Sum of the Euclidean joint-space lengths of the segments (rad).
double pathLength(const JointPath& path);

// The UR5e's joint velocity limits (retrieval_core::UR5eModel).
const JointVector& ur5eMaxVelocity();

enum class ExecutionStage {
  kNone,
  kValidate,  // the plan itself (nothing moved)
  kTransit,   // from the arm's joints to the plan's start
  kPick,
  kGrasp,
  kPlace,
  kRelease,
  kRetreat,
  kTargetReach,
  kTargetGrasp,
  kTargetRetrieve,
};
const char* stageName(ExecutionStage stage);

struct ExecutionOptions {
  JointVector max_velocity = ur5eMaxVelocity();  // for the time estimate
  double speed_scale = 0.5;                      // of the velocity limits, for the time estimate
  double gripper_time = 0.5;                     // seconds per grasp or release, for the time estimate
  // The arm counts as at the plan's start within this (rad, any joint; the driver's start tolerance).
  double start_tolerance = 0.01;
  // Consecutive paths of a plan must join within this (rad, any joint).
  double join_tolerance = 1e-6;
  double transit_time = 5.0;            // seconds of motion planning for the transit
  // Run the relocation steps only (a partial plan, PipelineResult::partial): the target's paths are
  // neither required nor run, and success means every step ran.
  bool relocations_only = false;
  const CancelToken* cancel = nullptr;  // polled before every action
};

// Reported before an action starts (done == false) and after it succeeded (done == true).
struct ExecutionProgress {
  ExecutionStage stage = ExecutionStage::kNone;
  int step = -1;     // index into PlanResult::steps; -1 for the transit and the target's actions
  size_t steps = 0;  // PlanResult::steps.size()
  bool done = false;
};
using ExecutionProgressCallback = std::function<void(const ExecutionProgress&)>;

struct ExecutionResult {
  bool success = false;  // every action ran: the target is held, out of the cabinet (relocations_only: moved)
  bool cancelled = false;
  size_t steps_done = 0;    // relocation steps finished (retreat included)
  size_t actions_done = 0;  // paths executed + grasps + releases
  ExecutionStage failed_stage = ExecutionStage::kNone;
  int failed_step = -1;         // as ExecutionProgress::step
  std::string message;          // why it stopped ("" on success)
  double path_length = 0.0;     // joint-space length of the executed paths (rad)
  double execution_time = 0.0;  // estimate for the executed actions (s): timeParameterize + gripper_time
};

// "" when the plan can be executed: it succeeded, every path is non-empty and finite, each path
// starts where the previous one ended, labels are > 0 (with relocations_only, the target's paths
// are not looked at, and a plan must have a step). Otherwise what is wrong, naming the path.
std::string validatePlan(const PlanResult& plan, const ExecutionOptions& options = {});

// Runs the plan on `arm`: when the arm stands farther than start_tolerance from the plan's first
// waypoint, first a transit planned by `transit` (MotionPlanner::connect, carrying nothing; give it
// a planner on the map the plan was made on, with the objects enabled: the core has no other
// knowledge of the world) or, without one, refuses; then per step pick_path, grasp(label),
// place_path, release, retreat_path; then target_reach, grasp(target), target_retrieve. The plan
// is validated before anything moves; execution stops at the first refusal or cancel.
ExecutionResult executePlan(const PlanResult& plan, ArmBackend& arm, const ExecutionOptions& options = {},
                            const MotionPlanner* transit = nullptr, const ExecutionProgressCallback& progress = {});

}  // namespace retrieval_planner
