#include "hand_scenes.h"

#include "retrieval_core/scene_file.h"

namespace retrieval_planner_test {

Scene emptyCabinet(double depth, double width, double height) {
  Scene s;
  s.name = "hand_built";
  s.cabinet.depth = depth;
  s.cabinet.width = width;
  s.cabinet.height = height;
  s.cabinet = defaultCabinetPlacement(s.cabinet);  // where the simulator puts it
  return s;
}

SceneObject cylinder(const std::string& name, double x, double y, double r, double h, bool target) {
  SceneObject o;
  o.name = name;
  o.cls = "soup_can";
  o.shape = ShapeType::kCylinder;
  o.size = Eigen::Vector3d(2 * r, 2 * r, h);
  o.pose = {x, y, 0.0};
  o.target = target;
  return o;
}

SceneObject box(const std::string& name, double x, double y, double sx, double sy, double h, double yaw) {
  SceneObject o;
  o.name = name;
  o.cls = "cracker_box";
  o.shape = ShapeType::kBox;
  o.size = Eigen::Vector3d(sx, sy, h);
  o.pose = {x, y, yaw};
  return o;
}

const UR5eModel& robot() {
  static const UR5eModel model;
  return model;
}

const GraspGenerator& grasps() {
  // The hand-built layouts were designed with the first grasp cone: level and 15 deg side grasps,
  // yaws within 40 deg of straight in at 20 deg steps, at half height, both rolls.
  static const PrimitiveGraspGenerator generator([] {
    GraspSetParams p;
    p.max_yaw = 40.0 * M_PI / 180.0;
    p.yaw_step = 20.0 * M_PI / 180.0;
    p.pitches = {0.0, 15.0 * M_PI / 180.0};
    p.top = false;
    p.height_fractions = {0.5};
    return p;
  }());
  return generator;
}

std::unique_ptr<Bundle> makeBundle(const WorldModel& map, const SearchOptions& options) {
  return makeBundle(map, grasps(), options);
}

std::unique_ptr<Bundle> makeBundle(const WorldModel& map, const GraspGenerator& generator, const SearchOptions& options) {
  auto b = std::make_unique<Bundle>();
  b->map = map;
  b->reach = planReachability(robot(), b->map, generator, ReachabilityOptions{}, Budget(20.0));
  b->problem = std::make_unique<SearchProblem>(robot(), b->map, b->reach, generator, options);
  return b;
}

std::unique_ptr<Bundle> makeBundle(const Scene& scene, double resolution) {
  return makeBundle(WorldModel::fromScene(scene, resolution));
}

std::vector<uint8_t> grownMask(const WorldModel& map, const std::vector<const VoxelSet*>& sets, int grow) {
  const auto& g = map.grid();
  std::vector<uint8_t> m(g.size(), 0);
  for (const VoxelSet* s : sets)
    for (uint32_t c : s->cells()) {
      const Eigen::Vector3i ijk = g.cell(c);
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -grow; dj <= grow; ++dj)
          for (int di = -grow; di <= grow; ++di) {
            const Eigen::Vector3i n = ijk + Eigen::Vector3i(di, dj, dk);
            if (g.inside(n)) m[g.linear(n)] = 1;
          }
    }
  return m;
}

WorldModel restrictFree(const WorldModel& map, const std::vector<uint8_t>& keep, CellState fill) {
  WorldModel out = map;
  for (uint32_t c = 0; c < out.grid().size(); ++c)
    if (!keep[c] && out.state(c) == CellState::kFree) out.setState(c, fill);
  return out;
}

}  // namespace retrieval_planner_test

#include <cmath>

#include "retrieval_planner/plan_execution.h"
#include "retrieval_sim_adapters/sim_arm.h"
#include "ur5e_bullet_sim/sim_world.h"
#include "ur5e_bullet_sim/ur5e_arm.h"

namespace retrieval_planner_test {

using retrieval_sim_adapters::SimArm;

std::string replayInSimulator(const Scene& truth, const PlanResult& plan, const SearchProblem& problem) {
  ur5e_bullet_sim::SimWorld sim(truth, std::make_shared<ur5e_bullet_sim::UR5eArm>());
  SimArm arm(sim);
  // executePlan runs and checks the actions; the progress callback adds the replay's own checks and
  // stops the run (through the cancel token) at the first that fails.
  std::string failed;
  CancelToken stop;
  ExecutionOptions options;
  options.cancel = &stop;
  const int target = truth.targetIndex();
  auto check = [&](const ExecutionProgress& p) {
    if (p.stage == ExecutionStage::kRelease && p.done) {
      const PlanStep& st = plan.steps[p.step];
      const Pose2D& at = arm.releases().back().pose;
      if (std::hypot(at.x - st.place.x, at.y - st.place.y) > 0.01)
        failed = "step " + std::to_string(p.step) + " (object " + std::to_string(st.object) +
                 "): released away from the planned place";
    }
    if (p.stage == ExecutionStage::kTargetGrasp && !p.done) {  // V_target must be empty before the target leaves
      // Empty: the robot along the target's path, and the target carried back out, touch no other
      // object where the simulator has it now.
      const Scene now = sim.scene();
      const CollisionWorld world(robot(), WorldModel::fromScene(now, problem.map().grid().resolution));
      const GraspMotion& out = problem.reachability().target;
      for (size_t i = 0; i < now.objects.size() && failed.empty(); ++i)
        if (static_cast<int>(i) != target && !world.pathClearOf(out.reach, &out.held, now.objects[i], 0.0, 0.002))
          failed = "object " + now.objects[i].name + " still in V_target";
    }
    if (!failed.empty()) stop.cancel();
  };
  const ExecutionResult r = executePlan(plan, arm, options, nullptr, check);
  if (!failed.empty()) return failed;
  if (!r.success) return r.message;
  if (plan.target_label != Scene::labelOf(target))
    return "the plan retrieved label " + std::to_string(plan.target_label);
  return "";
}

}  // namespace retrieval_planner_test
