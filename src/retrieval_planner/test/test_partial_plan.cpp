// Partial plans (partial_plan.h): a plan made with unknown cells assumed free runs only as far as
// its relocations keep clear of the unknown space of the map as it is.
#include <gtest/gtest.h>

#include "hand_scenes.h"
#include "retrieval_planner/baselines.h"
#include "retrieval_planner/partial_plan.h"

using namespace retrieval_planner_test;

namespace {

// The target at the back with two cans in its way, one behind the other: two relocations.
struct TwoBlockers {
  TwoBlockers() {
    Scene s = emptyCabinet();
    s.objects.push_back(cylinder("target", 0.38, 0.0, 0.034, 0.12, true));
    s.objects.push_back(cylinder("near", 0.15, 0.0));
    s.objects.push_back(cylinder("far", 0.26, 0.0));
    bundle = makeBundle(s);
    plan = makePlanner("or_mcts")->plan(*bundle->problem, Budget(10.0), 1);
  }
  // The map with the columns around where step `i` sets its object down unobserved, floor to top:
  // a pocket large enough to hide an object, which the step's place motion carries it into.
  WorldModel unknownAtPlaceOf(size_t i) const {
    WorldModel map = bundle->map;
    const auto& g = map.grid();
    const Pose2D at = plan.steps[i].place;
    for (uint32_t c = 0; c < g.size(); ++c) {
      const Eigen::Vector3d p = g.centre(c);
      if (std::hypot(p.x() - at.x, p.y() - at.y) < 0.06) map.setState(c, CellState::kUnobserved);
    }
    return map;
  }
  std::unique_ptr<Bundle> bundle;
  PlanResult plan;
};

}  // namespace

TEST(PartialPlan, EveryStepOfAPlanRunsOnTheMapItWasMadeOn) {
  const TwoBlockers t;
  ASSERT_TRUE(t.plan.success) << t.plan.message;
  ASSERT_EQ(t.plan.steps.size(), 2u);
  EXPECT_EQ(leadingStepsValid(robot(), t.bundle->map, *t.bundle->problem, t.plan), 2u);
  EXPECT_TRUE(targetPathsValid(robot(), t.bundle->map, *t.bundle->problem, t.plan));
}

TEST(PartialPlan, AStepIntoUnknownSpaceAndTheStepsAfterItDoNotRun) {
  const TwoBlockers t;
  ASSERT_TRUE(t.plan.success) << t.plan.message;
  ASSERT_EQ(t.plan.steps.size(), 2u);
  // The second place lands in unknown space: only the first relocation may run.
  const WorldModel second = t.unknownAtPlaceOf(1);
  EXPECT_EQ(leadingStepsValid(robot(), second, *t.bundle->problem, t.plan), 1u);
  // The first place does: nothing may run, though the second step's motions may be clear of it.
  const WorldModel first = t.unknownAtPlaceOf(0);
  EXPECT_EQ(leadingStepsValid(robot(), first, *t.bundle->problem, t.plan), 0u);
  // Assumed free, the same cells hold nothing back.
  VoxelSet unknown = first.cellsInState(CellState::kUnobserved);
  EXPECT_EQ(leadingStepsValid(robot(), assumedFree(first, unknown), *t.bundle->problem, t.plan), 2u);
}

TEST(PartialPlan, UnknownSpaceOnTheTargetsPathStopsItsRetrieval) {
  const TwoBlockers t;
  ASSERT_TRUE(t.plan.success) << t.plan.message;
  // Unknown space where the target stands around it, from above (its grasp passes there).
  WorldModel map = t.bundle->map;
  const auto& g = map.grid();
  for (uint32_t c = 0; c < g.size(); ++c) {
    const Eigen::Vector3d p = g.centre(c);
    if (std::abs(p.x() - 0.30) < 0.03 && std::abs(p.y()) < 0.06 && map.state(c) == CellState::kFree)
      map.setState(c, CellState::kUnobserved);
  }
  EXPECT_FALSE(targetPathsValid(robot(), map, *t.bundle->problem, t.plan));
}

TEST(PartialPlan, ACutPlanKeepsItsLeadingStepsAndTheirTotalsOnly) {
  const TwoBlockers t;
  ASSERT_TRUE(t.plan.success) << t.plan.message;
  ASSERT_EQ(t.plan.steps.size(), 2u);
  PlanResult cut = t.plan;
  keepLeadingSteps(1, &cut);
  ASSERT_EQ(cut.steps.size(), 1u);
  ASSERT_EQ(cut.moves.size(), 1u);
  EXPECT_EQ(cut.steps[0].label, t.plan.steps[0].label);
  EXPECT_EQ(cut.objects_moved, 1u);
  EXPECT_DOUBLE_EQ(cut.distance, t.plan.steps[0].distance);
  EXPECT_TRUE(cut.target_reach.empty());
  EXPECT_TRUE(cut.target_retrieve.empty());
}
