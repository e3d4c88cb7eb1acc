// Every plan any planner returns on generated scenes replays in the simulator without a collision
// and leaves V_target empty.
#include <gtest/gtest.h>

#include "hand_scenes.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_planner/baselines.h"

using namespace retrieval_planner_test;

TEST(Generated, EveryPlanReplaysInTheSimulator) {
  // The planner's own grasp set (a superset of the easy generator's cone).
  static const PrimitiveGraspGenerator generator;
  int or_solved = 0, scenes = 0, replayed = 0;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const Scene s = generateScene(seed, seed % 2 ? SceneSize::kSmall : SceneSize::kLarge, SceneStyle::kEasy);
    ++scenes;
    for (const auto& name : plannerNames()) {
      auto b = makeBundle(WorldModel::fromScene(s, 0.01), generator);
      const PlanResult r = makePlanner(name)->plan(*b->problem, Budget(10.0), seed);
      if (name == "or_mcts") or_solved += r.success;
      if (!r.success) continue;
      EXPECT_EQ(replayInSimulator(s, r, *b->problem), "") << name << " seed " << seed;
      ++replayed;
    }
  }
  EXPECT_GE(or_solved, scenes - 1);
  EXPECT_GE(replayed, scenes);
}
