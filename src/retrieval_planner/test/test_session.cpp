// RetrievalSession (home, reset, target, Algorithm 1, execution with the map updates) over the
// in-process robot (retrieval_sim_adapters: the simulator and fusion cores behind the ports). Only
// the test reads the simulator's ground truth.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hand_scenes.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_planner/retrieval_session.h"
#include "retrieval_sim_adapters/sim_robot.h"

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

struct SimSession {
  explicit SimSession(uint64_t seed)
      : scene(retrieval_core::generateScene(seed, retrieval_core::SceneSize::kSmall, retrieval_core::SceneStyle::kEasy)),
        sim(scene, robot()),
        selector(robot(), retrieval_core::CameraIntrinsics::wristCamera(), params(seed)) {}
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
  SessionResult go(const SessionRequest& r, const CancelToken* cancel = nullptr, const SessionCallbacks& cb = {}) {
    return RetrievalSession(robot(), grasps(), sim.arm(), sim.perception()).run(r, selector, cancel, cb);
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
  // The map followed each move: every moved object is mapped where the arm released it.
  ASSERT_EQ(run.sim.arm().releases().size(), r.pipeline.objects_moved);
  for (const auto& placed : run.sim.arm().releases()) {
    bool found = false;
    for (const retrieval_core::ObjectEstimate& e : run.sim.perception().map().objects)
      if (e.model.name == placed.name) {
        found = true;
        EXPECT_NEAR(e.model.pose.x, placed.pose.x, 1e-6) << placed.name;
        EXPECT_NEAR(e.model.pose.y, placed.pose.y, 1e-6) << placed.name;
      }
    EXPECT_TRUE(found) << placed.name << " is not in the map after its place";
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

}  // namespace
