#include "reach_survey.h"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "retrieval_core/random.h"
#include "retrieval_core/scene_file.h"
#include "retrieval_core/world_model.h"
#include "ur5e_bullet_sim/sim_world.h"

namespace reach_survey {

using retrieval_core::Cabinet;
using retrieval_core::JointPath;

const char* outcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kNotPlaced: return "not_placed";
    case Outcome::kRetrievable: return "retrievable";
    case Outcome::kNoPath: return "no_path";
    case Outcome::kReachCollides: return "reach_collides";
    case Outcome::kGraspRefused: return "grasp_refused";
    case Outcome::kRetreatCollides: return "retreat_collides";
  }
  return "unknown";
}

AloneRetrievalCheck::AloneRetrievalCheck(const retrieval_core::GraspSetParams& grasps, double map_resolution,
                                         double budget_seconds, const retrieval_planner::GraspChoice& choice)
    : arm_(std::make_shared<ur5e_bullet_sim::UR5eArm>(robot_)),
      grasps_(grasps),
      map_resolution_(map_resolution),
      budget_seconds_(budget_seconds) {
  options_.choice = choice;
}

namespace {

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

}  // namespace

CheckResult AloneRetrievalCheck::check(const Cabinet& cabinet, const retrieval_core::ObjectClass& cls,
                                       const retrieval_core::Pose2D& pose) const {
  const double cpu_start = threadCpuSeconds();
  CheckResult r = checkUntimed(cabinet, cls, pose);
  r.cpu_seconds = threadCpuSeconds() - cpu_start;
  return r;
}

CheckResult AloneRetrievalCheck::checkUntimed(const Cabinet& cabinet, const retrieval_core::ObjectClass& cls,
                                              const retrieval_core::Pose2D& pose) const {
  CheckResult r;
  retrieval_core::Scene scene;
  scene.name = "survey";
  scene.cabinet = cabinet;
  retrieval_core::SceneObject o;
  o.name = cls.name;
  o.cls = cls.name;
  o.shape = cls.shape;
  o.size = cls.size;
  o.pose = pose;
  o.target = true;
  scene.objects = {o};
  try {
    retrieval_core::validateScene(scene);
  } catch (const retrieval_core::SceneError&) {
    return r;  // kNotPlaced
  }
  const retrieval_core::WorldModel map = retrieval_core::WorldModel::fromScene(scene, map_resolution_);
  const retrieval_planner::ReachabilityResult forp =
      retrieval_planner::planReachability(robot_, map, grasps_, options_, retrieval_planner::Budget(budget_seconds_));
  if (!forp.ok) {
    r.outcome = Outcome::kNoPath;
    return r;
  }
  r.rrt = !forp.target.straight;
  r.grasp = forp.target.grasp_in_cabinet;
  const JointPath& reach = forp.target.reach;
  ur5e_bullet_sim::SimWorld sim(scene, arm_);
  sim.setJoints(reach.front());
  const auto in = sim.checkPath(reach);
  if (!in.ok) {
    r.outcome = Outcome::kReachCollides;
    r.why = in.message;
    return r;
  }
  sim.setJoints(reach.back());
  const auto grasp = sim.grasp(static_cast<uint32_t>(retrieval_core::Scene::labelOf(0)));
  if (!grasp.ok) {
    r.outcome = Outcome::kGraspRefused;
    r.why = grasp.message;
    return r;
  }
  const JointPath retreat(reach.rbegin(), reach.rend());
  const auto out = sim.checkPath(retreat);
  if (!out.ok) {
    r.outcome = Outcome::kRetreatCollides;
    r.why = out.message;
    return r;
  }
  r.outcome = Outcome::kRetrievable;
  return r;
}

Cabinet mounted(Cabinet cabinet, double x, double z) {
  cabinet.x = x;
  cabinet.y = 0.0;
  cabinet.z = z;
  cabinet.yaw = 0.0;
  return cabinet;
}

FloorGrid floorGrid(const Cabinet& cabinet, double grid) {
  FloorGrid g;
  g.grid = grid;
  g.width = cabinet.width;
  g.nx = std::max(1, static_cast<int>(std::floor(cabinet.depth / grid + 1e-9)));
  g.ny = std::max(1, static_cast<int>(std::floor(cabinet.width / grid + 1e-9)));
  return g;
}

bool inGoalRegion(const Cabinet& cabinet, double x, double y) {
  return x <= 0.7 * cabinet.depth + 1e-9 && std::abs(y) <= 0.4 * cabinet.width + 1e-9;
}

double yawInBin(uint64_t seed, int class_index, int bin, int ix, int iy) {
  uint64_t key = seed;
  for (int v : {class_index, bin, ix, iy}) key = key * 1000003ULL + static_cast<uint64_t>(v + 1);
  retrieval_core::Random rng(key);
  rng.next();  // decorrelate neighbouring keys
  const double bin_width = 2.0 * M_PI / kYawBins;
  return std::remainder((bin + rng.uniform()) * bin_width, 2.0 * M_PI);
}

}  // namespace reach_survey
