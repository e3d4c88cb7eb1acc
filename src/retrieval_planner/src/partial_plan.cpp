#include "retrieval_planner/partial_plan.h"

#include <algorithm>

#include "retrieval_planner/collision_world.h"

namespace retrieval_planner {

namespace {

// The map's walls, unknown space and unexplained cells; no object.
CollisionWorld staticObstacles(const retrieval_core::UR5eModel& robot, const retrieval_core::WorldModel& map) {
  CollisionWorld world(robot, map);
  world.setAllEnabled(false);
  return world;
}

}  // namespace

retrieval_core::WorldModel assumedFree(const retrieval_core::WorldModel& map, const retrieval_core::VoxelSet& cells) {
  retrieval_core::WorldModel out = map;
  for (const uint32_t c : cells.cells()) out.setState(c, retrieval_core::CellState::kFree);
  return out;
}

size_t leadingStepsValid(const retrieval_core::UR5eModel& robot, const retrieval_core::WorldModel& map,
                         const SearchProblem& problem, const PlanResult& plan) {
  const CollisionWorld world = staticObstacles(robot, map);
  size_t valid = 0;
  for (size_t i = 0; i < plan.steps.size() && i < plan.moves.size(); ++i, ++valid) {
    const PlanStep& step = plan.steps[i];
    const GraspMotion* place = problem.pickMotion(plan.moves[i].object, plan.moves[i].to);
    if (place == nullptr || !world.pathValid(step.pick_path) || !world.pathValid(step.place_path, &place->held) ||
        !world.pathValid(step.retreat_path))
      break;
  }
  return valid;
}

bool targetPathsValid(const retrieval_core::UR5eModel& robot, const retrieval_core::WorldModel& map,
                      const SearchProblem& problem, const PlanResult& plan) {
  const CollisionWorld world = staticObstacles(robot, map);
  const HeldObject& held = problem.reachability().target.held;
  return world.pathValid(plan.target_reach) && world.pathValid(plan.target_retrieve, &held);
}

void keepLeadingSteps(size_t steps, PlanResult* plan) {
  plan->steps.resize(std::min(steps, plan->steps.size()));
  plan->moves.resize(std::min(steps, plan->moves.size()));
  plan->objects_moved = plan->steps.size();
  plan->distance = 0.0;
  for (const PlanStep& st : plan->steps) plan->distance += st.distance;
  plan->target_reach.clear();
  plan->target_retrieve.clear();
}

}  // namespace retrieval_planner
