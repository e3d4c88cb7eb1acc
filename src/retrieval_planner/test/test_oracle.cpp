// The oracle against a brute-force enumeration of the same action sequences on small scenes.
#include <gtest/gtest.h>

#include "hand_scenes.h"
#include "retrieval_planner/baselines.h"

using namespace retrieval_planner_test;

namespace {

struct Best {
  int moves = 1 << 30;
  double distance = 1e18;
};

// Every sequence of Oracle::actions up to `depth` (no two moves of one object in a row, as the
// oracle), no pruning; the fewest moves, then the least distance.
void enumerate(const SearchProblem& p, const SearchState& s, int depth, int used, double d, int last, Best* best) {
  if (p.terminal(s)) {
    if (used < best->moves || (used == best->moves && d < best->distance - 1e-12)) *best = Best{used, d};
    return;
  }
  if (used == depth) return;
  for (const Move& m : Oracle::actions(p, s, Oracle::Options{}.places_per_object, Budget())) {
    if (m.object == last) continue;
    enumerate(p, p.apply(s, m), depth, used + 1, d + m.distance, m.object, best);
  }
}

}  // namespace

TEST(Oracle, AgreesWithBruteForce) {
  Random rng(21);
  int compared = 0;
  for (int trial = 0; trial < 6; ++trial) {
    Scene s = emptyCabinet();
    const double ty = rng.uniform(-0.15, 0.15);
    s.objects.push_back(cylinder("target", 0.36, ty, 0.034, 0.12, true));
    const int blockers = 1 + trial % 2;
    for (int i = 0; i < blockers; ++i) {
      for (int attempt = 0; attempt < 50; ++attempt) {
        const double y = ty + rng.uniform(-0.06, 0.06);  // y before x: one draw a statement, GCC's old order
        SceneObject o = cylinder("o" + std::to_string(i), rng.uniform(0.08, 0.26), y, 0.03);
        bool clear = true;
        for (const auto& other : s.objects) clear = clear && !footprintsOverlap(o, other, 0.01);
        if (clear) {
          s.objects.push_back(o);
          break;
        }
      }
    }
    auto b = makeBundle(s);
    if (!b->reach.ok) continue;
    Oracle::Options opt;
    opt.with_paths = false;
    Oracle oracle(opt);
    const PlanResult r = oracle.plan(*b->problem, Budget(30.0), 0);
    const int n_in = static_cast<int>(b->problem->inTarget(b->problem->initial()).size());
    Best best;
    enumerate(*b->problem, b->problem->initial(), n_in + opt.extra_depth, 0, 0.0, -1, &best);
    ++compared;
    if (best.moves > n_in + opt.extra_depth) {
      EXPECT_FALSE(r.success) << "trial " << trial;
      continue;
    }
    ASSERT_TRUE(r.success) << "trial " << trial << ": " << r.message;
    EXPECT_FALSE(r.lower_bound_only);
    EXPECT_EQ(static_cast<int>(r.objects_moved), best.moves) << "trial " << trial;
    EXPECT_NEAR(r.distance, best.distance, 1e-9) << "trial " << trial;
  }
  EXPECT_GE(compared, 4);
}

TEST(Oracle, NodeCapGivesALowerBound) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", 0.36, 0.0, 0.034, 0.12, true));
  s.objects.push_back(cylinder("a", 0.14, 0.0, 0.03));
  s.objects.push_back(cylinder("b", 0.24, 0.02, 0.03));
  auto b = makeBundle(s);
  Oracle::Options opt;
  opt.node_cap = 1;
  opt.with_paths = false;
  Oracle oracle(opt);
  const PlanResult r = oracle.plan(*b->problem, Budget(10.0), 0);
  EXPECT_TRUE(r.lower_bound_only);
  EXPECT_GE(r.objects_moved, b->problem->inTarget(b->problem->initial()).size());
}
