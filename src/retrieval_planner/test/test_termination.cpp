// Termination (OMPL 2denvs style: every planner, many seeded scenes): a 0.1 s budget returns by
// 0.2 s whatever the scene, and a cancel stops a search within 50 ms (both times RETRIEVAL_TIME_SCALE,
// as every budget, in the instrumented builds of sanitize.sh).
#include <gtest/gtest.h>

#include <thread>

#include "hand_scenes.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_planner/baselines.h"

using namespace retrieval_planner_test;

TEST(Termination, TenthOfASecondBudgetReturnsByTwoTenths) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const Scene s = generateScene(seed, seed % 2 ? SceneSize::kSmall : SceneSize::kLarge, SceneStyle::kEasy);
    auto b = makeBundle(s);
    for (const auto& name : plannerNames()) {
      auto p = makePlanner(name);
      const Clock::time_point t0 = Clock::now();
      const PlanResult r = p->plan(*b->problem, Budget(0.1), seed);
      const double took = std::chrono::duration<double>(Clock::now() - t0).count();
      EXPECT_LT(took, 0.2 * timeScale()) << name << " seed " << seed;  // budgets stretch with RETRIEVAL_TIME_SCALE
      EXPECT_LE(r.planning_time, took + 1e-6);
      if (!r.success) {
        EXPECT_NE(r.reason, FailureReason::kNone) << name;
      }
    }
  }
}

namespace {

// Cancels `token` after `delay`, returns the latency from the cancel to the end of `work`.
template <class Work>
double cancelLatency(CancelToken& token, double delay, Work work) {
  Clock::time_point cancelled_at = Clock::time_point::max();
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    cancelled_at = Clock::now();
    token.cancel();
  });
  work();
  const Clock::time_point done = Clock::now();
  canceller.join();
  return done < cancelled_at ? 0.0 : std::chrono::duration<double>(done - cancelled_at).count();
}

}  // namespace

TEST(Termination, CancelStopsTheOracleWithin50ms) {
  const Scene s = generateScene(7, SceneSize::kLarge, SceneStyle::kEasy);
  auto b = makeBundle(s);
  // A deep exhaustive search with no node cap: about 0.25 s on this scene uncancelled (Release, 2
  // shared cores), so a cancel after 20 ms finds it running.
  Oracle::Options opt;
  opt.node_cap = 100000000;
  opt.extra_depth = 6;
  opt.places_per_object = 8;
  Oracle oracle(opt);
  CancelToken token;
  PlanResult r;
  const double latency = cancelLatency(token, 0.02, [&] { r = oracle.plan(*b->problem, Budget(60.0, &token), 1); });
  ASSERT_GT(latency, 0.0) << "the oracle ended before the cancel: nothing was cancelled";
  EXPECT_LT(latency, 0.05 * timeScale());
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.reason, FailureReason::kCancelled) << failureName(r.reason);
}

TEST(Termination, CancelStopsEveryPlannerWithin50ms) {
  for (const auto& name : plannerNames()) {
    int cancelled_while_running = 0;
    for (uint64_t seed = 2; seed <= 3; ++seed) {
      const Scene s = generateScene(seed, SceneSize::kLarge, SceneStyle::kEasy);
      auto b = makeBundle(s);  // fresh caches: the planner does all the geometry itself
      auto p = makePlanner(name);
      CancelToken token;
      PlanResult r;
      const double latency = cancelLatency(token, 0.02, [&] { r = p->plan(*b->problem, Budget(30.0, &token), seed); });
      EXPECT_LT(latency, 0.05 * timeScale()) << name << " seed " << seed;
      // Ended before the cancel, finished in the moment after it, or stopped by it and says so.
      const bool stopped = latency > 0.0 && !r.success;
      EXPECT_TRUE(!stopped || r.reason == FailureReason::kCancelled) << name << " seed " << seed << ": " << r.message;
      cancelled_while_running += stopped;
    }
    EXPECT_GT(cancelled_while_running, 0) << name << " ended before the cancel on both scenes: nothing was cancelled";
  }
}

// The search tree is bounded: at max_tree_nodes an MCTS search stops as a time-out does, with the
// time budget far from spent. The cap is checked once per iteration, so the tree may pass it by one
// iteration's growth: one expansion (every candidate's places, widened, inside moves too) and a rollout.
TEST(Termination, AnMctsTreeNeverGrowsPastItsNodeCap) {
  const size_t cap = 4;  // scenes 4 and 6 need more with these options
  int capped = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const Scene s = generateScene(seed, seed % 2 ? SceneSize::kSmall : SceneSize::kLarge, SceneStyle::kEasy);
    auto b = makeBundle(s);
    MctsOptions options;
    options.max_nodes = cap;
    options.rollout_depth = 0;  // no rollout solves a scene: only the tree can, so it grows
    OrMcts mcts(options);
    const PlanResult r = mcts.plan(*b->problem, Budget(30.0), seed);
    const size_t one_iteration = 2 * b->problem->numObjects() * options.placements_per_object *
                                     (1 + options.max_widenings) + options.rollout_depth;
    EXPECT_LE(mcts.tree().size(), cap + one_iteration) << "seed " << seed;
    EXPECT_LT(r.planning_time, 30.0 * timeScale());  // the budget, as Budget stretches it
    if (!r.success && mcts.tree().size() >= cap) {
      EXPECT_EQ(r.reason, FailureReason::kTimeOut) << "seed " << seed;
      ++capped;
    }
  }
  EXPECT_GT(capped, 0) << "no scene needed more than " << cap << " nodes: the cap was never reached";
}
