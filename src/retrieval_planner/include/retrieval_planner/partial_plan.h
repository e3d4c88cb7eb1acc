// Relocations that can run before the scene is fully seen. Some unknown cells a plan needs cannot
// be observed from anywhere while the objects stand where they are: a slab behind a blocker's back
// face, the gap beside an object where a finger goes. Moving the blockers in front of them is what
// lets a camera see them. So, once sensing can uncover nothing more, the pipeline plans as though
// those cells were free (assumedFree) and keeps the plan's leading relocations whose motions meet no
// unknown space of the real map (leadingStepsValid): the caller executes them, and senses and plans
// again with those blockers out of the way. Nothing that meets an assumed cell is ever executed.
#pragma once

#include "retrieval_core/world_model.h"
#include "retrieval_planner/planner.h"

namespace retrieval_planner {

// `map` with `cells` observed free.
retrieval_core::WorldModel assumedFree(const retrieval_core::WorldModel& map, const retrieval_core::VoxelSet& cells);

// How many leading steps of `plan` (made by `problem`, on a map that differs from `map` only in
// assumed cells) keep every path clear of `map`'s walls, unknown space and unexplained cells, the
// object carried on its place path. The objects were checked by the planner; these are the only
// obstacles the assumption removed.
size_t leadingStepsValid(const retrieval_core::UR5eModel& robot, const retrieval_core::WorldModel& map,
                         const SearchProblem& problem, const PlanResult& plan);

// Whether the target's reach and retrieval of `plan` are clear of the same obstacles.
bool targetPathsValid(const retrieval_core::UR5eModel& robot, const retrieval_core::WorldModel& map,
                      const SearchProblem& problem, const PlanResult& plan);

// `plan` cut to its first `steps` relocations (moves, paths, totals), without the target's paths.
void keepLeadingSteps(size_t steps, PlanResult* plan);

}  // namespace retrieval_planner
