// RetrievalSession (home, reset, target, Algorithm 1, execution with the map updates) over the
// in-process robot (retrieval_sim_adapters: the simulator and fusion cores behind the ports). Only
// the test reads the simulator's ground truth.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "hand_scenes.h"
#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_planner/retrieval_session.h"
#include "retrieval_sim_adapters/sim_robot.h"
#include "viewpoint_selection/viewpoint_selector.h"

namespace {

using namespace retrieval_planner;
using retrieval_core::Scene;
using retrieval_planner_test::robot;

const GraspGenerator& grasps() {
  static const PrimitiveGraspGenerator generator;
  return generator;
}

// Generated small scene 1: MAS + OR-MCTS plans it at the first attempt (test_pipeline).
constexpr uint64_t kSeed = 1;

// `of` in the frame of `frame` (both cabinet-frame poses on the floor).
Pose2D relative(const Pose2D& frame, const Pose2D& of) {
  const double c = std::cos(frame.yaw), s = std::sin(frame.yaw), dx = of.x - frame.x, dy = of.y - frame.y;
  return {c * dx + s * dy, -s * dx + c * dy, of.yaw - frame.yaw};
}

size_t indexOf(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].name == name) return i;
  ADD_FAILURE() << name << " is not in the scene";
  return 0;
}

struct SimSession {
  explicit SimSession(uint64_t seed)
      : SimSession(retrieval_core::generateScene(seed, retrieval_core::SceneSize::kSmall, retrieval_core::SceneStyle::kEasy),
                   seed) {}
  SimSession(const Scene& s, uint64_t seed)
      : scene(s), sim(scene, robot()), selector(robot(), retrieval_core::CameraIntrinsics::wristCamera(), params(seed)) {}
  static viewpoint_selection::SelectorParams params(uint64_t seed) {
    viewpoint_selection::SelectorParams p;
    p.seed = seed;
    return p;
  }
  SessionRequest request(bool execute) const {
    SessionRequest r;
    r.target = scene.target()->name;
    r.pipeline.call_budget = 10.0;
    r.pipeline.time_limit = 60.0;
    r.pipeline.seed = kSeed;
    r.reset_map = true;
    r.execute = execute;
    return r;
  }
  SessionResult go(const SessionRequest& r, const CancelToken* cancel = nullptr, const SessionCallbacks& cb = {},
                   const SessionOptions& options = {}) {
    return RetrievalSession(robot(), grasps(), sim.arm(), sim.perception(), options).run(r, selector, cancel, cb);
  }
  Scene scene;
  retrieval_sim_adapters::SimRobot sim;
  viewpoint_selection::ViewpointSelector selector;
};

TEST(Session, PlansAndExecutesWithTheMapFollowingEveryPickAndPlace) {
  SimSession run(kSeed);
  std::vector<std::string> stages;
  SessionCallbacks cb;
  cb.execution = [&](const std::string& s) { stages.push_back(s); };
  const SessionResult r = run.go(run.request(true), nullptr, cb);
  ASSERT_TRUE(r.success) << r.failure_reason << ": " << r.message;
  EXPECT_EQ(r.failure_reason, "");
  EXPECT_TRUE(r.pipeline_ran);
  EXPECT_TRUE(r.executed);
  EXPECT_TRUE(r.execution.success) << r.execution.message;
  ASSERT_GE(r.pipeline.objects_moved, 1u);
  EXPECT_EQ(r.execution.steps_done, r.pipeline.objects_moved);
  EXPECT_GE(r.wall_time, r.pipeline.wall_time);
  ASSERT_FALSE(stages.empty());
  EXPECT_EQ(stages.back(), "target retrieve done");
  // The truth: the gripper holds the target, carried out past the opening (cabinet x < 0).
  const Scene now = run.sim.sim().scene();
  const int target = now.targetIndex();
  EXPECT_EQ(run.sim.sim().heldLabel(), Scene::labelOf(target));
  EXPECT_LT(now.objects[target].pose.x, 0.0);
  // The map followed each move: every moved object's model was carried with it, i.e. it stands
  // relative to the object where it stood before the pick (the fit's own error travels along).
  ASSERT_EQ(run.sim.arm().releases().size(), r.pipeline.objects_moved);
  for (const auto& placed : run.sim.arm().releases()) {
    const auto model = [&](const retrieval_core::WorldModel& map) -> std::optional<Pose2D> {
      for (const retrieval_core::ObjectEstimate& e : map.objects)
        if (e.model.name == placed.name) return e.model.pose;
      return std::nullopt;
    };
    const std::optional<Pose2D> before = model(r.pipeline.map), after = model(run.sim.perception().map());
    ASSERT_TRUE(before && after) << placed.name << " is not in the map before its pick or after its place";
    const Pose2D offset_before = relative(run.scene.objects[indexOf(run.scene, placed.name)].pose, *before);
    const Pose2D offset_after = relative(placed.pose, *after);
    EXPECT_NEAR(offset_after.x, offset_before.x, 1e-4) << placed.name;
    EXPECT_NEAR(offset_after.y, offset_before.y, 1e-4) << placed.name;
    EXPECT_NEAR(std::remainder(offset_after.yaw - offset_before.yaw, 2 * M_PI), 0.0, 1e-4) << placed.name;
  }
}

TEST(Session, PlanOnlyLeavesTheSceneAsItWasAndStartsFromHome) {
  SimSession run(kSeed);
  const Scene before = run.sim.sim().scene();
  const SessionResult r = run.go(run.request(false));
  ASSERT_TRUE(r.success) << r.failure_reason << ": " << r.message;
  EXPECT_FALSE(r.executed);
  EXPECT_EQ(r.message.rfind("planned: ", 0), 0u) << r.message;
  const Scene after = run.sim.sim().scene();
  for (size_t i = 0; i < before.objects.size(); ++i) {
    EXPECT_EQ(before.objects[i].pose.x, after.objects[i].pose.x);
    EXPECT_EQ(before.objects[i].pose.y, after.objects[i].pose.y);
  }
  EXPECT_EQ(run.sim.sim().heldLabel(), 0);
  // A second session on the same robot (a fresh selector, as the server makes one per goal) resets
  // the map and starts from home: the same views again.
  viewpoint_selection::ViewpointSelector fresh(robot(), retrieval_core::CameraIntrinsics::wristCamera(),
                                               SimSession::params(kSeed));
  const SessionResult again =
      RetrievalSession(robot(), grasps(), run.sim.arm(), run.sim.perception()).run(run.request(false), fresh);
  ASSERT_EQ(again.pipeline.views.size(), r.pipeline.views.size());
  for (size_t i = 0; i < r.pipeline.views.size(); ++i)
    EXPECT_TRUE(again.pipeline.views[i].view.joints.isApprox(r.pipeline.views[i].view.joints)) << "view " << i;
}

TEST(Session, UnknownTargetFailsBeforeAnySensingAndLeavesTheRobotUsable) {
  SimSession run(kSeed);
  SessionRequest bad = run.request(false);
  bad.target = "flux_capacitor";
  const SessionResult r = run.go(bad);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure_reason, "system");
  EXPECT_FALSE(r.pipeline_ran);
  EXPECT_NE(r.message.find("flux_capacitor"), std::string::npos) << r.message;
  EXPECT_EQ(run.sim.perception().captures(), 0);
  const SessionResult ok = run.go(run.request(false));
  EXPECT_TRUE(ok.success) << ok.failure_reason << ": " << ok.message;
}

TEST(Session, BadPipelineOptionsAreThePipelinesInvalidInput) {
  SimSession run(kSeed);
  SessionRequest bad = run.request(false);
  bad.pipeline.planner = "astar";
  const SessionResult r = run.go(bad);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure_reason, "invalid_input");
  EXPECT_NE(r.message.find("astar"), std::string::npos) << r.message;
}

TEST(Session, CancelDuringExecutionStopsTheArmMidPlan) {
  SimSession run(kSeed);
  CancelToken token;
  SessionCallbacks cb;
  bool picked = false;
  cb.execution = [&](const std::string& s) {
    if (s == "step 0 grasp done") {
      picked = true;
      token.cancel();
    }
  };
  const SessionResult r = run.go(run.request(true), &token, cb);
  ASSERT_TRUE(picked) << r.failure_reason << ": " << r.message;
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure_reason, "cancelled") << r.message;
  EXPECT_TRUE(r.executed);
  EXPECT_EQ(r.execution.steps_done, 0u);
  EXPECT_NE(run.sim.sim().heldLabel(), 0) << "stopped holding the first object, before its place";
}

// Generated small scene 7 (frozen): the target's path crosses cells behind a blocker that no view
// observes while the blocker stands there, so sensing alone ends scene_exhausted. Executing, the
// session moves what it can move clear of unknown space, looks again and retrieves the target.
constexpr uint64_t kHiddenSeed = 7;
SessionRequest hiddenRequest(const Scene& scene, bool execute) {
  SessionRequest r;
  r.target = scene.target()->name;
  r.pipeline.seed = kHiddenSeed;  // the benchmark's settings for the scene
  r.reset_map = true;
  r.execute = execute;
  return r;
}

TEST(Session, CellsNoViewSeesAreSensedOnceTheBlockersBeforeThemAreMoved) {
  SimSession run(retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_small_7.yaml"), kHiddenSeed);
  std::vector<std::string> stages;
  SessionCallbacks cb;
  cb.execution = [&](const std::string& s) { stages.push_back(s); };
  const SessionResult r = run.go(hiddenRequest(run.scene, true), nullptr, cb);
  ASSERT_TRUE(r.success) << r.failure_reason << ": " << r.message;
  ASSERT_GE(r.partial_rounds, 1);
  EXPECT_EQ(stages.front().rfind("partial plan 1: ", 0), 0u) << stages.front();
  EXPECT_EQ(stages.back(), "target retrieve done");
  // The result counts every round: each view once, the relocations of all rounds executed.
  EXPECT_EQ(static_cast<int>(r.pipeline.views.size()), r.pipeline.totalViews());
  EXPECT_EQ(r.pipeline.call_times.size(), static_cast<size_t>(r.pipeline.attempts));
  EXPECT_GE(r.pipeline.objects_moved, 1u);
  EXPECT_EQ(r.execution.steps_done, r.pipeline.objects_moved);
  EXPECT_EQ(run.sim.arm().releases().size(), r.pipeline.objects_moved);
  const Scene now = run.sim.sim().scene();
  const int target = now.targetIndex();
  EXPECT_EQ(run.sim.sim().heldLabel(), Scene::labelOf(target));
  EXPECT_LT(now.objects[target].pose.x, 0.0);
}

TEST(Session, WithoutExecutionOrPartialPlansCellsNoViewSeesExhaustTheScene) {
  const Scene scene = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_small_7.yaml");
  {
    SimSession run(scene, kHiddenSeed);  // plan only: a partial plan could not be followed
    const SessionResult r = run.go(hiddenRequest(scene, false));
    EXPECT_EQ(r.failure_reason, "scene_exhausted") << r.message;
    EXPECT_EQ(r.partial_rounds, 0);
  }
  SimSession run(scene, kHiddenSeed);
  SessionOptions none;
  none.max_partial_rounds = 0;
  const SessionResult r = run.go(hiddenRequest(scene, true), nullptr, {}, none);
  EXPECT_EQ(r.failure_reason, "scene_exhausted") << r.message;
  EXPECT_FALSE(r.executed);
  EXPECT_EQ(run.sim.arm().releases().size(), 0u);
}

TEST(Session, AReleasedModelIsCarriedWithTheGripperWhateverFrameItWasFittedIn) {
  const Eigen::Isometry3d cabinet = retrieval_planner_test::emptyCabinet().cabinet.pose();
  const JointVector grasp_at = robot().homeConfiguration();
  const Pose2D truth{0.40, 0.10, 1.424};
  const Pose2D turned{truth.x, truth.y, truth.yaw - M_PI / 2};  // a box fitted a quarter turn off
  const Pose2D same = carriedPose(robot(), cabinet, grasp_at, grasp_at, truth);
  EXPECT_NEAR(same.x, truth.x, 1e-9);
  EXPECT_NEAR(same.y, truth.y, 1e-9);
  EXPECT_NEAR(std::remainder(same.yaw - truth.yaw, 2 * M_PI), 0.0, 1e-9);
  // The base joint turns the arm about the base's vertical axis: the object turns with it.
  const double turn = 0.3;
  JointVector release_at = grasp_at;
  release_at[0] += turn;
  const Pose2D a = carriedPose(robot(), cabinet, grasp_at, release_at, truth);
  const Eigen::Vector3d expected =
      cabinet.inverse() * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * cabinet * Eigen::Vector3d(truth.x, truth.y, 0);
  EXPECT_NEAR(a.x, expected.x(), 1e-9);
  EXPECT_NEAR(a.y, expected.y(), 1e-9);
  EXPECT_NEAR(std::remainder(a.yaw - truth.yaw - turn, 2 * M_PI), 0.0, 1e-9);
  // The model fitted in the turned frame lands on the same spot, still a quarter turn off.
  const Pose2D b = carriedPose(robot(), cabinet, grasp_at, release_at, turned);
  EXPECT_NEAR(b.x, a.x, 1e-9);
  EXPECT_NEAR(b.y, a.y, 1e-9);
  EXPECT_NEAR(std::remainder(a.yaw - b.yaw - M_PI / 2, 2 * M_PI), 0.0, 1e-9);
}

}  // namespace
