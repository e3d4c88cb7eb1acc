// RetrievalPipeline (Algorithm 1) on generated scenes, sensing through the view-motion policy
// (RoutedSensing: routes planned on the map) over the simulator and fusion cores
// (retrieval_sim_adapters). Only the test knows the true scene.
#include <algorithm>
#include <gtest/gtest.h>

#include <atomic>
#include <string>

#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_planner/collision_world.h"
#include "retrieval_planner/pipeline.h"
#include "retrieval_planner/routed_sensing.h"
#include "retrieval_sim_adapters/sim_robot.h"
#include "viewpoint_selection/viewpoint_selector.h"
#include "hand_scenes.h"

namespace {

using namespace retrieval_planner;
using retrieval_core::Scene;
using retrieval_core::SceneSize;
using retrieval_planner_test::robot;
using viewpoint_selection::ViewpointSelector;

// The planner's own grasps, as the bench (hand_scenes' grasps() are the hand-built scenes' narrower cone).
const GraspGenerator& grasps() {
  static const PrimitiveGraspGenerator generator;
  return generator;
}

// Scenes of the easy generator, found by running its bench and frozen in test/data: small scene 1
// is solved at the first attempt; on small scene 13 IAS + SAS's one OR-MCTS call fails and MAS's
// FAS views make a later one succeed (scene 7 until blockers' motions kept clear of the target
// itself rather than of its columns: then its first call succeeded). Each also seeds its run.
constexpr uint64_t kEasySeed = 1;
constexpr uint64_t kFasSeed = 13;

Scene frozen(uint64_t seed, SceneSize size) {
  return retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/easy_" + std::string(size == SceneSize::kSmall ? "small" : "large") +
                                       "_" + std::to_string(seed) + ".yaml");
}

struct SensedScene {
  explicit SensedScene(uint64_t seed, SceneSize size = SceneSize::kSmall) : SensedScene(frozen(seed, size), seed) {}
  SensedScene(const Scene& s, uint64_t seed) : SensedScene(s, params(seed)) {}
  SensedScene(const Scene& s, const viewpoint_selection::SelectorParams& selector_params)
      : scene(s),
        sim(scene, robot()),
        backend(robot(), sim.arm(), sim.perception(), RouteOptions{}, nullptr),
        selector(robot(), retrieval_core::CameraIntrinsics::wristCamera(), selector_params) {
    std::string error;
    EXPECT_TRUE(sim.perception().setTarget(scene.target()->name, &error)) << error;
  }
  static viewpoint_selection::SelectorParams params(uint64_t seed) {
    viewpoint_selection::SelectorParams p;
    p.seed = seed;
    return p;
  }
  PipelineResult go(const PipelineOptions& o, const CancelToken* cancel = nullptr, const ProgressCallback& cb = {}) {
    return RetrievalPipeline(robot(), grasps()).run(o, backend, selector, cancel, cb);
  }
  Scene scene;
  retrieval_sim_adapters::SimRobot sim;
  RoutedSensing backend;
  ViewpointSelector selector;
};

PipelineOptions options(SensingVariant variant, const std::string& planner = "or_mcts", uint64_t seed = 1) {
  PipelineOptions o;
  o.variant = variant;
  o.planner = planner;
  o.call_budget = 10.0;
  // The server's default: a run that takes 13 s alone hit a 60 s limit on cores loaded four times over.
  o.time_limit = 300.0;
  o.seed = seed;
  return o;
}

// The plan's moves, applied on the map it was planned on, leave V_target empty of other objects.
void expectClears(const PipelineResult& r) {
  const SearchProblem problem(robot(), r.map, r.reachability, grasps());
  SearchState s = problem.initial();
  for (const Move& m : r.plan.moves) s = problem.apply(s, m);
  EXPECT_TRUE(problem.inTarget(s).empty()) << problem.inTarget(s).size() << " objects left in V_target";
  EXPECT_EQ(r.plan.moves.size(), r.objects_moved);
  EXPECT_EQ(r.plan.steps.size(), r.plan.moves.size());
  EXPECT_FALSE(r.plan.target_reach.empty());
  EXPECT_FALSE(r.plan.target_retrieve.empty());
}

// The target's motion and every blocker's pick of the run's last f_orp meet none of the map's
// walls, unknown space and unexplained cells (the planner's precheck).
void expectMotionsClearOfUnknown(const PipelineResult& r) {
  CollisionWorld static_obstacles(robot(), r.map);
  static_obstacles.setAllEnabled(false);  // walls, unknown space and unexplained cells only
  EXPECT_TRUE(static_obstacles.pathValid(r.reachability.target.reach, &r.reachability.target.held));
  for (const auto& pick : r.reachability.picks) {
    ASSERT_TRUE(pick);
    EXPECT_TRUE(static_obstacles.pathValid(pick->reach, &pick->held));
  }
}

// The run's motions keep out of unknown space, while the paper's choice on the same map (the
// smallest swept volume, unknown space ignored) still crosses it: the plan's path is the way
// around, not a view having uncovered the way through.
void expectAPathAroundUnknownSpace(const PipelineResult& r) {
  expectMotionsClearOfUnknown(r);
  CollisionWorld static_obstacles(robot(), r.map);
  static_obstacles.setAllEnabled(false);
  const ReachabilityResult smallest = planReachability(robot(), r.map, grasps(), ReachabilityOptions{}, Budget(30.0));
  ASSERT_TRUE(smallest.ok) << smallest.message;
  EXPECT_FALSE(static_obstacles.pathValid(smallest.target.reach, &smallest.target.held));
}

TEST(Pipeline, MasSucceedsWithAPlanThatClearsTheTargetPath) {
  SensedScene run(kEasySeed);
  std::vector<PipelineProgress> seen;
  const PipelineResult r = run.go(options(SensingVariant::kMas, "or_mcts", kEasySeed), nullptr,
                                  [&](const PipelineProgress& p) { seen.push_back(p); });
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  EXPECT_EQ(r.reason, PipelineFailure::kNone);
  EXPECT_GE(r.ias_views, 1);
  EXPECT_EQ(r.totalViews(), static_cast<int>(r.views.size()));
  EXPECT_GE(r.attempts, 1);
  EXPECT_EQ(r.call_times.size(), static_cast<size_t>(r.attempts));
  EXPECT_GT(r.planning_time, 0.0);
  EXPECT_LE(r.planning_time, r.wall_time);
  EXPECT_GT(r.coverage, 0.0);
  expectClears(r);
  // Progress: starts in IAS, ends done, views never decrease, the last report has everything.
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen.front().stage, Stage::kIas);
  EXPECT_EQ(seen.back().stage, Stage::kDone);
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i].views, seen[i - 1].views);
  EXPECT_EQ(seen.back().views, r.totalViews());
  EXPECT_EQ(seen.back().attempts, r.attempts);
}

TEST(Pipeline, FasReplansAfterAFailedAttempt) {
  SensedScene with(kFasSeed);
  const PipelineResult r = with.go(options(SensingVariant::kMas, "or_mcts", kFasSeed));
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  EXPECT_GT(r.attempts, 1);
  EXPECT_GE(r.fas_views, 1);
  expectClears(r);
  // Without FAS the same scene fails after its one attempt.
  SensedScene without(kFasSeed);
  const PipelineResult n = without.go(options(SensingVariant::kIasSas, "or_mcts", kFasSeed));
  EXPECT_FALSE(n.success);
  EXPECT_EQ(n.reason, PipelineFailure::kPlanningFailed) << n.message;
  EXPECT_EQ(n.attempts, 1);
  EXPECT_EQ(n.fas_views, 0);
}

// Without SAS, V_target is still partly unknown after IAS: the first call fails its precheck and
// FAS, which looks first at clusters meeting V_target's unknown cells, provides what SAS would.
TEST(Pipeline, IasFasSensesTheTargetPathThroughFeedback) {
  SensedScene run(kEasySeed);
  const PipelineResult r = run.go(options(SensingVariant::kIasFas, "or_mcts", kEasySeed));
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  EXPECT_EQ(r.sas_views, 0);
  EXPECT_GE(r.fas_views, 1);
  EXPECT_GT(r.attempts, 1);
  expectClears(r);
}

// Small scene 21 (frozen): without SAS, part of V_target's unknown space lies where no FAS cluster holds it
// (above the objects' height); FAS senses those cells themselves, and the plan follows.
TEST(Pipeline, FasSensesTargetPathCellsNoClusterHolds) {
  SensedScene run(21);
  const PipelineResult r = run.go(options(SensingVariant::kIasFas, "or_mcts", 21));
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  EXPECT_EQ(r.sas_views, 0);
  EXPECT_GT(r.attempts, 1);
  expectClears(r);
}

TEST(Pipeline, DiasSensesMoreThanIasAndPlansOnce) {
  SensedScene ias(kEasySeed), dias(kEasySeed);
  const PipelineResult a = ias.go(options(SensingVariant::kIas, "or_mcts", kEasySeed));
  const PipelineResult d = dias.go(options(SensingVariant::kDias, "or_mcts", kEasySeed));
  EXPECT_EQ(d.attempts, 1) << d.message;
  EXPECT_EQ(d.sas_views + d.fas_views, 0);
  EXPECT_GT(d.ias_views, a.ias_views);
  EXPECT_GT(d.coverage, a.coverage);
  for (const TakenView& v : d.views) EXPECT_EQ(v.stage, Stage::kDias);
}

TEST(Pipeline, SameSeedSameRun) {
  SensedScene first(kEasySeed), second(kEasySeed);
  const PipelineResult a = first.go(options(SensingVariant::kMas, "or_mcts", kEasySeed));
  const PipelineResult b = second.go(options(SensingVariant::kMas, "or_mcts", kEasySeed));
  ASSERT_EQ(a.views.size(), b.views.size());
  for (size_t i = 0; i < a.views.size(); ++i) {
    EXPECT_EQ(a.views[i].stage, b.views[i].stage);
    EXPECT_TRUE(a.views[i].view.joints.isApprox(b.views[i].view.joints)) << "view " << i;
  }
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.attempts, b.attempts);
  ASSERT_EQ(a.plan.moves.size(), b.plan.moves.size());
  for (size_t i = 0; i < a.plan.moves.size(); ++i) {
    EXPECT_EQ(a.plan.moves[i].object, b.plan.moves[i].object);
    EXPECT_EQ(a.plan.moves[i].to, b.plan.moves[i].to);
  }
}

TEST(Pipeline, IasOnlyPlansOnceWithoutSasViews) {
  SensedScene run(kEasySeed);
  const PipelineResult r = run.go(options(SensingVariant::kIas, "or_mcts", kEasySeed));
  EXPECT_EQ(r.attempts, 1) << r.message;
  EXPECT_EQ(r.sas_views, 0);
  EXPECT_EQ(r.fas_views, 0);
  EXPECT_GE(r.ias_views, 1);
  if (!r.success) {
    EXPECT_EQ(r.reason, PipelineFailure::kPlanningFailed) << r.message;
  }
}

// The per-view figures against a brute-force count: a backend in between keeps the map before and
// after every capture, and each view's needed cells are checked cell by cell on the two.
class SnapshotBackend : public viewpoint_selection::SensingBackend {
 public:
  explicit SnapshotBackend(viewpoint_selection::SensingBackend& inner) : inner_(inner) {}
  bool moveAndCapture(const viewpoint_selection::Viewpoint& v, std::string* error) override {
    retrieval_core::WorldModel before = inner_.map();
    if (!inner_.moveAndCapture(v, error)) return false;
    snapshots.push_back({std::move(before), inner_.map()});
    return true;
  }
  const retrieval_core::WorldModel& map() const override { return inner_.map(); }
  retrieval_core::JointVector currentJoints() const override { return inner_.currentJoints(); }
  bool targetDetected() const override { return inner_.targetDetected(); }
  std::vector<std::pair<retrieval_core::WorldModel, retrieval_core::WorldModel>> snapshots;

 private:
  viewpoint_selection::SensingBackend& inner_;
};

TEST(Pipeline, GainPerViewMatchesABruteForceCount) {
  SensedScene run(kFasSeed);
  SnapshotBackend snap(run.backend);
  const PipelineResult r =
      RetrievalPipeline(robot(), grasps()).run(options(SensingVariant::kMas, "or_mcts", kFasSeed), snap, run.selector);
  ASSERT_EQ(r.views.size(), snap.snapshots.size());
  int sas_with_gain = 0, fas = 0;
  for (size_t i = 0; i < r.views.size(); ++i) {
    const TakenView& v = r.views[i];
    const auto& [before, after] = snap.snapshots[i];
    int uncovered = 0;
    for (uint32_t c = 0; c < before.grid().size(); ++c) {
      if (!v.needed.contains(c)) continue;
      EXPECT_EQ(before.state(c), retrieval_core::CellState::kUnobserved) << "view " << i << " cell " << c;
      uncovered += after.state(c) != retrieval_core::CellState::kUnobserved;
    }
    EXPECT_EQ(v.needed_uncovered, uncovered) << "view " << i << " (" << stageName(v.stage) << ")";
    EXPECT_TRUE(v.stage != Stage::kIas || v.needed.empty()) << "view " << i << ": IAS comes before any f_orp";
    sas_with_gain += v.stage == Stage::kSas && uncovered > 0;
    fas += v.stage == Stage::kFas;
  }
  EXPECT_GE(sas_with_gain, 1);  // the counts compared include real gains, not only zeros
  EXPECT_GE(fas, 1);
}

// A target behind a can, between two tall boxes that leave the arm no way round the can's shadow:
// the first f_orp's unknown cells are V_target's (the shadow) and the can's pick volume, and the one
// view chosen for both at once leaves none needed. (Without the boxes SAS takes no view: the target
// has a path round the shadow that moves nothing.)
TEST(Pipeline, OneSasViewSeesVTargetAndTheBlockersPickVolumeTogether) {
  using namespace retrieval_planner_test;
  Scene s = emptyCabinet(0.5, 0.8, 0.4);
  s.objects = {cylinder("target", 0.30, 0.0, 0.034, 0.10, true), cylinder("blocker", 0.14, 0.0, 0.034, 0.10),
               box("left", 0.30, 0.13, 0.06, 0.06, 0.2), box("right", 0.30, -0.13, 0.06, 0.06, 0.2)};
  SensedScene run(s, 1);
  const PipelineResult r = run.go(options(SensingVariant::kMas, "or_mcts", 1));
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  ASSERT_EQ(r.reachability.blocking.size(), 1u);
  ASSERT_TRUE(r.reachability.picks[0]);
  EXPECT_EQ(r.sas_views, 1);
  EXPECT_EQ(r.fas_views, 0);
  EXPECT_EQ(r.needed_unknown_at_plan, 0);
  for (const TakenView& v : r.views) {
    if (v.stage != Stage::kSas) continue;
    EXPECT_TRUE(v.needed.intersects(r.reachability.target.swept)) << "the view was chosen for V_target";
    EXPECT_TRUE(v.needed.intersects(r.reachability.picks[0]->swept)) << "and for the can's pick volume";
    EXPECT_GT(v.needed_uncovered, 0);  // the few it leaves are pockets too small to hide an object
  }
}

// Generated paper-style scene 17: SAS stops while cells of the pick volume are still unknown,
// because neither the target's motion nor the blocker's pick meets them (they lie in the volume's
// one-cell margin or beside the path): the planner, which tests only those motions, plans.
TEST(Pipeline, SasStopsWhenNoCheckedMotionMeetsUnknownSpace) {
  const Scene s = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_small_17.yaml");
  // Views chosen without refinement round the best candidates: the refined ones see every needed
  // cell of this scene, and the stop this test is about never comes.
  viewpoint_selection::SelectorParams unrefined = SensedScene::params(17);
  unrefined.refine_best = 0;
  SensedScene run(s, unrefined);
  const PipelineResult r = run.go(options(SensingVariant::kMas, "or_mcts", 17));
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  EXPECT_GE(r.sas_views, 1);
  EXPECT_GT(r.needed_unknown_at_plan, 0) << "SAS went on until every needed cell was seen";
  expectMotionsClearOfUnknown(r);
}

// The scene sensed densely first (DIAS), so that what is unknown is the shadow of a tall box at the
// back, far from the target at the opening: MAS then takes no view at all (IAS: the target is
// seen; SAS: no cell of V_target is unknown) and plans.
TEST(Pipeline, SasTakesNoViewWhenTheUnknownLiesOnlyBehindAnObjectOutOfEveryPath) {
  using namespace retrieval_planner_test;
  Scene s = emptyCabinet(0.5, 0.8, 0.4);
  const double box_front = 0.40 - 0.03;
  s.objects = {cylinder("target", 0.10, 0.0, 0.034, 0.10, true), box("tall", 0.40, 0.25, 0.06, 0.16, 0.25)};
  SensedScene run(s, 1);
  run.go(options(SensingVariant::kDias, "or_mcts", 1));
  const PipelineResult r = run.go(options(SensingVariant::kMas, "or_mcts", 1));
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  EXPECT_EQ(r.sas_views, 0);
  EXPECT_EQ(r.totalViews(), 0);
  const std::vector<uint8_t> unknown = r.map.unknownSpaceMask();
  size_t cells = 0, behind = 0;
  for (uint32_t c = 0; c < unknown.size(); ++c) {
    if (!unknown[c]) continue;
    ++cells;
    behind += r.map.grid().centre(c).x() > box_front;
  }
  EXPECT_GT(cells, 500u) << "the box's shadow is still unknown";
  EXPECT_GT(behind, 0.9 * cells) << behind << " of " << cells << " unknown cells behind the box's front face";
}

// Generated paper-style scene 69: the target's smallest swept volume passes a gap beside a mustard
// bottle that no view uncovers while the bottle stands (with SAS chasing it, the run ended
// scene_exhausted after 6 views). After its first view SAS finds the target a path, and the
// blockers' picks, that keep out of unknown space, and the planner plans on that.
TEST(Pipeline, SasTakesAPathAroundUnknownCellsNoViewUncovers) {
  const Scene s = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_small_69.yaml");
  SensedScene run(s, 69);
  const PipelineResult r = run.go(options(SensingVariant::kMas, "or_mcts", 69));
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  EXPECT_EQ(r.sas_views, 1);
  expectAPathAroundUnknownSpace(r);
}

// Generated paper-style scene 30 with IAS alone: after its view the target's smallest swept volume
// crosses unknown space, so the planner's precheck would refuse it; f_orp's path around unknown
// space is taken instead, and the one planner call plans (it failed with the smallest one).
TEST(Pipeline, IasPlansOnAPathAroundUnknownSpaceWhenTheSmallestCrossesIt) {
  const Scene s = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_large_30.yaml");
  SensedScene run(s, 30);
  const PipelineResult r = run.go(options(SensingVariant::kIas, "or_mcts", 30));
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  EXPECT_EQ(r.attempts, 1);
  EXPECT_EQ(r.totalViews(), r.ias_views);
  expectAPathAroundUnknownSpace(r);
}

// Generated paper-style scene 63: after IAS most of V_target is unknown. FAS, which senses the cells
// a checked motion meets (not the whole clusters holding them), needs no more views than SAS does
// for them (aimed at the clusters it took 9, SAS 3), and each of its views uncovers some of them.
TEST(Pipeline, IasFasSensesTheCellsTheMotionsMeetInAsFewViewsAsMas) {
  const Scene s = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_small_63.yaml");
  SensedScene mas_run(s, 63), fas_run(s, 63);
  const PipelineResult mas = mas_run.go(options(SensingVariant::kMas, "or_mcts", 63));
  const PipelineResult fas = fas_run.go(options(SensingVariant::kIasFas, "or_mcts", 63));
  ASSERT_TRUE(mas.success) << pipelineFailureName(mas.reason) << ": " << mas.message;
  ASSERT_TRUE(fas.success) << pipelineFailureName(fas.reason) << ": " << fas.message;
  EXPECT_GE(fas.fas_views, 1);
  EXPECT_LE(fas.totalViews(), mas.totalViews());
  for (const TakenView& v : fas.views) {
    if (v.stage != Stage::kFas) continue;
    EXPECT_FALSE(v.needed.empty());
    EXPECT_GT(v.needed_uncovered, 0) << "a FAS view saw none of the cells the plan needed";
  }
}

// Generated paper-style scene 79 with IAS + FAS: after IAS the unknown cells of V_target lie in
// several clusters. FAS's first view is chosen for all those cells together and sees most of them
// (aimed at the best-ranked cluster alone it saw 5 %: 173 of 3,758).
TEST(Pipeline, FasFirstLooksAtAllTheNeededCellsWithOneView) {
  const Scene s = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_small_79.yaml");
  SensedScene run(s, 79);
  int needed_clusters = 0;
  ProgressCallback watch = [&](const PipelineProgress& p) {
    if (p.stage != Stage::kFas || needed_clusters > 0 || p.run->fas_clusters.empty()) return;
    const retrieval_core::VoxelSet needed = p.run->reachability.target.unobserved;
    for (const UnobservedCluster& c : p.run->fas_clusters) needed_clusters += c.cells.intersects(needed);
  };
  const PipelineResult r = run.go(options(SensingVariant::kIasFas, "or_mcts", 79), nullptr, watch);
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  EXPECT_GE(needed_clusters, 2) << "V_target's unknown cells in one cluster: nothing to see together";
  const auto first = std::find_if(r.views.begin(), r.views.end(), [](const TakenView& v) { return v.stage == Stage::kFas; });
  ASSERT_NE(first, r.views.end());
  ASSERT_FALSE(first->needed.empty());
  EXPECT_GT(first->needed_uncovered, static_cast<int>(first->needed.size()) / 2)
      << first->needed_uncovered << " of " << first->needed.size() << " needed cells";
}

// Generated paper-style scene 7 with IAS + FAS: the target's path crosses cells behind a blocker
// that no view uncovers while it stands. Once FAS can uncover none of them, views of the other
// clusters cannot make the next attempt succeed, so the pipeline plans with those cells assumed free
// at once and returns the leading relocations. Without partial plans the same run senses the other
// clusters until nothing is left; with them it takes fewer views that see none of the cells the
// plan needs (sensing the other clusters first, it took as many: the relocations came only after).
TEST(Pipeline, WhenNoViewSeesTheNeededCellsTheBlockersMoveBeforeOtherClustersAreSensed) {
  const Scene s = retrieval_core::loadSceneFile(RETRIEVAL_TEST_DATA "/paper_small_7.yaml");
  auto viewsSeeingNoNeededCell = [](const PipelineResult& r) {
    int n = 0;
    for (const TakenView& v : r.views) n += v.stage == Stage::kFas && !v.needed.empty() && v.needed_uncovered == 0;
    return n;
  };
  PipelineOptions o = options(SensingVariant::kIasFas, "or_mcts", 7);
  SensedScene exhaust(s, 7);
  const PipelineResult all = exhaust.go(o);
  ASSERT_EQ(all.reason, PipelineFailure::kSceneExhausted) << all.message;
  o.partial_plans = true;
  SensedScene run(s, 7);
  const PipelineResult r = run.go(o);
  ASSERT_TRUE(r.success) << pipelineFailureName(r.reason) << ": " << r.message;
  EXPECT_TRUE(r.partial) << r.message;
  EXPECT_GE(r.plan.steps.size(), 1u);
  EXPECT_LT(viewsSeeingNoNeededCell(r), viewsSeeingNoNeededCell(all));
  EXPECT_LT(r.fas_views, all.fas_views);
}

TEST(Pipeline, ZeroTimeLimitAndCancelStopCleanly) {
  PipelineOptions o = options(SensingVariant::kMas);
  o.time_limit = 0.0;
  SensedScene a(kEasySeed);
  const PipelineResult r = a.go(o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, PipelineFailure::kTimeLimit) << r.message;
  EXPECT_EQ(r.totalViews(), 0);
  EXPECT_EQ(r.attempts, 0);

  // A limit far below what the FAS scene needs: the run stops at it (every planner call and f_orp
  // budget is cut to what is left), whatever stage it was in.
  o.time_limit = 1.0;
  SensedScene f(kFasSeed);
  const PipelineResult l = f.go(o);
  EXPECT_FALSE(l.success);
  EXPECT_EQ(l.reason, PipelineFailure::kTimeLimit) << l.message;
  EXPECT_LT(l.wall_time, 6.0 * timeScale());  // the limit stretches with RETRIEVAL_TIME_SCALE (sanitize.sh)

  // Cancelled at the first capture: no further capture, no planner call.
  SensedScene b(kEasySeed);
  CancelToken token;
  const PipelineResult c = b.go(options(SensingVariant::kMas), &token, [&](const PipelineProgress& p) {
    if (p.views >= 1) token.cancel();
  });
  EXPECT_FALSE(c.success);
  EXPECT_EQ(c.reason, PipelineFailure::kCancelled) << c.message;
  EXPECT_EQ(c.totalViews(), 1);
  EXPECT_EQ(c.attempts, 0);
}

TEST(Pipeline, BadOptionsAreRefusedWithAReason) {
  SensedScene run(kEasySeed);
  PipelineOptions o = options(SensingVariant::kMas, "no_such_planner");
  PipelineResult r = run.go(o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, PipelineFailure::kInvalidInput);
  EXPECT_NE(r.message.find("no_such_planner"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("or_mcts"), std::string::npos) << r.message;
  EXPECT_EQ(r.totalViews(), 0);
  o = options(SensingVariant::kMas);
  o.call_budget = -1.0;
  EXPECT_EQ(run.go(o).reason, PipelineFailure::kInvalidInput);
  o = options(static_cast<SensingVariant>(42));
  EXPECT_EQ(run.go(o).reason, PipelineFailure::kInvalidInput);

  SensingVariant v = SensingVariant::kIas;
  EXPECT_FALSE(parseVariant("mas+fas", &v));
  EXPECT_EQ(v, SensingVariant::kIas);
  for (const std::string& name : variantNames()) {
    ASSERT_TRUE(parseVariant(name, &v)) << name;
    EXPECT_EQ(name, variantName(v));
  }
  EXPECT_EQ(variantNames().size(), 5u);
  EXPECT_TRUE(usesSas(SensingVariant::kMas) && usesFas(SensingVariant::kMas));
  EXPECT_TRUE(!usesSas(SensingVariant::kIasFas) && usesFas(SensingVariant::kIasFas));
  EXPECT_TRUE(usesSas(SensingVariant::kIasSas) && !usesFas(SensingVariant::kIasSas));
  EXPECT_TRUE(!usesSas(SensingVariant::kDias) && !usesFas(SensingVariant::kDias));
}

}  // namespace
