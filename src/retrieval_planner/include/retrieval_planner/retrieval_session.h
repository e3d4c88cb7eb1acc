// RetrievalSession (DESIGN.md §3): the whole retrieval a /retrieve_object goal asks for, ROS-free,
// over the robot ports (retrieval_core::ArmBackend, PerceptionBackend) and the viewpoint selector:
//   1. perception's map brought up to date; the arm to the start configuration (a route planned
//      on the map as it is: before any reset, when everything in the cabinet is still unknown);
//   2. the map reset (when asked), the target set;
//   3. the pipeline (Algorithm 1), sensing through RoutedSensing (the view-motion policy: a route
//      on the map, the fallback via the start configuration);
//   4. when asked, the arm moved to the plan's start as to a view (RoutedSensing::moveTo: a route on
//      the map, else via the start configuration), the plan executed (executePlan), the map updated
//      at each pick (objectPicked) and place (objectPlaced at the pose the arm reports);
//   5. when executing and the pipeline returns a partial plan (relocations that meet no unknown
//      space, made with cells no view could observe assumed free), those relocations executed as in
//      4., and 3. again on the map they leave, at most max_partial_rounds times. The result's
//      pipeline counts the views, planner calls and moves of every round.
// The action server runs it over the ROS bindings, the benchmark and the tests over the in-process
// ones, so that what the benchmark measures is what a goal does.
#pragma once

#include <functional>
#include <string>

#include "retrieval_core/robot_ports.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_planner/pipeline.h"
#include "retrieval_planner/plan_execution.h"
#include "retrieval_planner/routed_sensing.h"

namespace retrieval_planner {

struct SessionRequest {
  std::string target;        // an object name or class perception knows (the caller checks which)
  PipelineOptions pipeline;  // variant, planner, budgets, seed
  bool reset_map = false;    // forget what perception holds before sensing
  bool execute = false;      // run the plan on the arm
  bool start_from_home = true;
};

struct SessionOptions {
  RouteOptions routes;        // the routes to views and to the start configuration
  double speed_scale = 0.5;   // of the velocity limits, for the execution time estimate
  int max_partial_rounds = 3;  // partial plans executed per goal (5.); 0: the pipeline's failure stands
};

struct SessionCallbacks {
  ProgressCallback pipeline;                          // at every stage and capture
  std::function<void(const std::string&)> execution;  // "step 0 pick", "step 0 grasp done", ...
  std::function<void(const std::string&)> log;        // warnings: route fallbacks
};

struct SessionResult {
  bool success = false;
  // "" on success; "system" (a port failed before the pipeline ran), a pipeline failure name
  // (pipelineFailureName), "execution_failed" or "cancelled".
  std::string failure_reason;
  std::string message;
  bool pipeline_ran = false;  // false when a port failed before (then `pipeline` is empty)
  PipelineResult pipeline;  // the last round's, with the views, calls and moves of the rounds before
  int partial_rounds = 0;   // partial plans executed before the last pipeline run
  bool executed = false;    // execution was attempted
  ExecutionResult execution;  // every round's executed actions together
  int route_fallbacks = 0;         // view routes that went via the start configuration
  double route_planning_time = 0;  // s of motion planning for routes (inside the pipeline's captures)
  double wall_time = 0.0;          // s of the whole session
};

// Where a model that stood at `before` (cabinet frame; `cabinet` is the cabinet's pose in the base
// frame) stands after the gripper carried it from the grasp at joints `at_grasp` to the release at
// `at_release`: the gripper's rigid motion applied to it. The session places a released object's
// model there, not where the arm says the object stands: a fitted box's frame may be turned a
// quarter from the object's own, and a pose in the object's frame would turn the model by it.
Pose2D carriedPose(const retrieval_core::UR5eModel& robot, const Eigen::Isometry3d& cabinet, const JointVector& at_grasp,
                   const JointVector& at_release, const Pose2D& before);

class RetrievalSession {
 public:
  // Everything given must outlive the session.
  RetrievalSession(const retrieval_core::UR5eModel& robot, const GraspGenerator& grasps,
                   retrieval_core::ArmBackend& arm, retrieval_core::PerceptionBackend& perception,
                   const SessionOptions& options = {});

  // One retrieval. Never throws on bad options (the pipeline's invalid_input). `cancel` may be set
  // from any thread.
  SessionResult run(const SessionRequest& request, viewpoint_selection::ViewpointSource& selector,
                    const CancelToken* cancel = nullptr, const SessionCallbacks& callbacks = {}) const;

 private:
  const retrieval_core::UR5eModel& robot_;
  const GraspGenerator& grasps_;
  retrieval_core::ArmBackend& arm_;
  retrieval_core::PerceptionBackend& perception_;
  SessionOptions options_;
};

}  // namespace retrieval_planner
