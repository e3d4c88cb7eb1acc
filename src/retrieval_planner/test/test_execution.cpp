// Plan execution (plan_execution.h): the runner's own logic against a recording fake arm, the time
// parametrisation against the driver's trajectory check, and plans made by OR-MCTS on the true map
// of generated scenes executed in the simulator (SimArm), with refusals that must move nothing.
// EXECUTION_SCENES=n runs n generated scenes (default 6) and prints what planned and executed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>

#include "hand_scenes.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_planner/baselines.h"
#include "retrieval_planner/plan_execution.h"
#include "retrieval_sim_adapters/sim_arm.h"
#include "ur5e_bullet_sim/trajectory_check.h"
#include "ur5e_bullet_sim/ur5e_arm.h"

using namespace retrieval_planner_test;
using retrieval_sim_adapters::SimArm;
using ur5e_bullet_sim::SimWorld;

namespace {

// Records every call; refuses call number `refuse_at` (0-based) with "told to refuse".
class FakeArm : public ArmBackend {
 public:
  JointVector q = JointVector::Zero();
  std::vector<std::string> calls;
  int refuse_at = -1;

  JointVector joints() const override { return q; }
  bool executePath(const JointPath& path, std::string* error) override {
    if (refused("path", error)) return false;
    q = path.back();
    return true;
  }
  bool grasp(int label, std::string* error) override { return !refused("grasp " + std::to_string(label), error); }
  bool release(retrieval_core::Pose2D*, std::string* error) override { return !refused("release", error); }

 private:
  bool refused(const std::string& call, std::string* error) {
    calls.push_back(call);
    if (static_cast<int>(calls.size()) - 1 != refuse_at) return false;
    *error = "told to refuse";
    return true;
  }
};

// Two steps (labels 2, 3) and the target (label 1), every path one move of joint 0 from where
// the previous one ended: 0.1 + 0.2 + 0.1 per step, 0.3 + 0.3 for the target (1.4 rad in all).
PlanResult syntheticPlan() {
  PlanResult p;
  p.success = true;
  p.target_label = 1;
  JointVector q = JointVector::Zero();
  auto next = [&](double d) {
    JointVector b = q;
    b[0] += d;
    const JointPath path{q, b};
    q = b;
    return path;
  };
  for (int i = 0; i < 2; ++i) {
    PlanStep s;
    s.label = 2 + i;
    s.pick_path = next(0.1);
    s.place_path = next(0.2);
    s.retreat_path = next(-0.1);
    p.steps.push_back(s);
  }
  p.target_reach = next(0.3);
  p.target_retrieve = next(-0.3);
  return p;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Waypoints of all the plan's paths.
size_t waypointCount(const PlanResult& plan) {
  size_t n = plan.target_reach.size() + plan.target_retrieve.size();
  for (const auto& step : plan.steps) n += step.pick_path.size() + step.place_path.size() + step.retreat_path.size();
  return n;
}

}  // namespace

TEST(TimeParameterize, FastestJointAtTheScaledLimitAndTheDriverAcceptsIt) {
  const JointVector vmax = ur5eMaxVelocity();
  JointVector a = JointVector::Zero(), b = a, c = a;
  b[0] = 0.5;
  b[3] = -0.2;
  c = b;
  c[2] = 0.9;
  const TimedTrajectory t = timeParameterize({a, b, b, c}, vmax, 0.5);
  ASSERT_EQ(t.points.size(), 3u) << "the repeated waypoint is dropped";
  EXPECT_DOUBLE_EQ(t.times[0], 0.0);
  // As fast as the limits allow, on a whole-nanosecond grid with one nanosecond to spare a step.
  EXPECT_GT(t.times[1], 0.5 / (0.5 * vmax[0]));
  EXPECT_LE(t.times[1], 0.5 / (0.5 * vmax[0]) + 2e-9);
  EXPECT_GT(t.times[2] - t.times[1], 0.9 / (0.5 * vmax[2]));
  EXPECT_LE(t.times[2] - t.times[1], 0.9 / (0.5 * vmax[2]) + 2e-9);
  EXPECT_NEAR(t.duration(), t.times[2], 0.0);

  // At full speed the driver's check accepts the trajectory, and any faster one it refuses.
  const TimedTrajectory full = timeParameterize({a, b, c}, vmax, 1.0);
  const auto& names = retrieval_core::UR5eModel::jointNames();
  auto check = [&](double time_scale) {
    std::vector<ur5e_bullet_sim::TrajectoryPointIn> points(full.points.size());
    for (size_t i = 0; i < points.size(); ++i) {
      points[i].time = full.times[i] * time_scale;
      points[i].positions.assign(full.points[i].data(), full.points[i].data() + 6);
    }
    return ur5e_bullet_sim::checkTrajectory(std::vector<std::string>(names.begin(), names.end()), points, a,
                                            robot().limits());
  };
  EXPECT_TRUE(check(1.0).ok()) << check(1.0).message;
  EXPECT_FALSE(check(0.99).ok());
  EXPECT_TRUE(contains(check(0.99).message, "rad/s"));
}

// A step of a few microseconds after tens of seconds of motion: its time difference, rounded where
// the times are that large, must still leave the joint within its limit, and the driver must take
// the trajectory (benchmark: a place path refused at "3.142 rad/s, limit 3.142").
TEST(TimeParameterize, TinyStepsLateInALongPathAreNeverFasterThanTheLimit) {
  const JointVector vmax = ur5eMaxVelocity();
  JointPath path{JointVector::Zero()};
  for (int i = 0; i < 40; ++i) {
    JointVector q = path.back();
    q[1] = i % 2 == 0 ? 2.0 : -2.0;
    path.push_back(q);
  }
  for (int i = 0; i < 400; ++i) {
    JointVector q = path.back();
    q[1] += 1e-6 * (1 + i % 7);
    path.push_back(q);
  }
  const TimedTrajectory t = timeParameterize(path, vmax, 1.0);
  ASSERT_EQ(t.points.size(), path.size());
  ASSERT_GT(t.duration(), 40.0);
  for (size_t i = 1; i < t.points.size(); ++i) {
    const JointVector speed = (t.points[i] - t.points[i - 1]).cwiseAbs() / (t.times[i] - t.times[i - 1]);
    ASSERT_TRUE((speed.array() <= vmax.array()).all()) << "segment " << i << ": " << speed.transpose();
  }
  std::vector<ur5e_bullet_sim::TrajectoryPointIn> points(t.points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    points[i].time = t.times[i];
    points[i].positions.assign(t.points[i].data(), t.points[i].data() + 6);
  }
  const auto& names = retrieval_core::UR5eModel::jointNames();
  const auto checked = ur5e_bullet_sim::checkTrajectory(std::vector<std::string>(names.begin(), names.end()), points,
                                                        path.front(), robot().limits());
  EXPECT_TRUE(checked.ok()) << checked.message;
}

TEST(TimeParameterize, RefusesBadInput) {
  const JointVector vmax = ur5eMaxVelocity();
  JointVector nan = JointVector::Zero();
  nan[4] = std::nan("");
  EXPECT_TRUE(timeParameterize({}, vmax).points.empty());
  EXPECT_TRUE(timeParameterize({JointVector::Zero(), nan}, vmax).points.empty());
  EXPECT_TRUE(timeParameterize({JointVector::Zero()}, vmax, 0.0).points.empty());
  EXPECT_TRUE(timeParameterize({JointVector::Zero()}, vmax, 1.5).points.empty());
  EXPECT_TRUE(timeParameterize({JointVector::Zero()}, JointVector::Zero()).points.empty());
  const TimedTrajectory one = timeParameterize({JointVector::Zero()}, vmax);
  ASSERT_EQ(one.points.size(), 1u);
  EXPECT_EQ(one.duration(), 0.0);
}

TEST(ExecutePlan, RunsEveryActionInOrderAndAccounts) {
  FakeArm arm;
  std::vector<ExecutionProgress> events;
  ExecutionOptions options;
  const ExecutionResult r =
      executePlan(syntheticPlan(), arm, options, nullptr, [&](const ExecutionProgress& p) { events.push_back(p); });
  ASSERT_TRUE(r.success) << r.message;
  const std::vector<std::string> expected = {"path", "grasp 2", "path", "release", "path",    "path", "grasp 3",
                                             "path", "release", "path", "path",    "grasp 1", "path"};
  EXPECT_EQ(arm.calls, expected);
  EXPECT_EQ(r.steps_done, 2u);
  EXPECT_EQ(r.actions_done, 13u);
  EXPECT_EQ(r.message, "");
  EXPECT_NEAR(r.path_length, 1.4, 1e-12);
  // Each waypoint's time is rounded up to whole nanoseconds, one more to spare (timeParameterize).
  const double ideal = 1.4 / (options.speed_scale * M_PI) + 5 * options.gripper_time;
  EXPECT_GT(r.execution_time, ideal);
  EXPECT_LE(r.execution_time, ideal + 2e-9 * waypointCount(syntheticPlan()));
  ASSERT_EQ(events.size(), 26u);
  EXPECT_EQ(events[0].stage, ExecutionStage::kPick);
  EXPECT_EQ(events[0].step, 0);
  EXPECT_FALSE(events[0].done);
  EXPECT_TRUE(events[1].done);
  EXPECT_EQ(events[7].stage, ExecutionStage::kRelease);
  EXPECT_EQ(events[7].steps, 2u);
  EXPECT_EQ(events[25].stage, ExecutionStage::kTargetRetrieve);
  EXPECT_EQ(events[25].step, -1);
}

TEST(ExecutePlan, RelocationsOnlyRunsTheStepsAndLeavesTheTarget) {
  PlanResult partial = syntheticPlan();
  partial.target_reach.clear();  // a partial plan (PipelineResult::partial) has no target paths
  partial.target_retrieve.clear();
  FakeArm whole;
  const ExecutionResult refused = executePlan(partial, whole);
  EXPECT_EQ(refused.failed_stage, ExecutionStage::kValidate);
  EXPECT_TRUE(contains(refused.message, "target reach path is empty")) << refused.message;
  EXPECT_TRUE(whole.calls.empty());

  ExecutionOptions options;
  options.relocations_only = true;
  FakeArm arm;
  const ExecutionResult r = executePlan(partial, arm, options);
  ASSERT_TRUE(r.success) << r.message;
  const std::vector<std::string> expected = {"path", "grasp 2", "path", "release", "path",
                                             "path", "grasp 3", "path", "release", "path"};
  EXPECT_EQ(arm.calls, expected);
  EXPECT_EQ(r.steps_done, 2u);
  EXPECT_NEAR(r.path_length, 0.8, 1e-12);

  PlanResult nothing = partial;
  nothing.steps.clear();
  FakeArm idle;
  const ExecutionResult empty = executePlan(nothing, idle, options);
  EXPECT_EQ(empty.failed_stage, ExecutionStage::kValidate);
  EXPECT_TRUE(contains(empty.message, "no step")) << empty.message;
  EXPECT_TRUE(idle.calls.empty());
}

TEST(ExecutePlan, StopsAtTheFirstRefusalNamingStepAndReason) {
  FakeArm arm;
  arm.refuse_at = 6;  // the grasp of step 1
  const ExecutionResult r = executePlan(syntheticPlan(), arm);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(arm.calls.size(), 7u) << "nothing after the refusal";
  EXPECT_EQ(r.failed_stage, ExecutionStage::kGrasp);
  EXPECT_EQ(r.failed_step, 1);
  EXPECT_EQ(r.steps_done, 1u);
  EXPECT_EQ(r.actions_done, 6u);
  EXPECT_EQ(r.message, "step 1 grasp of label 3 failed: told to refuse");

  FakeArm path_arm;
  path_arm.refuse_at = 10;  // the target's reach
  const ExecutionResult p = executePlan(syntheticPlan(), path_arm);
  EXPECT_EQ(p.failed_stage, ExecutionStage::kTargetReach);
  EXPECT_EQ(p.steps_done, 2u);
  EXPECT_TRUE(contains(p.message, "target reach path (2 waypoints) refused: told to refuse")) << p.message;
}

TEST(ExecutePlan, RefusesInvalidPlansBeforeAnyCall) {
  std::vector<std::pair<PlanResult, std::string>> cases;
  PlanResult failed = syntheticPlan();
  failed.success = false;
  failed.reason = FailureReason::kNoFreeSpace;
  cases.push_back({failed, "did not succeed (no_free_space"});
  PlanResult nan = syntheticPlan();
  nan.steps[1].place_path[1][2] = std::nan("");
  cases.push_back({nan, "step 1 place path: waypoint 1 is not finite"});
  PlanResult gap = syntheticPlan();
  gap.steps[1].retreat_path.front()[0] += 0.05;
  cases.push_back({gap, "step 1 retreat path starts 0.05"});
  PlanResult empty = syntheticPlan();
  empty.target_retrieve.clear();
  cases.push_back({empty, "target retrieve path is empty"});
  PlanResult label = syntheticPlan();
  label.steps[0].label = 0;
  cases.push_back({label, "step 0 grasps label 0"});
  PlanResult no_target = syntheticPlan();
  no_target.target_label = 0;
  cases.push_back({no_target, "names no target"});
  for (const auto& [plan, why] : cases) {
    FakeArm arm;
    const ExecutionResult r = executePlan(plan, arm);
    EXPECT_FALSE(r.success) << why;
    EXPECT_EQ(r.failed_stage, ExecutionStage::kValidate) << why;
    EXPECT_TRUE(contains(r.message, why)) << r.message;
    EXPECT_TRUE(contains(r.message, "nothing moved")) << r.message;
    EXPECT_TRUE(arm.calls.empty()) << why;
  }
  FakeArm arm;
  ExecutionOptions options;
  options.speed_scale = 0.0;
  EXPECT_EQ(executePlan(syntheticPlan(), arm, options).failed_stage, ExecutionStage::kValidate);
  EXPECT_TRUE(arm.calls.empty());
}

TEST(ExecutePlan, AnArmAwayFromTheStartNeedsATransitPlanner) {
  FakeArm arm;
  arm.q[1] = 0.2;
  const ExecutionResult r = executePlan(syntheticPlan(), arm);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failed_stage, ExecutionStage::kTransit);
  EXPECT_TRUE(contains(r.message, "no transit planner")) << r.message;
  EXPECT_TRUE(arm.calls.empty());
  // Within the start tolerance the plan runs as it is.
  FakeArm near;
  near.q[1] = 0.005;
  EXPECT_TRUE(executePlan(syntheticPlan(), near).success);
  EXPECT_EQ(near.calls.size(), 13u);
}

TEST(ExecutePlan, CancelStopsBeforeTheNextAction) {
  CancelToken token;
  ExecutionOptions options;
  options.cancel = &token;
  token.cancel();
  FakeArm before;
  const ExecutionResult r0 = executePlan(syntheticPlan(), before, options);
  EXPECT_TRUE(r0.cancelled);
  EXPECT_FALSE(r0.success);
  EXPECT_TRUE(before.calls.empty());
  token.reset();
  FakeArm during;
  const ExecutionResult r1 = executePlan(syntheticPlan(), during, options, nullptr, [&](const ExecutionProgress& p) {
    if (p.done && p.stage == ExecutionStage::kGrasp) token.cancel();
  });
  EXPECT_TRUE(r1.cancelled);
  EXPECT_EQ(during.calls.size(), 2u);
  EXPECT_EQ(r1.failed_stage, ExecutionStage::kPlace);
  EXPECT_EQ(r1.message, "cancelled before step 0 place");
}

// ---- in the simulator ----

namespace {

int scenesToRun() {
  const char* env = std::getenv("EXECUTION_SCENES");
  const int n = env != nullptr ? std::atoi(env) : 0;
  return n > 0 ? n : 6;
}

// Where each moved object was placed last, by scene index.
std::map<int, Pose2D> finalPlaces(const PlanResult& plan) {
  std::map<int, Pose2D> out;
  for (const PlanStep& st : plan.steps) out[st.label - 1] = st.place;
  return out;
}

// "" when, after a successful execution, the sim holds the target out of the cabinet, every moved
// object stands where the plan put it, the others where they were, and the arm collides with nothing.
std::string checkOutcome(const Scene& truth, const PlanResult& plan, const SimWorld& sim) {
  const Scene now = sim.scene();
  const int target = plan.target_label - 1;
  if (sim.heldLabel() != plan.target_label) return "the gripper holds label " + std::to_string(sim.heldLabel());
  if (!(now.objects[target].pose.x < 0.0))
    return "the target is still in the cabinet (x = " + std::to_string(now.objects[target].pose.x) + ")";
  const auto places = finalPlaces(plan);
  for (size_t i = 0; i < now.objects.size(); ++i) {
    if (static_cast<int>(i) == target) continue;
    const auto it = places.find(static_cast<int>(i));
    const Pose2D want = it != places.end() ? it->second : truth.objects[i].pose;
    const double off = std::hypot(now.objects[i].pose.x - want.x, now.objects[i].pose.y - want.y);
    if (off > (it != places.end() ? 0.01 : 1e-9))
      return now.objects[i].name + " stands " + std::to_string(off) + " m from where it should";
  }
  const auto c = sim.checkConfiguration(sim.joints());
  return c.ok ? "" : "final configuration: " + c.message;
}

Scene freeTarget() {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.38, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("far", 0.30, -0.30));
  return s;
}

}  // namespace

TEST(ExecuteInSimulator, GeneratedScenesPlannedOnTheTrueMapRunToTheEnd) {
  static const PrimitiveGraspGenerator generator;  // as test_generated
  const int n = scenesToRun();
  int planned = 0, executed = 0, moved = 0;
  double length = 0.0, time = 0.0;
  for (int seed = 1; seed <= n; ++seed) {
    const Scene s = generateScene(seed, seed % 2 ? SceneSize::kSmall : SceneSize::kLarge, SceneStyle::kEasy);
    auto b = makeBundle(WorldModel::fromScene(s, 0.01), generator);
    const PlanResult plan = makePlanner("or_mcts")->plan(*b->problem, Budget(10.0), seed);
    if (!plan.success) {
      std::printf("scene %d: no plan (%s: %s)\n", seed, failureName(plan.reason), plan.message.c_str());
      continue;
    }
    ++planned;
    SimWorld sim(s, std::make_shared<ur5e_bullet_sim::UR5eArm>());
    SimArm arm(sim);
    const ExecutionResult r = executePlan(plan, arm);
    EXPECT_TRUE(r.success) << "scene " << seed << ": " << r.message;
    if (!r.success) continue;
    EXPECT_EQ(r.steps_done, plan.steps.size());
    EXPECT_EQ(arm.pathsExecuted(), 3 * plan.steps.size() + 2);
    const std::string outcome = checkOutcome(s, plan, sim);
    EXPECT_EQ(outcome, "") << "scene " << seed;
    EXPECT_GT(r.path_length, 0.0);
    // SimArm ran every path at full speed, the estimate at half speed plus the gripper (the two
    // round each waypoint's time to whole nanoseconds apart: timeParameterize).
    EXPECT_NEAR(r.execution_time, 2.0 * arm.duration() + (2 * plan.steps.size() + 1) * 0.5, 2e-9 * waypointCount(plan));
    executed += outcome.empty();
    moved += static_cast<int>(plan.steps.size());
    length += r.path_length;
    time += r.execution_time;
    std::printf("scene %d: %zu objects moved, path %.2f rad, estimate %.1f s\n", seed, plan.steps.size(), r.path_length,
                r.execution_time);
  }
  std::printf("RESULT scenes=%d planned=%d executed=%d objects_moved=%d path_rad=%.2f exec_time_s=%.1f\n", n, planned,
              executed, moved, length, time);
  EXPECT_GE(planned, n - 1 - n / 10);
  EXPECT_EQ(executed, planned);
}

TEST(ExecuteInSimulator, FromAnotherConfigurationThroughATransit) {
  const Scene s = freeTarget();
  auto b = makeBundle(s);
  const PlanResult plan = makePlanner("or_mcts")->plan(*b->problem, Budget(10.0), 1);
  ASSERT_TRUE(plan.success) << plan.message;
  SimWorld sim(s, std::make_shared<ur5e_bullet_sim::UR5eArm>());
  JointVector away = robot().homeConfiguration();
  away[0] += 0.5;
  away[1] -= 0.2;
  ASSERT_TRUE(sim.checkConfiguration(away).ok);
  sim.setJoints(away);
  SimArm arm(sim);
  const ExecutionResult without = executePlan(plan, arm);
  EXPECT_EQ(without.failed_stage, ExecutionStage::kTransit);
  EXPECT_EQ(sim.joints(), away);
  // The transit planned on the map the plan was made on, objects in.
  CollisionWorld world(robot(), b->map);
  MotionPlanner transit(world);
  const ExecutionResult r = executePlan(plan, arm, {}, &transit);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.actions_done, 4u);
  EXPECT_EQ(arm.pathsExecuted(), 3u);
  EXPECT_EQ(checkOutcome(s, plan, sim), "");

  // No transit from outside the joint limits, none from joints the arm cannot report.
  ExecutionOptions quick;
  quick.transit_time = 0.2;
  FakeArm beyond;
  beyond.q = JointVector::Constant(7.0);
  const ExecutionResult r1 = executePlan(plan, beyond, quick, &transit);
  EXPECT_EQ(r1.failed_stage, ExecutionStage::kTransit);
  EXPECT_TRUE(contains(r1.message, "no transit from the arm's joints")) << r1.message;
  EXPECT_TRUE(beyond.calls.empty());
  FakeArm unknown;
  unknown.q[2] = std::nan("");
  const ExecutionResult r2 = executePlan(plan, unknown, quick, &transit);
  EXPECT_EQ(r2.failed_stage, ExecutionStage::kTransit);
  EXPECT_TRUE(contains(r2.message, "non-finite joints")) << r2.message;
  EXPECT_TRUE(unknown.calls.empty());
}

// An object the map does not know stands in the target's path: the path is refused before it
// starts, naming what would hit the intruder, and the arm stays where it was.
TEST(ExecuteInSimulator, APathThroughAnUnknownObjectIsRefusedAndNothingMoves) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.38, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("a", 0.15, 0.0));
  auto b = makeBundle(s);
  const PlanResult plan = makePlanner("or_mcts")->plan(*b->problem, Budget(10.0), 1);
  ASSERT_TRUE(plan.success) << plan.message;
  ASSERT_EQ(plan.steps.size(), 1u);
  // A can between A's old pose and the target, clear of A's pick and place motions.
  const auto& P = *b->problem;
  const Move& m = plan.moves[0];
  const VoxelSet& pick = P.pickMotion(m.object, m.from)->swept;
  const VoxelSet& place = P.pickMotion(m.object, m.to)->swept;
  Scene truth;
  for (double x = 0.30; x >= 0.22 && truth.objects.empty(); x -= 0.01) {
    const SceneObject in = cylinder("intruder", x, 0.0, 0.025, 0.12);
    const VoxelSet cells = b->map.objectCells(in, 0.01);
    if (cells.intersects(pick) || cells.intersects(place) || !cells.intersects(P.reachability().target.swept)) continue;
    if (footprintsOverlap(in, s.objects[0], 0.005)) continue;
    truth = s;
    truth.objects.push_back(in);
  }
  ASSERT_FALSE(truth.objects.empty()) << "no spot for the intruder";
  SimWorld sim(truth, std::make_shared<ur5e_bullet_sim::UR5eArm>());
  SimArm arm(sim);
  const ExecutionResult r = executePlan(plan, arm);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.steps_done, 1u) << r.message;
  EXPECT_EQ(r.failed_stage, ExecutionStage::kTargetReach) << r.message;
  EXPECT_TRUE(contains(r.message, "target reach path")) << r.message;
  EXPECT_TRUE(contains(r.message, "collides with intruder")) << r.message;
  EXPECT_EQ(sim.joints(), plan.steps[0].retreat_path.back()) << "the arm stays where the retreat left it";
  EXPECT_EQ(sim.heldLabel(), 0);
  EXPECT_EQ(arm.pathsExecuted(), 3u);
  // A alone was moved, to its planned place.
  EXPECT_LT(std::hypot(sim.scene().objects[1].pose.x - plan.steps[0].place.x,
                       sim.scene().objects[1].pose.y - plan.steps[0].place.y),
            0.01);

  // The same path executed directly on SimArm is refused too; a path that does not start at the
  // arm is refused by the trajectory check.
  std::string error;
  EXPECT_FALSE(arm.executePath(plan.target_reach, &error));
  EXPECT_TRUE(contains(error, "intruder")) << error;
  EXPECT_FALSE(arm.executePath(plan.steps[0].pick_path, &error));
  EXPECT_TRUE(contains(error, "trajectory rejected")) << error;
  EXPECT_EQ(sim.joints(), plan.steps[0].retreat_path.back());
}

TEST(ExecuteInSimulator, GraspOfAnObjectOutOfReachFailsWithTheReason) {
  const Scene s = freeTarget();
  auto b = makeBundle(s);
  PlanResult plan = makePlanner("or_mcts")->plan(*b->problem, Budget(10.0), 1);
  ASSERT_TRUE(plan.success) << plan.message;
  ASSERT_TRUE(plan.steps.empty());
  plan.target_label = Scene::labelOf(1);  // "far", nowhere near the target's grasp
  SimWorld sim(s, std::make_shared<ur5e_bullet_sim::UR5eArm>());
  SimArm arm(sim);
  const ExecutionResult r = executePlan(plan, arm);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failed_stage, ExecutionStage::kTargetGrasp);
  EXPECT_TRUE(contains(r.message, "target grasp of label 2 failed: ")) << r.message;
  EXPECT_GT(r.message.size(), std::string("target grasp of label 2 failed: ").size() + 5) << "the simulator's reason";
  EXPECT_EQ(sim.joints(), plan.target_reach.back());
  EXPECT_EQ(sim.heldLabel(), 0);
  std::string error;
  EXPECT_FALSE(arm.grasp(99, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_FALSE(arm.grasp(0, &error));
  EXPECT_FALSE(arm.release(nullptr, &error)) << "nothing is held";
  EXPECT_FALSE(error.empty());
}

TEST(ExecuteInSimulator, AnInvalidPlanMovesNothing) {
  const Scene s = freeTarget();
  auto b = makeBundle(s);
  const PlanResult good = makePlanner("or_mcts")->plan(*b->problem, Budget(10.0), 1);
  ASSERT_TRUE(good.success) << good.message;
  SimWorld sim(s, std::make_shared<ur5e_bullet_sim::UR5eArm>());
  SimArm arm(sim);
  const JointVector home = sim.joints();
  PlanResult nan = good;
  nan.target_retrieve.back()[5] = std::nan("");
  PlanResult failed;
  failed.reason = FailureReason::kTimeOut;
  for (const PlanResult* p : {&nan, &failed}) {
    const ExecutionResult r = executePlan(*p, arm);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.failed_stage, ExecutionStage::kValidate);
    EXPECT_TRUE(contains(r.message, "invalid plan, nothing moved")) << r.message;
    EXPECT_EQ(arm.pathsExecuted(), 0u);
    EXPECT_EQ(sim.joints(), home);
  }
  std::string error;
  JointPath bad = good.target_reach;
  bad[1][0] = std::nan("");
  EXPECT_FALSE(arm.executePath(bad, &error));
  EXPECT_EQ(error, "path not finite");
  EXPECT_FALSE(arm.executePath({}, &error));
  EXPECT_EQ(error, "empty path");
  EXPECT_EQ(sim.joints(), home);
}
