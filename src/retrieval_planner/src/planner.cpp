#include "retrieval_planner/planner.h"

#include <algorithm>

namespace retrieval_planner {

const char* failureName(FailureReason reason) {
  switch (reason) {
    case FailureReason::kNone: return "none";
    case FailureReason::kTimeOut: return "time_out";
    case FailureReason::kNoFreeSpace: return "no_free_space";
    case FailureReason::kUnreachable: return "unreachable";
    case FailureReason::kCancelled: return "cancelled";
    case FailureReason::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

FailureReason precheck(const SearchProblem& problem, std::string* message) {
  const auto& reach = problem.reachability();
  if (problem.target() < 0) {
    *message = "no (single) target object in the world model";
    return FailureReason::kInvalidInput;
  }
  if (!reach.ok) {
    *message = "no target path: " + reach.message;
    return FailureReason::kUnreachable;
  }
  if (!problem.targetPathValid()) {
    *message = "the target path crosses unobserved or occupied cells (sense V_target first)";
    return FailureReason::kUnreachable;
  }
  std::vector<int> unreachable;
  problem.candidates(problem.initial(), nullptr, &unreachable);
  if (const Budget* b = problem.budget(); b != nullptr && b->stopRequested()) {
    *message = "stopped before the search began";  // an interrupted pick computation is no verdict
    return b->cancelled() ? FailureReason::kCancelled : FailureReason::kTimeOut;
  }
  if (!unreachable.empty()) {
    *message = "no pick motion for object " + std::to_string(unreachable.front()) + " in V_target";
    return FailureReason::kUnreachable;
  }
  return FailureReason::kNone;
}

namespace {

JointPath reversed(JointPath p) {
  std::reverse(p.begin(), p.end());
  return p;
}

void append(JointPath& to, const JointPath& from) {
  for (const auto& q : from)
    if (to.empty() || (to.back() - q).cwiseAbs().maxCoeff() > 1e-9) to.push_back(q);
}

}  // namespace

void finishPlan(const SearchProblem& problem, const std::vector<Move>& moves, const Budget& budget, bool with_paths,
                PlanResult* result) {
  result->moves = moves;
  result->objects_moved = moves.size();
  result->distance = 0.0;
  for (const Move& m : moves) result->distance += m.distance;
  result->success = true;
  result->reason = FailureReason::kNone;
  if (problem.target() >= 0) result->target_label = problem.map().objects[problem.target()].label;
  if (!with_paths) return;

  const auto& map = problem.map();
  CollisionWorldOptions wopt;
  CollisionWorld world(problem.motionPlanner().world().robot(), map, wopt);
  // A failed transit would throw the whole plan away: RRTConnect gets three runs for each.
  MotionPlannerOptions transit = problem.motionPlanner().options();
  transit.attempts = 3;
  MotionPlanner planner(world, transit);
  JointVector q = world.robot().homeConfiguration();
  SearchState s = problem.initial();
  auto fail = [&](const std::string& why) {
    result->success = false;
    result->reason = budget.cancelled() ? FailureReason::kCancelled
                     : budget.expired() ? FailureReason::kTimeOut
                                        : FailureReason::kUnreachable;
    result->message = why;
    result->steps.clear();
  };
  result->steps.clear();
  for (const Move& m : moves) {
    const GraspMotion* pick = problem.pickMotion(m.object, m.from);
    const GraspMotion* place = problem.pickMotion(m.object, m.to);
    if (pick == nullptr || place == nullptr) return fail("a move lost its motion");
    PlanStep step;
    step.object = m.object;
    step.label = map.objects[m.object].label;
    step.pick = problem.pose(m.object, m.from);
    step.place = problem.pose(m.object, m.to);
    step.pick_grasp = pick->grasp_in_cabinet;
    step.place_grasp = place->grasp_in_cabinet;
    step.distance = m.distance;
    // The transit to the pre-grasp keeps clear of the object too; only carrying it is it switched off.
    auto to_pick = planner.connect(q, pick->reach.front(), nullptr, budget);
    if (!to_pick) return fail("no transit to the pick of object " + std::to_string(m.object));
    world.setEnabled(m.object, false);
    append(step.pick_path, *to_pick);
    append(step.pick_path, pick->reach);
    append(step.place_path, reversed(pick->reach));
    auto across = planner.connect(pick->reach.front(), place->reach.front(), &place->held, budget);
    if (!across) return fail("no transit carrying object " + std::to_string(m.object));
    append(step.place_path, *across);
    append(step.place_path, place->reach);
    step.retreat_path = reversed(place->reach);
    s = problem.apply(s, m);
    world.setObjectPose(m.object, step.place);
    world.setEnabled(m.object, true);
    q = step.retreat_path.back();
    result->steps.push_back(std::move(step));
  }
  const GraspMotion& t = problem.reachability().target;
  auto to_target = planner.connect(q, t.reach.front(), nullptr, budget);
  if (!to_target) return fail("no transit to the target's pre-grasp");
  result->target_reach.clear();
  append(result->target_reach, *to_target);
  append(result->target_reach, t.reach);
  result->target_retrieve = reversed(t.reach);
}

}  // namespace retrieval_planner
