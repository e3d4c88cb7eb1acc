// f_orp: target path and V_target, blocking objects, their picks, unobserved swept cells.
#include <gtest/gtest.h>

#include "hand_scenes.h"

using namespace retrieval_planner_test;

TEST(Reachability, FreeTargetHasNoBlockers) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.30, 0.10, 0.034, 0.12, true));
  s.objects.push_back(cylinder("far", 0.30, -0.30));
  auto b = makeBundle(s);
  ASSERT_TRUE(b->reach.ok) << b->reach.message;
  EXPECT_TRUE(b->reach.blocking.empty());
  EXPECT_TRUE(b->reach.target.unobserved.empty());
  // V_target holds the target (it is carried out) and the hand reaches it from outside.
  const VoxelSet tcells = b->map.objectCells(s.objects[0]);
  EXPECT_EQ(tcells.intersectionSize(b->reach.target.swept), tcells.size());
  EXPECT_GT(b->reach.target.reach.size(), 2u);
}

TEST(Reachability, BlockerInFrontIsFoundWithItsPick) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.38, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("a", 0.15, 0.0));
  auto b = makeBundle(s);
  ASSERT_TRUE(b->reach.ok) << b->reach.message;
  ASSERT_EQ(b->reach.blocking, std::vector<int>{1});
  ASSERT_EQ(b->reach.picks.size(), 1u);
  ASSERT_TRUE(b->reach.picks[0].has_value());
  EXPECT_EQ(b->reach.picks[0]->object, 1);
  const VoxelSet acells = b->map.objectCells(s.objects[1]);
  EXPECT_EQ(acells.intersectionSize(b->reach.picks[0]->swept), acells.size());
}

TEST(Reachability, ChoosesTheSmallestTargetSweptVolume) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.33, 0.12, 0.034, 0.12, true));
  auto b = makeBundle(s);
  ASSERT_TRUE(b->reach.ok);
  CollisionWorldOptions wopt;
  wopt.unobserved_is_obstacle = false;
  CollisionWorld world(robot(), b->map, wopt);
  world.setAllEnabled(false);
  MotionPlanner planner(world);
  SweptVolumeBuilder sweeper(robot(), s.cabinet, b->map.grid());
  int compared = 0;
  for (const auto& g : grasps().grasps(s.objects[0])) {
    auto m = planGraspMotion(planner, sweeper, b->map, 0, s.objects[0], g.grasp_in_cabinet, true, Budget(5.0));
    if (!m) continue;
    ++compared;
    EXPECT_LE(b->reach.target.swept.size(), m->swept.size());
  }
  EXPECT_GT(compared, 1);
}

TEST(Reachability, ReportsUnobservedSweptCells) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.38, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("a", 0.15, 0.0));
  WorldModel map = WorldModel::fromScene(s, 0.01);
  // The front half of the cabinet unobserved.
  for (uint32_t c = 0; c < map.grid().size(); ++c)
    if (map.grid().centre(c).x() < 0.2 && map.state(c) == CellState::kFree) map.setState(c, CellState::kUnobserved);
  auto b = makeBundle(map);
  ASSERT_TRUE(b->reach.ok) << b->reach.message;
  // Every unobserved swept cell but those an object's primitive crosses (within half a cell).
  const auto unobservedOutsideObjects = [&](const VoxelSet& swept) {
    VoxelSet cells = map.cellsInState(CellState::kUnobserved, swept);
    for (const auto& o : s.objects) cells = cells.minus(map.objectCells(o, 0.005));
    return cells;
  };
  const VoxelSet expected = unobservedOutsideObjects(b->reach.target.swept);
  EXPECT_FALSE(expected.empty());
  EXPECT_EQ(b->reach.target.unobserved, expected);
  ASSERT_FALSE(b->reach.picks.empty());
  ASSERT_TRUE(b->reach.picks[0].has_value());
  EXPECT_EQ(b->reach.picks[0]->unobserved, unobservedOutsideObjects(b->reach.picks[0]->swept));
  // The search cannot use a V_target that crosses unobserved cells.
  std::string why;
  EXPECT_EQ(precheck(*b->problem, &why), FailureReason::kUnreachable);
  EXPECT_FALSE(why.empty());
}

// The inside of an object is never observed: with everything else known, the plan must not wait
// for it (no unobserved swept cell reported, the search may start) although it is unobserved.
TEST(Reachability, UnobservedInsideOfAnObjectIsTheObjects) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.38, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("a", 0.15, 0.0));
  WorldModel map = WorldModel::fromScene(s, 0.01);
  size_t hidden = 0;
  for (const auto& o : s.objects) {
    const VoxelSet inside = map.objectCells(o);
    for (uint32_t c : inside.cells()) map.setState(c, CellState::kUnobserved);
    hidden += inside.size();
  }
  ASSERT_GT(hidden, 100u);
  auto b = makeBundle(map);
  ASSERT_TRUE(b->reach.ok) << b->reach.message;
  ASSERT_EQ(b->reach.blocking.size(), 1u);  // "a" stands in front of the target
  EXPECT_TRUE(b->reach.target.unobserved.empty()) << b->reach.target.unobserved.size() << " cells";
  ASSERT_TRUE(b->reach.picks[0].has_value());
  EXPECT_TRUE(b->reach.picks[0]->unobserved.empty());
  std::string why;
  EXPECT_EQ(precheck(*b->problem, &why), FailureReason::kNone) << why;
  // The same cells just outside the objects are unknown space: reported.
  WorldModel shell = WorldModel::fromScene(s, 0.01);
  for (const auto& o : s.objects) {
    const VoxelSet around = shell.objectCells(o, 0.03).minus(shell.objectCells(o, 0.01));
    for (uint32_t c : around.cells()) shell.setState(c, CellState::kUnobserved);
  }
  auto bs = makeBundle(shell);
  ASSERT_TRUE(bs->reach.ok) << bs->reach.message;
  EXPECT_FALSE(bs->reach.target.unobserved.empty());
}

TEST(Reachability, BadInputIsReported) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("a", 0.15, 0.0));
  auto b = makeBundle(s);  // no target flagged
  EXPECT_FALSE(b->reach.ok);
  EXPECT_FALSE(b->reach.message.empty());
  std::string why;
  EXPECT_EQ(precheck(*b->problem, &why), FailureReason::kInvalidInput);
  // A target nobody can grasp (too wide for the gripper).
  Scene w = emptyCabinet();
  w.objects.push_back(cylinder("wide", 0.3, 0.0, 0.08, 0.12, true));
  auto bw = makeBundle(w);
  EXPECT_FALSE(bw->reach.ok);
}
