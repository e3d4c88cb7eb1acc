// Hand-built scenes and the f_orp + search problem bundle the planner tests share.
#pragma once

#include <memory>

#include "retrieval_core/scene.h"
#include "retrieval_core/world_model.h"
#include "retrieval_planner/planner.h"

namespace retrieval_planner_test {

using namespace retrieval_core;
using namespace retrieval_planner;

Scene emptyCabinet(double depth = 0.5, double width = 0.8, double height = 0.4);
SceneObject cylinder(const std::string& name, double x, double y, double r = 0.034, double h = 0.12, bool target = false);
SceneObject box(const std::string& name, double x, double y, double sx, double sy, double h, double yaw = 0.0);

const UR5eModel& robot();
const GraspGenerator& grasps();

// The map, f_orp and the search problem on it.
struct Bundle {
  WorldModel map;
  ReachabilityResult reach;
  std::unique_ptr<SearchProblem> problem;
};
std::unique_ptr<Bundle> makeBundle(const WorldModel& map, const SearchOptions& options = {});
// With another grasp generator (it must outlive the bundle).
std::unique_ptr<Bundle> makeBundle(const WorldModel& map, const GraspGenerator& generator, const SearchOptions& options = {});
std::unique_ptr<Bundle> makeBundle(const Scene& scene, double resolution = 0.01);

// Per cell, 1 for the cells of `sets` grown by `grow` cells in x and y (and 1 in z).
std::vector<uint8_t> grownMask(const WorldModel& map, const std::vector<const VoxelSet*>& sets, int grow);
// Keeps the cells of `keep` (and the objects) as they are and turns every other free cell into
// `fill`: hand-made scenes whose only free space is where a test wants it.
WorldModel restrictFree(const WorldModel& map, const std::vector<uint8_t>& keep, CellState fill);

}  // namespace retrieval_planner_test

namespace retrieval_planner_test {

// Replays a successful plan on the true scene in the simulator core (executePlan on a SimArm):
// every path collision-free and a valid trajectory, every grasp and release accepted, each object
// released within 1 cm of its planned place, no other object in V_target when the target is
// grasped, the target carried out. "" when all holds, else what failed.
std::string replayInSimulator(const Scene& truth, const PlanResult& plan, const SearchProblem& problem);

}  // namespace retrieval_planner_test
