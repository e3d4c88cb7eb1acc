#include "retrieval_planner/motion_planner.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "retrieval_core/reachability.h"
#include "retrieval_core/reach_path.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace retrieval_planner {

namespace {

void quietOmplOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(7);  // deterministic sampling for a fixed call sequence
  });
}

}  // namespace

void seedMotionPlanning(uint64_t seed) {
  quietOmplOnce();
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed == 0 ? 1 : seed));  // 0 would ask OMPL for a random seed
}

namespace {

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const CollisionWorld& world, const HeldObject* held,
           const SceneObject* avoid)
      : ob::StateValidityChecker(si), world_(world), held_(held), avoid_(avoid) {}
  bool isValid(const ob::State* state) const override {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    JointVector q;
    for (int i = 0; i < retrieval_core::kNumJoints; ++i) q[i] = s->values[i];
    return world_.valid(q, held_) && (avoid_ == nullptr || world_.robotClearOf(q, *avoid_, 0.0));
  }

 private:
  const CollisionWorld& world_;
  const HeldObject* held_;
  const SceneObject* avoid_;
};

}  // namespace

MotionPlanner::MotionPlanner(const CollisionWorld& world, const MotionPlannerOptions& options)
    : world_(world), options_(options) {
  quietOmplOnce();
}

std::optional<JointPath> MotionPlanner::plan(const JointVector& start, const JointVector& goal, const HeldObject* held,
                                             const Budget& budget, const SceneObject* avoid) const {
  auto valid = [&](const JointVector& q) {
    return world_.valid(q, held) && (avoid == nullptr || world_.robotClearOf(q, *avoid, 0.0));
  };
  if (!valid(start) || !valid(goal) || budget.stopRequested()) return std::nullopt;
  const auto& lim = world_.robot().limits();
  auto space = std::make_shared<ob::RealVectorStateSpace>(retrieval_core::kNumJoints);
  ob::RealVectorBounds bounds(retrieval_core::kNumJoints);
  for (int i = 0; i < retrieval_core::kNumJoints; ++i) {
    // The arm never needs more than one turn around the start to reach into the cabinet.
    bounds.setLow(i, std::max(lim.lower[i], std::min(start[i], goal[i]) - M_PI));
    bounds.setHigh(i, std::min(lim.upper[i], std::max(start[i], goal[i]) + M_PI));
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  auto si = ss.getSpaceInformation();
  ss.setStateValidityChecker(std::make_shared<Validity>(si, world_, held, avoid));
  si->setStateValidityCheckingResolution(options_.check_step / space->getMaximumExtent());
  ss.setPlanner(std::make_shared<og::RRTConnect>(si));
  ob::ScopedState<> s(space), g(space);
  for (int i = 0; i < retrieval_core::kNumJoints; ++i) {
    s[i] = start[i];
    g[i] = goal[i];
  }
  ss.setStartAndGoalStates(s, g);
  og::PathSimplifier simplifier(si);
  // RRTConnect is randomised: a run that found nothing in its time, or whose simplified path fails
  // the check below, is no proof, so up to `attempts` runs are made.
  for (int attempt = 0; attempt < std::max(1, options_.attempts) && !budget.stopRequested(); ++attempt) {
    if (attempt > 0) ss.clear();
    const Clock::time_point until = deadlineAfter(std::min(options_.max_time, budget.remaining()));
    int iterations = 0;  // RRTConnect asks once per iteration
    const ob::PlannerTerminationCondition ptc([&] {
      return ++iterations > options_.max_iterations || budget.stopRequested() || Clock::now() >= until;
    });
    if (ss.solve(ptc) != ob::PlannerStatus::EXACT_SOLUTION) continue;
    og::PathGeometric& path = ss.getSolutionPath();
    const Clock::time_point simplified_by = deadlineAfter(std::min(options_.simplify_time, budget.remaining()));
    int checks = 0;
    simplifier.simplify(path, ob::PlannerTerminationCondition([&] {
      return ++checks > options_.simplify_checks || budget.stopRequested() || Clock::now() >= simplified_by;
    }));
    JointPath out;
    for (size_t k = 0; k < path.getStateCount(); ++k) {
      const auto* st8 = path.getState(k)->as<ob::RealVectorStateSpace::StateType>();
      JointVector q;
      for (int i = 0; i < retrieval_core::kNumJoints; ++i) q[i] = st8->values[i];
      out.push_back(q);
    }
    // The simplifier checks motions at the space's resolution; make sure of the result at ours. A
    // carried object is checked at blocking_step: between two checks check_step apart its bottom
    // can dip into the floor it skims (generated scene large 52: 1.2 mm into the floor the
    // simulator measured, on a path that was valid at every check).
    bool ok = world_.pathValid(out, held, held != nullptr ? options_.blocking_step : options_.check_step);
    for (size_t k = 1; ok && avoid != nullptr && k < out.size(); ++k) {
      const int n = std::max(1, static_cast<int>(std::ceil((out[k] - out[k - 1]).cwiseAbs().maxCoeff() / options_.check_step)));
      for (int i = 1; i <= n && ok; ++i) ok = world_.robotClearOf(out[k - 1] + (out[k] - out[k - 1]) * (double(i) / n), *avoid, 0.0);
    }
    if (ok) return out;
  }
  return std::nullopt;
}

std::optional<JointPath> MotionPlanner::connect(const JointVector& start, const JointVector& goal,
                                                const HeldObject* held, const Budget& budget) const {
  if (world_.valid(start, held) && world_.segmentValid(start, goal, held, options_.check_step))
    return JointPath{start, goal};
  return plan(start, goal, held, budget);
}

std::optional<Eigen::Isometry3d> MotionPlanner::seatGrasp(const Eigen::Isometry3d& grasp,
                                                          const SceneObject& object) const {
  retrieval_core::ReachabilityParams p;
  p.seat_step = options_.seat_step;
  p.object_clearance = options_.object_clearance;
  return retrieval_core::seatGrasp(world_.robot(), world_.cabinet(), object, grasp, p);
}

std::vector<JointVector> MotionPlanner::graspIK(const Eigen::Isometry3d& grasp_in_cabinet, const JointVector& seed) const {
  return retrieval_core::graspIK(world_.robot(), world_.cabinet(), grasp_in_cabinet, seed);
}

std::vector<std::vector<Eigen::Isometry3d>> MotionPlanner::reachWaypoints(const Eigen::Isometry3d& grasp,
                                                                          const SceneObject& object,
                                                                          const HeldObject* held) const {
  // Carrying, the object too must be out of the cabinet before the arm turns towards the next place.
  const double extra = held ? held->model.footprintRadius() + 0.01 : 0.0;
  return retrieval_core::reachWaypointOptions(world_.cabinet(), object, grasp, options_.path, extra);
}

std::optional<JointPath> MotionPlanner::follow(const std::vector<Eigen::Isometry3d>& waypoints, const HeldObject* held,
                                               const JointVector& seed, const Budget* budget,
                                               const SceneObject* clear_of) const {
  retrieval_core::CartesianFollowParams params;
  params.step = options_.cartesian_step;
  params.max_joint_jump = options_.max_joint_jump;
  params.check_step = options_.check_step;
  // The object being reached is switched off in the world (the hand closes round it), but no
  // link may cut into it on the way: checked only at the grasp, an upper arm passing over a tall
  // box dipped into it (the simulator refused the path).
  auto valid = [&](const JointVector& q) {
    return world_.valid(q, held) && (clear_of == nullptr || world_.robotClearOf(q, *clear_of, 0.0));
  };
  retrieval_core::ConfigurationTest clear;
  if (clear_of != nullptr)
    clear = [&](const JointVector& q) { return world_.robotClearOf(q, *clear_of, options_.object_clearance); };
  std::function<bool()> stop;
  if (budget != nullptr) stop = [budget] { return budget->stopRequested(); };
  return retrieval_core::followCartesianPath(world_.robot(), world_.cabinet(), waypoints, seed, params, valid, clear, stop);
}

std::optional<JointPath> MotionPlanner::reach(const Eigen::Isometry3d& grasp, const SceneObject& object,
                                              const HeldObject* held, const JointVector& seed, const Budget* budget,
                                              bool clear_of_object) const {
  for (const auto& waypoints : reachWaypoints(grasp, object, held)) {
    auto path = follow(waypoints, held, seed, budget, clear_of_object ? &object : nullptr);
    if (path || (budget != nullptr && budget->stopRequested())) return path;
  }
  return std::nullopt;
}

}  // namespace retrieval_planner
