// The paper's inside-V_target rule: a scene only solvable by first parking a blocker inside
// V_target. OR-MCTS must solve it; SS-MCTS (the same search without the rule) must not.
#include <gtest/gtest.h>

#include "hand_scenes.h"
#include "retrieval_planner/baselines.h"

using namespace retrieval_planner_test;

namespace {

// The layout needs each object's approach fixed: the target from the right (yaw +20 deg: the arm
// comes in from -y), B from the left (-20 deg), A at any yaw. (With free yaws the choice between
// mirror-image grasps of nearly equal swept volume decides which corridor A stands in.)
class FixedYawGrasps : public GraspGenerator {
 public:
  std::vector<retrieval_core::GraspCandidate> grasps(const retrieval_core::SceneObject& o) const override {
    retrieval_core::GraspSetParams p;
    p.yaw_step = 20.0 * M_PI / 180.0;
    p.max_yaw = 40.0 * M_PI / 180.0;
    p.pitches = {0.0};
    p.top = false;
    p.height_fractions = {0.5};
    std::vector<retrieval_core::GraspCandidate> out;
    const double yaw = o.name == "target" ? 20.0 : o.name == "b" ? -20.0 : 1e9;
    for (const auto& g : retrieval_core::sampleGrasps(o, p))
      if (yaw > 1e8 || std::abs(g.approach_yaw - yaw * M_PI / 180.0) < 1e-9) out.push_back(g);
    return out;
  }
};

}  // namespace

// B (object 1) stands in V_target; its pick is blocked by A (object 2), which stands in B's pick
// corridor but outside V_target. The only free space is V_target and the pick corridors (grown a
// little; known clutter everywhere else), so at the root A is the only candidate and every place
// for it outside V_target meets B's pick: SS-MCTS cannot grow its root. OR-MCTS parks A inside
// V_target off B's corridor, takes B out, then takes A out of V_target again.
TEST(InsideTarget, OnlyPlacingInsideVTargetSolvesIt) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.38, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("b", 0.20, 0.0));
  s.objects.push_back(cylinder("a", 0.04, 0.16, 0.03, 0.12));
  const FixedYawGrasps grasps;
  auto full = makeBundle(WorldModel::fromScene(s, 0.01), grasps);
  ASSERT_EQ(full->reach.blocking, std::vector<int>{1});
  ASSERT_TRUE(full->reach.picks[0].has_value());
  ASSERT_EQ(full->problem->candidates(full->problem->initial()), std::vector<int>{2}) << "A blocks B's pick";
  const GraspMotion* pick_a = full->problem->pickMotion(2, ObjectSlot{});
  ASSERT_NE(pick_a, nullptr);
  std::vector<uint8_t> keep = grownMask(full->map, {&pick_a->swept}, 1);
  const std::vector<uint8_t> around_b = grownMask(full->map, {&full->reach.picks[0]->swept}, 6);
  const std::vector<uint8_t> around_t = grownMask(full->map, {&full->reach.target.swept}, 3);
  for (size_t i = 0; i < keep.size(); ++i) keep[i] |= around_b[i] | around_t[i];
  auto b = makeBundle(restrictFree(full->map, keep, CellState::kOccupied), grasps);
  const SearchProblem& P = *b->problem;
  ASSERT_TRUE(b->reach.ok) << b->reach.message;
  ASSERT_EQ(b->reach.blocking, std::vector<int>{1});
  std::vector<int> keep_clear;
  ASSERT_EQ(P.candidates(P.initial(), &keep_clear), std::vector<int>{2});
  // Why SS-MCTS is stuck: its only candidate has no place outside V_target off B's pick.
  ASSERT_TRUE(P.closestPlacements(P.initial(), 2, 1, SearchProblem::Region::kOutsideTarget, keep_clear, Budget()).empty());

  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const PlanResult ss = makePlanner("ss_mcts")->plan(P, Budget(10.0), seed);
    EXPECT_FALSE(ss.success) << "seed " << seed;
    EXPECT_TRUE(ss.reason == FailureReason::kNoFreeSpace || ss.reason == FailureReason::kTimeOut)
        << "seed " << seed << ": " << failureName(ss.reason);

    const PlanResult r = makePlanner("or_mcts")->plan(P, Budget(10.0), seed);
    ASSERT_TRUE(r.success) << "seed " << seed << ": " << r.message;
    bool parked_inside = false;
    SearchState state = P.initial();
    for (const Move& m : r.moves) {
      parked_inside = parked_inside || P.footprintInTarget(m.object, m.to);
      state = P.apply(state, m);
    }
    EXPECT_TRUE(parked_inside) << "seed " << seed << ": no step places an object inside V_target";
    EXPECT_TRUE(P.terminal(state)) << "seed " << seed << ": V_target not empty at the end";
    EXPECT_EQ(replayInSimulator(s, r, P), "") << "seed " << seed;
  }
}
