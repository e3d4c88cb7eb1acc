// Scenes as users write them (test/data, hand-made in the documented format): grasps the first
// grasp set lacked, the 2F-85 on a 76 mm can, every f_orp failure reason with its numbers, and an
// object that cannot be picked planned around. Each retrieval replays in the simulator.
#include <gtest/gtest.h>

#include "hand_scenes.h"
#include "retrieval_core/gripper.h"
#include "retrieval_core/scene_file.h"
#include "retrieval_planner/baselines.h"

using namespace retrieval_planner_test;

namespace {

Scene scene(const std::string& file) { return loadSceneFile(RETRIEVAL_TEST_DATA "/" + file); }

// The planner's own grasp set (hand_scenes' grasps() are the hand-built layouts' narrower cone).
const GraspGenerator& planner() {
  static const PrimitiveGraspGenerator generator;
  return generator;
}

// f_orp on the fully known scene, then OR-MCTS, then the plan replayed on the true scene.
struct Retrieval {
  explicit Retrieval(const Scene& s) : truth(s), bundle(makeBundle(WorldModel::fromScene(s, 0.01), planner())) {}
  std::string planAndReplay() {
    if (!bundle->reach.ok) return "f_orp: " + bundle->reach.message;
    plan = makePlanner("or_mcts")->plan(*bundle->problem, Budget(20.0), 1);
    if (!plan.success) return "no plan: " + plan.message;
    return replayInSimulator(truth, plan, *bundle->problem);
  }
  Scene truth;
  std::unique_ptr<Bundle> bundle;
  PlanResult plan;
};

// The first grasp set: yaws within 80 deg of straight in at 20 deg steps, level or 15 deg down, at
// half height; its jaw rule left 5 mm each side.
std::vector<GraspCandidate> firstSetGrasps(const SceneObject& o) {
  GraspSetParams p;
  p.max_yaw = 80.0 * M_PI / 180.0;
  p.yaw_step = 20.0 * M_PI / 180.0;
  p.pitches = {0.0, 15.0 * M_PI / 180.0};
  p.top = false;
  p.height_fractions = {0.5};
  std::vector<GraspCandidate> out;
  for (const auto& g : sampleGrasps(o, p))
    if (g.width + 2 * 0.005 <= 0.085) out.push_back(g);
  return out;
}

}  // namespace

TEST(AnyScene, WideSideTowardsTheJawsIsRetrievedByAGraspTheFirstSetLacked) {
  const Scene s = scene("wide_side_to_the_jaws.yaml");
  ASSERT_TRUE(firstSetGrasps(s.objects[0]).empty()) << "the first grasp set had a grasp of it";
  Retrieval r(s);
  EXPECT_EQ(r.planAndReplay(), "");
  ASSERT_TRUE(r.bundle->reach.ok);
  // The grasp closes across the 60 mm side: the approach is far from straight in, or from above.
  const Eigen::Isometry3d& g = r.bundle->reach.target.grasp_in_cabinet;
  const double width = retrieval_core::jawsHold(s.objects[0], g).width;
  EXPECT_NEAR(width, 0.06, 0.005);
  EXPECT_LT(std::abs(g.linear().col(2).x()), std::cos(40.0 * M_PI / 180.0));
}

TEST(AnyScene, A76mmChipsCanIsHeldAndRetrieved) {
  const Scene s = scene("chips_can_76mm.yaml");
  Retrieval r(s);
  EXPECT_EQ(r.planAndReplay(), "");
  ASSERT_TRUE(r.bundle->reach.ok);
  const retrieval_core::JawVerdict jaws = retrieval_core::jawsHold(s.objects[0], r.bundle->reach.target.grasp_in_cabinet);
  EXPECT_TRUE(jaws.holds) << jaws.why;
  EXPECT_NEAR(jaws.width, 0.076, 1e-9);
}

TEST(AnyScene, TooWideTargetIsUngraspableWithItsWidths) {
  Retrieval r(scene("target_too_wide.yaml"));
  ASSERT_FALSE(r.bundle->reach.ok);
  EXPECT_EQ(r.bundle->reach.failure, ReachFailure::kUngraspable);
  EXPECT_STREQ(reachFailureName(r.bundle->reach.failure), "target_ungraspable");
  EXPECT_NE(r.bundle->reach.message.find("102 mm"), std::string::npos) << r.bundle->reach.message;
  EXPECT_NE(r.bundle->reach.message.find("77 mm"), std::string::npos) << r.bundle->reach.message;
}

TEST(AnyScene, TargetBeyondTheArmIsOutOfReachSayingWhereTheReachEnds) {
  Retrieval r(scene("target_beyond_reach.yaml"));
  ASSERT_FALSE(r.bundle->reach.ok);
  EXPECT_EQ(r.bundle->reach.failure, ReachFailure::kOutOfReach) << r.bundle->reach.message;
  EXPECT_STREQ(reachFailureName(r.bundle->reach.failure), "target_out_of_reach");
  EXPECT_NE(r.bundle->reach.message.find("the UR5e reaches 0.82 m"), std::string::npos) << r.bundle->reach.message;
  EXPECT_NE(r.bundle->reach.message.find("1.35 m from the robot base"), std::string::npos) << r.bundle->reach.message;
}

TEST(AnyScene, TargetTheArmReachesOnlyThroughTheCabinetHasNoPath) {
  Retrieval r(scene("target_no_path.yaml"));
  ASSERT_FALSE(r.bundle->reach.ok);
  EXPECT_EQ(r.bundle->reach.failure, ReachFailure::kNoPath) << r.bundle->reach.message;
  EXPECT_STREQ(reachFailureName(r.bundle->reach.failure), "no_target_path");
  EXPECT_NE(r.bundle->reach.message.find("the arm reaches"), std::string::npos) << r.bundle->reach.message;
}

TEST(AnyScene, TargetBehindUnpickableObjectsIsBlockedNamingThem) {
  Retrieval r(scene("behind_unpickable.yaml"));
  ASSERT_FALSE(r.bundle->reach.ok);
  EXPECT_EQ(r.bundle->reach.failure, ReachFailure::kBlockedByUnpickable) << r.bundle->reach.message;
  EXPECT_STREQ(reachFailureName(r.bundle->reach.failure), "blocked_by_unpickable");
  ASSERT_FALSE(r.bundle->reach.unpickable.empty());
  for (int u : r.bundle->reach.unpickable) {
    EXPECT_EQ(r.truth.objects[u].cls, "pitcher_base");
    EXPECT_NE(r.bundle->reach.message.find(r.truth.objects[u].name + " is too wide for the jaws"), std::string::npos)
        << r.bundle->reach.message;
  }
}

TEST(AnyScene, UnpickableBlockerIsPlannedAround) {
  const Scene s = scene("around_unpickable.yaml");
  // The can stands in the straight way in: with no grasp of its own, it cannot be moved away.
  ASSERT_TRUE(planner().grasps(s.objects[1]).empty());
  Retrieval r(s);
  EXPECT_EQ(r.planAndReplay(), "");
  ASSERT_TRUE(r.bundle->reach.ok) << r.bundle->reach.message;
  EXPECT_EQ(r.bundle->reach.unpickable, std::vector<int>{1});
  EXPECT_TRUE(r.bundle->reach.blocking.empty());
  EXPECT_EQ(r.plan.objects_moved, 0u);
}
