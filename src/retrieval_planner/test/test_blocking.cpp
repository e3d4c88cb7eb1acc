// Which objects are in a motion's way: the swept volume's cells are padded for the grid, and an
// object whose cells meet them blocks only when the robot, or the object it carries, really comes
// within blocking_clearance of it (MotionPlannerOptions). Objects in the gap beside a path are no
// blockers, for f_orp (V_target), the search's terminal test and the blockers' picks alike.
#include <gtest/gtest.h>

#include <optional>

#include "hand_scenes.h"
#include "retrieval_planner/baselines.h"

using namespace retrieval_planner_test;

namespace {

constexpr double kScanStep = 0.002;

// Where a small can beside `motion` (at depth x, scanning sideways from y0 outwards) meets the
// motion's cells but keeps `clear` from the motion itself; and the last place, nearer, where it
// comes within the blocking clearance of the motion. Both are found on the planner's own motion,
// so the test does not depend on the hand's dimensions.
struct Gap {
  std::optional<double> clear_y, close_y;
};
Gap scanBeside(const WorldModel& map, const GraspMotion& motion, double x, double y0, double clear) {
  const CollisionWorld world(robot(), map);
  const double blocking = MotionPlannerOptions().blocking_clearance, step = MotionPlannerOptions().blocking_step;
  auto clearOf = [&](const GraspMotion& m, const SceneObject& o, double c) {
    return world.pathClearOf(m.reach, &m.held, o, c, step);
  };
  Gap gap;
  for (double y = y0; y < y0 + 0.2 && !gap.clear_y; y += kScanStep) {
    const SceneObject can = cylinder("can", x, y, 0.02, 0.12);
    if (!map.objectCells(can).intersects(motion.swept)) break;  // past the padded cells
    if (clearOf(motion, can, clear))
      gap.clear_y = y;
    else if (!clearOf(motion, can, blocking))
      gap.close_y = y;
  }
  return gap;
}

}  // namespace

TEST(ExactBlocking, ACanInTheCellsBesideTheTargetPathIsNoBlocker) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.38, 0.0, 0.034, 0.12, true));
  const auto alone = makeBundle(s);
  ASSERT_TRUE(alone->reach.ok) << alone->reach.message;
  // 2 mm more than the blocking clearance: clear of it however the scan's steps fall.
  const Gap gap = scanBeside(alone->map, alone->reach.target, 0.22, 0.0,
                             MotionPlannerOptions().blocking_clearance + 0.002);
  ASSERT_TRUE(gap.clear_y.has_value()) << "no place beside the path inside its padded cells";
  ASSERT_TRUE(gap.close_y.has_value());

  Scene beside = s;
  beside.objects.push_back(cylinder("can", 0.22, *gap.clear_y, 0.02, 0.12));
  const auto b = makeBundle(beside);
  ASSERT_TRUE(b->reach.ok) << b->reach.message;
  ASSERT_TRUE(b->map.objectCells(beside.objects[1]).intersects(b->reach.target.swept));
  EXPECT_TRUE(b->reach.blocking.empty());
  EXPECT_TRUE(b->problem->terminal(b->problem->initial()));
  const PlanResult plan = makePlanner("oracle")->plan(*b->problem, Budget(20.0), 1);
  ASSERT_TRUE(plan.success) << plan.message;
  EXPECT_EQ(plan.objects_moved, 0u);
  // The simulator takes the target out past the can without touching it.
  EXPECT_EQ(replayInSimulator(beside, plan, *b->problem), "");

  // Nearer the path, within the clearance, the same can is a blocker.
  Scene close = s;
  close.objects.push_back(cylinder("can", 0.22, *gap.close_y, 0.02, 0.12));
  const auto c = makeBundle(close);
  ASSERT_TRUE(c->reach.ok) << c->reach.message;
  EXPECT_EQ(c->reach.blocking, std::vector<int>{1});
  EXPECT_FALSE(c->problem->terminal(c->problem->initial()));
}

TEST(ExactBlocking, ACanInTheColumnsBesideABlockersPickDoesNotBlockIt) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.42, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("a", 0.22, 0.0));
  // Beside the pick's way in, nearer the opening than the blocker: the first place (scanning
  // outwards) where the can's footprint meets the pick's columns, the search's test, but the pick
  // keeps 2 mm more than the blocking clearance from it.
  const double clear = MotionPlannerOptions().blocking_clearance + 0.002;
  std::unique_ptr<Bundle> b;
  Scene beside;
  for (double y = 0.05; y < 0.2 && !b; y += 2 * kScanStep) {
    beside = s;
    beside.objects.push_back(cylinder("can", 0.10, y, 0.02, 0.12));
    auto candidate = makeBundle(beside);
    ASSERT_TRUE(candidate->reach.ok) << candidate->reach.message;
    if (candidate->reach.blocking != std::vector<int>{1} || !candidate->reach.picks[0]) continue;
    const GraspMotion& pick = *candidate->reach.picks[0];
    const SearchProblem& p = *candidate->problem;
    const bool in_columns = ColumnMap(pick.swept, candidate->map.grid()).blocks(p.footprint(2, ObjectSlot{}, false),
                                                                               p.heightCells(2, false));
    if (in_columns && CollisionWorld(robot(), candidate->map)
                          .pathClearOf(pick.reach, &pick.held, beside.objects[2], clear, MotionPlannerOptions().blocking_step))
      b = std::move(candidate);
  }
  ASSERT_TRUE(b) << "no place beside the pick inside its columns";
  // The blocker is picked free by f_orp's pick itself, not by an alternative that avoids the can.
  EXPECT_EQ(b->problem->pickSlot(b->problem->initial(), 1), ObjectSlot{});
  bool has_motion = false;
  EXPECT_TRUE(b->problem->pickBlockers(b->problem->initial(), 1, &has_motion).empty());
  EXPECT_TRUE(has_motion);
  const PlanResult plan = makePlanner("oracle")->plan(*b->problem, Budget(20.0), 1);
  ASSERT_TRUE(plan.success) << plan.message;
  EXPECT_EQ(plan.objects_moved, 1u);
  EXPECT_EQ(replayInSimulator(beside, plan, *b->problem), "");
}
