// Known answers of OR-MCTS and the baselines on hand-built scenes (and one generated one), replayed
// in the simulator.
#include <gtest/gtest.h>

#include "hand_scenes.h"
#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_planner/baselines.h"
#include "retrieval_planner/fas.h"

using namespace retrieval_planner_test;

namespace {

PlanResult run(const std::string& planner, const Bundle& b, double budget = 10.0, uint64_t seed = 1) {
  auto p = makePlanner(planner);
  return p->plan(*b.problem, Budget(budget), seed);
}

// A frozen scene of test/data on its true map, with the pipeline's grasp set (as it was found with).
std::unique_ptr<Bundle> frozenBundle(const Scene& s, const SearchOptions& options = {}) {
  static const PrimitiveGraspGenerator planner_grasps;
  return makeBundle(WorldModel::fromScene(s, 0.01), planner_grasps, options);
}

// obj's first pick from its original pose sweeps cells in the columns of `other` where it stands
// in the initial state.
bool firstPickSweeps(const SearchProblem& p, int obj, int other) {
  const GraspMotion* m = p.pickMotion(obj, ObjectSlot{});
  const SearchState start = p.initial();
  return m != nullptr &&
         ColumnMap(m->swept, p.map().grid()).blocks(p.footprint(other, start[other], false), p.heightCells(other, false));
}

// ... and is in its way, as the search tests it: it also comes within the blocking clearance of it.
bool firstPickInTheWay(const SearchProblem& p, int obj, int other) {
  const GraspMotion* m = p.pickMotion(obj, ObjectSlot{});
  const MotionPlannerOptions o;
  return firstPickSweeps(p, obj, other) &&
         !p.motionPlanner().world().pathClearOf(m->reach, &m->held, p.model(other), o.blocking_clearance, o.blocking_step);
}

}  // namespace

TEST(Planners, FreeTargetGivesAnEmptyPlan) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.30, 0.10, 0.034, 0.12, true));
  s.objects.push_back(cylinder("far", 0.30, -0.30));
  auto b = makeBundle(s);
  for (const auto& name : plannerNames()) {
    const PlanResult r = run(name, *b);
    EXPECT_TRUE(r.success) << name << ": " << r.message;
    EXPECT_EQ(r.objects_moved, 0u) << name;
    EXPECT_EQ(r.distance, 0.0) << name;
    EXPECT_EQ(replayInSimulator(s, r, *b->problem), "") << name;
  }
}

TEST(Planners, OneBlockerMovesOnceToTheNearestFeasiblePlace) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.38, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("a", 0.15, 0.0));
  auto b = makeBundle(s);
  std::vector<int> keep;
  const auto& P = *b->problem;
  P.candidates(P.initial(), &keep);
  const auto nearest = P.closestPlacements(P.initial(), 1, 1, SearchProblem::Region::kOutsideTarget, keep, Budget());
  ASSERT_EQ(nearest.size(), 1u);
  for (const auto& name : plannerNames()) {
    const PlanResult r = run(name, *b);
    ASSERT_TRUE(r.success) << name << ": " << r.message;
    ASSERT_EQ(r.objects_moved, 1u) << name;
    EXPECT_EQ(r.moves[0].object, 1) << name;
    if (name == "or_mcts" || name == "ss_mcts" || name == "oracle") {
      EXPECT_NEAR(r.distance, P.move(P.initial(), 1, nearest[0]).distance, 1e-9) << name;
    }
    EXPECT_EQ(replayInSimulator(s, r, P), "") << name;
  }
}

// A stands in the pick corridor of B but outside V_target; B blocks the target.
TEST(Planners, ChainMovesTheBlockersBlockerFirst) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.37, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("b", 0.23, 0.0));
  auto base = makeBundle(s);
  ASSERT_EQ(base->reach.blocking, std::vector<int>{1});
  ASSERT_TRUE(base->reach.picks[0].has_value());
  const VoxelSet& vb = base->reach.picks[0]->swept;
  const VoxelSet& vt = base->reach.target.swept;
  // The first spot (front to back) where a can meets V^B but not V_target, touches nothing, and
  // can itself be picked freely.
  std::unique_ptr<Bundle> b;
  int tries = 0;
  for (double x = 0.06; x < 0.2 && !b && tries < 25; x += 0.02)
    for (double y = -0.3; y <= 0.3 && !b && tries < 25; y += 0.02) {
      SceneObject a = cylinder("a", x, y, 0.03, 0.12);
      const VoxelSet ac = base->map.objectCells(a);
      if (!ac.intersects(vb) || ac.intersects(vt)) continue;
      if (footprintsOverlap(a, s.objects[0], 0.01) || footprintsOverlap(a, s.objects[1], 0.01)) continue;
      Scene with = s;
      with.objects.push_back(a);
      ++tries;
      auto candidate = makeBundle(with);
      if (candidate->reach.blocking == std::vector<int>{1} &&
          candidate->problem->candidates(candidate->problem->initial()) == std::vector<int>{2}) {
        s = with;
        b = std::move(candidate);
      }
    }
  ASSERT_TRUE(b) << "no spot for A found";
  for (const std::string name : {"or_mcts", "ss_mcts", "tsad", "wtl", "oracle"}) {
    const PlanResult r = run(name, *b);
    ASSERT_TRUE(r.success) << name << ": " << r.message;
    ASSERT_GE(r.moves.size(), 2u) << name;
    EXPECT_EQ(r.moves.front().object, 2) << name << ": A first";
    EXPECT_EQ(replayInSimulator(s, r, *b->problem), "") << name;
  }
}

// The only free space is the swept volumes (known clutter elsewhere), plus two unobserved pockets:
// a small one no object fits in and a large one by the opening. The search fails for lack of free
// space and FAS ranks the large pocket first.
TEST(Planners, NoFreeSpaceFailsAndFasPointsAtTheRoom) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.38, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("a", 0.15, 0.0));
  auto full = makeBundle(s);
  ASSERT_TRUE(full->reach.ok && full->reach.picks[0].has_value());
  auto keep = grownMask(full->map, {&full->reach.target.swept, &full->reach.picks[0]->swept}, 1);
  WorldModel map = restrictFree(full->map, keep, CellState::kOccupied);
  const auto& g = map.grid();
  auto pocket = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    for (uint32_t c = 0; c < g.size(); ++c) {
      const Eigen::Vector3d p = g.centre(c);
      if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all() && !keep[c]) map.setState(c, CellState::kUnobserved);
    }
  };
  // The large pocket where A, carried with its grasp, can be inserted straight from the opening
  // (the side opposite to where its approach points).
  const double side = full->reach.picks[0]->grasp_in_cabinet.linear()(1, 2) >= 0.0 ? -1.0 : 1.0;
  pocket({0.30, -side * 0.35 - 0.03, 0.0}, {0.36, -side * 0.35 + 0.03, 0.06});  // small, deep
  pocket({0.0, std::min(side * 0.12, side * 0.36), 0.0}, {0.22, std::max(side * 0.12, side * 0.36), 0.40});  // large, by the opening
  auto b = makeBundle(map);
  for (const std::string name : {"or_mcts", "ss_mcts", "tsad", "wtl"}) {
    const PlanResult r = run(name, *b, 5.0);
    EXPECT_FALSE(r.success) << name;
    EXPECT_EQ(r.reason, FailureReason::kNoFreeSpace) << name << ": " << failureName(r.reason) << " " << r.message;
  }
  OrMcts mcts;
  const PlanResult r = mcts.plan(*b->problem, Budget(5.0), 1);
  ASSERT_FALSE(r.success);
  ASSERT_FALSE(mcts.tree().empty());
  const int node = mcts.mostPromising();
  ASSERT_GE(node, 0);
  const auto clusters = rankClusters(robot(), *b->problem, mcts.tree()[node].state, grasps(), FasOptions{}, Budget(20.0));
  ASSERT_GE(clusters.size(), 2u);
  EXPECT_GT(clusters[0].score, 0.0);
  EXPECT_GT(side * clusters[0].centroid.y(), 0.1) << "the large pocket by the opening comes first";
  EXPECT_EQ(clusters.back().score, 0.0);
  // With that pocket observed free the search succeeds.
  WorldModel opened = map;
  for (uint32_t c : clusters[0].cells.cells()) opened.setState(c, CellState::kFree);
  auto after = makeBundle(opened);
  const PlanResult solved = run("or_mcts", *after);
  EXPECT_TRUE(solved.success) << solved.message;
}

// Small scene 29 of the paper style (frozen in test/data): every place the closest placements per
// object lead to is a dead end, so without progressive widening the tree dies (no free space); with
// it, farther places outside V_target are offered and the plan exists (and replays). (Of 120
// generated scenes, 25 died without widening and this one was rescued by it: place motions, whose
// swept volumes must miss every other object, are feasible at few free slots.)
TEST(Planners, WideningOffersFartherPlacesWhenTheClosestLeadNowhere) {
  const Scene s = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_small_29.yaml");
  // Objects set down as they stood, as the scene was found: with turned places its closest places
  // already lead on (and of the generated scenes searched then, seeds 1-28 of both styles and
  // sizes, 10 died without widening and widening rescued none).
  SearchOptions as_they_stood;
  as_they_stood.turned_places = false;
  auto b = frozenBundle(s, as_they_stood);
  ASSERT_TRUE(b->reach.ok) << b->reach.message;
  MctsOptions narrow;
  narrow.max_widenings = 0;
  OrMcts without(narrow);
  const PlanResult r0 = without.plan(*b->problem, Budget(20.0), 1);
  EXPECT_FALSE(r0.success);
  EXPECT_EQ(r0.reason, FailureReason::kNoFreeSpace) << r0.message;
  OrMcts with;
  const PlanResult r1 = with.plan(*b->problem, Budget(20.0), 1);
  ASSERT_TRUE(r1.success) << r1.message;
  EXPECT_GE(r1.objects_moved, 1u);
  EXPECT_EQ(replayInSimulator(s, r1, *b->problem), "");
}

// Large scene 94 of the paper style (frozen in test/data): two objects of V_target whose first picks
// are each in the other's way, so neither could be moved first and the search would die (no free
// space). An alternative pick of one (another approach) leaves the other standing: it is a
// candidate, the plan exists, its first move picks by that alternative, and the plan replays in the
// simulator. (Large scene 8, this test's scene before blocking was checked exactly, holds no such
// pair any more: one of its two picks is clear of the other.)
TEST(Planners, BlockersWhoseFirstPicksSweepEachOtherAreNoDeadEnd) {
  const Scene s = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_large_94.yaml");
  auto b = frozenBundle(s);
  ASSERT_TRUE(b->reach.ok) << b->reach.message;
  const SearchProblem& p = *b->problem;
  const SearchState start = p.initial();
  const std::vector<int> in_target = p.inTarget(start);
  int cycles = 0;
  for (int a : in_target)
    for (int c : in_target) cycles += a < c && firstPickInTheWay(p, a, c) && firstPickInTheWay(p, c, a);
  ASSERT_EQ(cycles, 1) << "the scene no longer holds the premise";
  EXPECT_FALSE(p.candidates(start).empty());
  const PlanResult r = run("or_mcts", *b, 20.0);
  ASSERT_TRUE(r.success) << r.message;
  ASSERT_FALSE(r.moves.empty());
  EXPECT_GE(r.moves.front().from.grasp, 0) << "the first move should pick by an alternative";
  EXPECT_EQ(replayInSimulator(s, r, p), "");
}

// Large scene 2 of the paper style (frozen in test/data): the pudding box in V_target stands just
// behind the banana, the target; every pick of it reaches over the banana, so its swept cells meet
// the banana's columns. The target never moves before the retrieval: the picks are planned clear of
// it (grown by target_clearance) and it blocks none of them, so the box is moved (it was
// blocked_by_unpickable while the target blocked through its columns) and the plan replays in the
// simulator, which checks the hand against the real banana.
TEST(Planners, BlockerWhosePicksReachOverTheTargetIsMoved) {
  const Scene s = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_large_2.yaml");
  auto b = frozenBundle(s);
  ASSERT_TRUE(b->reach.ok) << b->reach.message;
  const SearchProblem& p = *b->problem;
  const SearchState start = p.initial();
  int box = -1;
  for (size_t i = 0; i < s.objects.size(); ++i)
    if (s.objects[i].name == "pudding_box_2") box = static_cast<int>(i);
  ASSERT_GE(box, 0);
  const std::vector<int> in_target = p.inTarget(start);
  ASSERT_NE(std::find(in_target.begin(), in_target.end(), box), in_target.end()) << "the scene no longer holds the premise";
  const int target = p.target();
  ASSERT_TRUE(firstPickSweeps(p, box, target))
      << "the pick no longer reaches over the target: the scene no longer holds the premise";
  bool has_motion = false;
  const std::vector<int> blockers = p.pickBlockers(start, box, &has_motion);
  EXPECT_TRUE(has_motion);
  EXPECT_EQ(std::find(blockers.begin(), blockers.end(), target), blockers.end());
  const PlanResult r = run("or_mcts", *b, 20.0);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_TRUE(std::any_of(r.moves.begin(), r.moves.end(), [&](const Move& m) { return m.object == box; }));
  EXPECT_EQ(replayInSimulator(s, r, p), "");
}

// Small scene 17 of the paper style (frozen in test/data): the cracker box in V_target is picked by
// a grasp angled to the opening. Set down as it stood, no slot has a free place motion for that
// grasp, so the search died (no free space); turned about the vertical so that the grasp approaches
// straight in, it has places, and the plan replays in the simulator.
TEST(Planners, AnObjectTurnedSoItsGraspApproachesStraightInFindsAPlace) {
  const Scene s = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_small_17.yaml");
  auto b = frozenBundle(s);
  ASSERT_TRUE(b->reach.ok) << b->reach.message;
  const SearchProblem& p = *b->problem;
  const SearchState start = p.initial();
  ASSERT_EQ(p.inTarget(start).size(), 1u);
  const int box = p.inTarget(start).front();
  ASSERT_EQ(p.model(box).cls, "cracker_box");
  std::vector<int> keep_clear;
  p.candidates(start, &keep_clear);
  const int grasp = p.pickGrasp(start, box);
  int as_it_stood = 0, turned = 0;
  for (int slot = 0; slot < p.numSlots(); ++slot) {
    if (!p.placementFeasible(start, box, slot, SearchProblem::Region::kOutsideTarget, keep_clear)) continue;
    const bool same_yaw = p.pose(box, ObjectSlot{slot, grasp}).yaw == p.model(box).pose.yaw;
    ++(same_yaw ? as_it_stood : turned);
  }
  EXPECT_EQ(as_it_stood, 0);
  EXPECT_GT(turned, 0);
  const PlanResult r = run("or_mcts", *b, 20.0);
  ASSERT_TRUE(r.success) << r.message;
  ASSERT_FALSE(r.moves.empty());
  EXPECT_NE(p.pose(box, r.moves.front().to).yaw, p.model(box).pose.yaw);
  EXPECT_EQ(replayInSimulator(s, r, p), "");
}
