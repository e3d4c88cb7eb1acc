#include "plan_runner.h"

#include "retrieval_planner/collision_world.h"
#include "retrieval_planner/motion_planner.h"
#include "retrieval_planner/plan_execution.h"
#include "ros_arm_backend.h"

namespace retrieval_planner {

PlanRunOutcome runPlan(const PlanResult& plan, const retrieval_core::WorldModel& map,
                       const retrieval_core::UR5eModel& robot, SystemLink& link, const PlanRunOptions& options,
                       const std::function<void(const std::string&)>& progress) {
  const CollisionWorld world(robot, map);  // with the map's objects, as the planner saw them
  const MotionPlanner transit(world);
  ExecutionOptions eo;
  eo.speed_scale = link.params().speed_scale;
  eo.transit_time = options.transit_time;
  eo.cancel = options.cancel;
  RosArmBackend arm(link, options.cancel);
  const auto report = [&](const ExecutionProgress& p) {
    if (progress)
      progress((p.step >= 0 ? "step " + std::to_string(p.step) + " " : std::string()) + stageName(p.stage) +
               (p.done ? " done" : ""));
  };
  const ExecutionResult ex = executePlan(plan, arm, eo, &transit, report);
  PlanRunOutcome out;
  out.success = ex.success;
  // A cancel during a motion stops the driver's goal: the path fails rather than being skipped.
  out.cancelled = ex.cancelled || (options.cancel != nullptr && options.cancel->cancelled());
  out.message = ex.message;
  out.steps_done = ex.steps_done;
  out.execution_time = ex.execution_time;
  out.executed = arm.executed();
  return out;
}

}  // namespace retrieval_planner
