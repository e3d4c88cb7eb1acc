// Runs a retrieval plan on the running system: executePlan with RosArmBackend, the transit from
// wherever the arm stands to the plan's start planned on the map the plan was made on (objects
// in). The server's execution step, in its own file next to the arm backend it drives.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <trajectory_msgs/JointTrajectory.h>

#include "retrieval_core/ur5e_model.h"
#include "retrieval_core/world_model.h"
#include "retrieval_planner/cancel.h"
#include "retrieval_planner/planner.h"
#include "system_link.h"

namespace retrieval_planner {

struct PlanRunOptions {
  double transit_time = 5.0;  // s of motion planning for the transit to the plan's start
  const CancelToken* cancel = nullptr;
};

struct PlanRunOutcome {
  bool success = false;    // the target is held, out of the cabinet
  bool cancelled = false;
  std::string message;     // why it stopped
  size_t steps_done = 0;   // relocations finished
  double execution_time = 0.0;  // s, estimate from the trajectories and gripper actions
  std::vector<trajectory_msgs::JointTrajectory> executed;  // every trajectory the driver ran
};

// `progress` receives "pick", "step 0 grasp done", ... as the actions start and finish.
PlanRunOutcome runPlan(const PlanResult& plan, const retrieval_core::WorldModel& map,
                       const retrieval_core::UR5eModel& robot, SystemLink& link, const PlanRunOptions& options,
                       const std::function<void(const std::string&)>& progress);

}  // namespace retrieval_planner
