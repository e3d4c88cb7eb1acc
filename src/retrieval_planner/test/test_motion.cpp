// Planning scene, FCL validity, OMPL motion planning and swept-volume voxelisation.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "hand_scenes.h"
#include "retrieval_planner/motion_planner.h"
#include "retrieval_planner/swept_volume.h"
#include "ur5e_bullet_sim/sim_world.h"
#include "ur5e_bullet_sim/ur5e_arm.h"

using namespace retrieval_planner_test;

namespace {

Scene oneTarget(double x = 0.30, double y = 0.0) {
  Scene s = emptyCabinet();
  s.objects.push_back(cylinder("target", x, y, 0.034, 0.12, true));
  return s;
}

}  // namespace

TEST(CollisionWorld, HomeIsValidAndWallsAreObstacles) {
  const Scene s = oneTarget();
  const WorldModel map = WorldModel::fromScene(s, 0.01);
  CollisionWorld world(robot(), map);
  EXPECT_TRUE(world.valid(robot().homeConfiguration()));
  EXPECT_EQ(world.numStaticCells(), 0u);
  // Grasp configurations of the small target hit a large box standing in its place only when the
  // box (object 1) is enabled.
  Scene big = s;
  big.objects.push_back(box("big", 0.30, 0.0, 0.2, 0.3, 0.3));
  const WorldModel big_map = WorldModel::fromScene(big, 0.01);
  CollisionWorld big_world(robot(), big_map);
  big_world.setEnabled(0, false);
  MotionPlanner planner(big_world);
  int blocked = 0, free_without = 0;
  for (const auto& g : grasps().grasps(s.objects[0]))
    for (const JointVector& q : planner.graspIK(g.grasp_in_cabinet, robot().homeConfiguration())) {
      big_world.setEnabled(1, true);
      const bool with = big_world.valid(q);
      big_world.setEnabled(1, false);
      const bool without = big_world.valid(q);
      blocked += !with && without;
      free_without += without;
    }
  EXPECT_GT(free_without, 0);
  EXPECT_EQ(blocked, free_without) << "every free grasp configuration must hit the enabled box";
  JointVector bad = robot().homeConfiguration();
  bad[0] = 100.0;
  EXPECT_FALSE(world.valid(bad));
  EXPECT_EQ(world.firstCollision(bad), "limits");
  EXPECT_THROW(world.setEnabled(5, true), std::out_of_range);
}

// A static cell (here an occupied cell no object explains) is an obstacle exactly where the map has
// it, whether the width spans an even or an odd number of cells. A can is held where it stands in
// the cabinet, the arm at home outside (the held shape is attached to the grasp frame wherever it
// is); each cell round the can is made the only static cell in turn, and the can must hit it exactly
// when the cell's box overlaps the can. With an odd count the octree's cells once sat half a cell aside.
TEST(CollisionWorld, StaticCellsAreWhereTheMapHasThem) {
  for (double width : {0.80, 0.81}) {
    Scene s = emptyCabinet(0.5, width);
    // Off the cells' lattice, so that the cells round it lie at every distance from it.
    const SceneObject can = cylinder("can", 0.3025, -0.1025, 0.034, 0.12);
    WorldModel empty = WorldModel::fromScene(s, 0.01);
    const CabinetGrid& grid = empty.grid();
    EXPECT_EQ(grid.ny % 2, width > 0.805 ? 1 : 0);
    for (uint32_t c = 0; c < grid.size(); ++c) empty.setState(c, CellState::kFree);
    const JointVector home = robot().homeConfiguration();
    const Eigen::Isometry3d grasp = robot().forward(home) * robot().tool0ToGrasp();
    const HeldObject held{can, grasp.inverse() * s.cabinet.pose() * can.poseInCabinet()};
    int compared = 0, overlapping = 0;
    for (uint32_t c = 0; c < grid.size(); ++c) {
      const Eigen::Vector3d p = grid.centre(c);
      // The distance of the can's footprint from the cell's square; cells below the can's top.
      const double dx = std::max(0.0, std::abs(p.x() - can.pose.x) - 0.005);
      const double dy = std::max(0.0, std::abs(p.y() - can.pose.y) - 0.005);
      const double gap = std::hypot(dx, dy) - can.radius();
      if (std::abs(gap) > 0.012 || std::abs(gap) < 0.001 || p.z() > can.height() - 0.01) continue;
      WorldModel one = empty;
      one.setState(c, CellState::kOccupied);
      const CollisionWorld world(robot(), one);
      ASSERT_EQ(world.numStaticCells(), 1u);
      ASSERT_EQ(world.firstCollision(home), "");
      const bool overlaps = gap < 0.0;
      EXPECT_EQ(!world.valid(home, &held), overlaps)
          << "width " << width << ": cell (" << p.transpose() << "), " << 1000 * gap << " mm from the can";
      ++compared;
      overlapping += overlaps;
    }
    EXPECT_GT(overlapping, 50) << "width " << width;
    EXPECT_GT(compared - overlapping, 50) << "width " << width;
  }
}

// An unknown cell a yawed box only partly fills (its centre more than half a cell outside, at the
// box's corners) never gets observed: the rest of it lies behind the box. Held where it stands, the
// box must not collide with such cells of its own, while another object held there (a box of the
// same size under another name) and the robot's links still do; and a cell the box does not fill
// stays an obstacle to the box itself.
TEST(CollisionWorld, AHeldObjectLeavesTheUnknownCellsItPartlyFills) {
  Scene s = emptyCabinet(0.5, 0.81);
  s.objects.push_back(box("bottle", 0.3013, -0.0976, 0.095, 0.06, 0.19, 0.304));
  const SceneObject& bottle = s.objects[0];
  WorldModel map = WorldModel::fromScene(s, 0.01);
  const CabinetGrid& grid = map.grid();
  // Observed free everywhere but the cells the bottle partly fills, which stay unobserved, and a
  // pocket round them big enough to hide an object (so they are unknown space).
  std::vector<uint32_t> corner;
  for (uint32_t c = 0; c < grid.size(); ++c) {
    const Eigen::Vector3d p = grid.centre(c);
    const bool within_half_cell = bottle.footprintContains(p.x(), p.y(), 0.5 * grid.resolution) && p.z() <= bottle.height() + 0.005;
    if (within_half_cell) continue;  // the bottle's own (occupied)
    const bool fills = map.cellMeets(c, bottle);
    if (fills) corner.push_back(c);
    const bool pocket = std::abs(p.y() - bottle.pose.y) < 0.12 && p.x() > bottle.pose.x + 0.02 && p.z() < 0.15;
    map.setState(c, fills || pocket ? CellState::kUnobserved : CellState::kFree);
  }
  ASSERT_GT(corner.size(), 4u);
  CollisionWorld world(robot(), map);
  world.setAllEnabled(false);  // the bottle is held, not an obstacle
  size_t unknown_corner = 0;
  for (uint32_t c : corner) unknown_corner += world.unknownSpace(c);
  ASSERT_GT(unknown_corner, 0u) << "the test needs corner cells that are unknown space";
  const JointVector home = robot().homeConfiguration();
  ASSERT_EQ(world.firstCollision(home), "");
  const Eigen::Isometry3d grasp = robot().forward(home) * robot().tool0ToGrasp();
  const HeldObject held{bottle, grasp.inverse() * s.cabinet.pose() * bottle.poseInCabinet()};
  EXPECT_TRUE(world.valid(home, &held)) << world.firstCollision(home, &held);
  HeldObject other = held;
  other.model.name = "another";
  EXPECT_EQ(world.firstCollision(home, &other), "held object vs static cells");
  // Moved 1 cm back, into the pocket behind it: it meets cells it does not fill.
  HeldObject moved = held;
  moved.object_in_grasp = grasp.inverse() * s.cabinet.pose() * Eigen::Translation3d(0.01, 0, 0) * bottle.poseInCabinet();
  EXPECT_EQ(world.firstCollision(home, &moved), "held object vs static cells");
}

TEST(CollisionWorld, UnobservedCellsBlockOnlyWhenAsked) {
  const Scene s = oneTarget();
  WorldModel map = WorldModel::fromScene(s, 0.01);
  map.clear();  // nothing observed
  CollisionWorldOptions blocks, ignores;
  ignores.unobserved_is_obstacle = false;
  CollisionWorld a(robot(), map, blocks), b(robot(), map, ignores);
  a.setAllEnabled(false);
  b.setAllEnabled(false);
  MotionPlanner planner(b);
  int checked = 0;
  for (const auto& g : grasps().grasps(s.objects[0]))
    for (const JointVector& q : planner.graspIK(g.grasp_in_cabinet, robot().homeConfiguration()))
      if (b.valid(q)) {
        ++checked;
        EXPECT_FALSE(a.valid(q)) << "a gripper inside an unobserved cabinet must collide";
      }
  EXPECT_GT(checked, 0);
  EXPECT_TRUE(a.valid(robot().homeConfiguration()));
}

// Our FCL checker against the simulator's Bullet checker on the same configurations: whatever we
// call valid the simulator must accept (we may be stricter, never looser).
TEST(CollisionWorld, NeverLooserThanTheSimulator) {
  Random rng(3);
  int valid = 0, disagree = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const double y = rng.uniform(-0.3, 0.3);  // y before x: one draw a statement, GCC's old order
    const Scene s = oneTarget(rng.uniform(0.08, 0.40), y);
    const WorldModel map = WorldModel::fromScene(s, 0.01);
    CollisionWorld world(robot(), map);
    world.setAllEnabled(false);
    MotionPlanner planner(world);
    ur5e_bullet_sim::SimWorld sim(s, std::make_shared<ur5e_bullet_sim::UR5eArm>());
    for (const auto& g : grasps().grasps(s.objects[0]))
      for (const JointVector& q : planner.graspIK(g.grasp_in_cabinet, robot().homeConfiguration()))
        if (world.valid(q)) {
          ++valid;
          disagree += !sim.checkConfiguration(q).ok;
        }
  }
  EXPECT_GT(valid, 20);
  EXPECT_EQ(disagree, 0);
}

TEST(MotionPlanner, ReachStartsOutsideAndIsSmooth) {
  const Scene s = oneTarget(0.35, 0.1);
  const WorldModel map = WorldModel::fromScene(s, 0.01);
  CollisionWorld world(robot(), map);
  world.setAllEnabled(false);
  MotionPlanner planner(world);
  int found = 0;
  for (const auto& g : grasps().grasps(s.objects[0])) {
    auto path = planner.reach(g.grasp_in_cabinet, s.objects[0], nullptr, robot().homeConfiguration());
    if (!path) continue;
    ++found;
    const Eigen::Isometry3d cab = s.cabinet.pose().inverse();
    const Eigen::Isometry3d first = cab * robot().forward(path->front()) * robot().tool0ToGrasp();
    const Eigen::Isometry3d last = cab * robot().forward(path->back()) * robot().tool0ToGrasp();
    EXPECT_LT(first.translation().x(), 0.0) << "first waypoint outside the opening";
    EXPECT_LT((last.translation() - g.grasp_in_cabinet.translation()).norm(), 1e-6);
    for (size_t i = 1; i < path->size(); ++i)
      EXPECT_LE(((*path)[i] - (*path)[i - 1]).cwiseAbs().maxCoeff(), planner.options().max_joint_jump + 1e-9);
    EXPECT_TRUE(world.pathValid(*path));
  }
  EXPECT_GT(found, 0);
}

// OMPL 2denvs style: many seeded trials, each must succeed and validate in the simulator.
// The object being reached is switched off in the world (the hand closes round it), yet no link
// may pass through it on the way. A grasp's own reach, continued 12 cm on along its approach
// (through the can) and then 20 cm sideways, ends with the robot clear of the can; it must be
// refused all the same. (Checked only at the grasp, an upper arm passing over a tall box dipped
// into it and the simulator refused the path.)
TEST(MotionPlanner, FollowKeepsEveryLinkOutOfTheObjectItReaches) {
  const Scene s = oneTarget(0.30, 0.0);
  const SceneObject& can = s.objects[0];
  const WorldModel map = WorldModel::fromScene(s, 0.01);
  CollisionWorld world(robot(), map);
  world.setAllEnabled(false);
  MotionPlanner planner(world);
  const JointVector home = robot().homeConfiguration();
  std::vector<Eigen::Isometry3d> through;
  for (const auto& g : grasps().grasps(can)) {
    for (const auto& waypoints : planner.reachWaypoints(g.grasp_in_cabinet, can, nullptr)) {
      if (!planner.follow(waypoints, nullptr, home, nullptr, &can)) continue;
      through = waypoints;
      Eigen::Isometry3d on = g.grasp_in_cabinet;
      on.translation() += 0.12 * g.grasp_in_cabinet.linear().col(2);
      through.push_back(on);
      on.translation().y() += g.grasp_in_cabinet.translation().y() > can.pose.y ? -0.20 : 0.20;
      through.push_back(on);
      break;
    }
    if (!through.empty()) break;
  }
  ASSERT_FALSE(through.empty()) << "no grasp of the can has a reach";
  const auto unchecked = planner.follow(through, nullptr, home, nullptr, nullptr);
  ASSERT_TRUE(unchecked.has_value()) << "the path itself must be feasible for the test to mean anything";
  EXPECT_TRUE(world.robotClearOf(unchecked->back(), can, planner.options().object_clearance))
      << "the path ends clear of the can";
  EXPECT_FALSE(planner.follow(through, nullptr, home, nullptr, &can).has_value());
}

TEST(MotionPlanner, RrtConnectFindsValidPaths) {
  Random rng(11);
  int solved = 0;
  const int trials = 10;
  for (int trial = 0; trial < trials; ++trial) {
    const double y = rng.uniform(-0.25, 0.25);  // y before x: one draw a statement, GCC's old order
    const Scene s = oneTarget(rng.uniform(0.1, 0.35), y);
    const WorldModel map = WorldModel::fromScene(s, 0.01);
    CollisionWorld world(robot(), map);  // the target is an obstacle: goals are pre-grasps
    MotionPlanner planner(world);
    ur5e_bullet_sim::SimWorld sim(s, std::make_shared<ur5e_bullet_sim::UR5eArm>());
    std::optional<JointVector> goal;
    for (const auto& g : grasps().grasps(s.objects[0])) {
      const auto shapes = planner.reachWaypoints(g.grasp_in_cabinet, s.objects[0], nullptr);
      if (shapes.empty()) continue;
      for (const JointVector& q : planner.graspIK(shapes.front().front(), -robot().homeConfiguration()))
        if (world.valid(q)) {
          goal = q;
          break;
        }
      if (goal) break;
    }
    ASSERT_TRUE(goal.has_value());
    auto path = planner.plan(robot().homeConfiguration(), *goal, nullptr, Budget(5.0));
    if (!path) continue;
    ++solved;
    EXPECT_TRUE((path->front() - robot().homeConfiguration()).norm() < 1e-9);
    EXPECT_TRUE((path->back() - *goal).norm() < 1e-9);
    EXPECT_TRUE(sim.checkPath(*path).ok) << sim.checkPath(*path).message;
  }
  EXPECT_GE(solved, trials - 1);
}

// The goal sits in a pocket sealed by unobserved cells (only the cells the arm fills at the goal
// are observed): RRTConnect cannot connect and must stop on the budget (0.1 s -> by 0.2 s) and on
// a cancel (within 50 ms).
class SealedPocket : public ::testing::Test {
 protected:
  void SetUp() override {
    scene = oneTarget(0.35, 0.0);
    const WorldModel full = WorldModel::fromScene(scene, 0.01);
    CollisionWorld free_world(robot(), full);
    free_world.setAllEnabled(false);
    MotionPlanner finder(free_world);
    SweptVolumeBuilder sweeper(robot(), scene.cabinet, full.grid());
    for (const auto& g : grasps().grasps(scene.objects[0])) {
      for (const JointVector& q : finder.graspIK(g.grasp_in_cabinet, robot().homeConfiguration())) {
        if (!free_world.valid(q)) continue;
        map = full;
        const auto& grid = map.grid();
        std::vector<uint8_t> keep(grid.size(), 0);
        const VoxelSet arm = sweeper.at(q);
        for (uint32_t c : arm.cells()) {
          const Eigen::Vector3i ijk = grid.cell(c);
          for (int dk = -2; dk <= 2; ++dk)
            for (int dj = -2; dj <= 2; ++dj)
              for (int di = -2; di <= 2; ++di) {
                const Eigen::Vector3i n = ijk + Eigen::Vector3i(di, dj, dk);
                if (grid.inside(n)) keep[grid.linear(n)] = 1;
              }
        }
        for (uint32_t c = 0; c < grid.size(); ++c)
          if (!keep[c] && map.state(c) == CellState::kFree) map.setState(c, CellState::kUnobserved);
        world = std::make_unique<CollisionWorld>(robot(), map);
        world->setAllEnabled(false);
        MotionPlanner probe(*world);
        if (world->valid(q) && !probe.reach(g.grasp_in_cabinet, scene.objects[0], nullptr, robot().homeConfiguration())) {
          goal = q;
          return;
        }
      }
    }
  }
  Scene scene;
  WorldModel map;
  std::unique_ptr<CollisionWorld> world;
  std::optional<JointVector> goal;
};

TEST_F(SealedPocket, BudgetIsHonoured) {
  ASSERT_TRUE(goal.has_value()) << "a grasp configuration must fit in the pocket";
  MotionPlanner planner(*world);
  for (int trial = 0; trial < 5; ++trial) {
    const Budget budget(0.1);
    EXPECT_FALSE(planner.plan(robot().homeConfiguration(), *goal, nullptr, budget).has_value());
    EXPECT_LT(budget.elapsed(), 0.2 * timeScale());  // the budget stretches with RETRIEVAL_TIME_SCALE
  }
}

// The iteration bound ends a run that has time left: a watchdog that would cancel it after 20 s
// has not fired when it returns.
TEST_F(SealedPocket, IterationBoundEndsARunWithTimeLeft) {
  ASSERT_TRUE(goal.has_value());
  MotionPlannerOptions opt;
  opt.max_time = 30.0;
  opt.max_iterations = 500;
  MotionPlanner planner(*world, opt);
  CancelToken watchdog;
  std::atomic<bool> returned{false};
  std::thread timer([&] {
    for (int i = 0; i < 2000 && !returned; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!returned) watchdog.cancel();
  });
  EXPECT_FALSE(planner.plan(robot().homeConfiguration(), *goal, nullptr, Budget(30.0, &watchdog)).has_value());
  returned = true;
  timer.join();
  EXPECT_FALSE(watchdog.cancelled());
}

// A run is bounded by iterations, not the clock: the same seed gives the same path when both cores
// are busy with other work.
TEST(MotionPlanner, SameSeedSamePathOnABusyMachine) {
  const Scene s = oneTarget(0.35, 0.15);
  const WorldModel map = WorldModel::fromScene(s, 0.01);
  CollisionWorld world(robot(), map);
  MotionPlanner planner(world);
  std::optional<JointVector> goal;
  for (const auto& g : grasps().grasps(s.objects[0])) {
    for (const JointVector& q : planner.graspIK(g.grasp_in_cabinet, robot().homeConfiguration()))
      if (world.valid(q) && !world.segmentValid(robot().homeConfiguration(), q)) {
        goal = q;
        break;
      }
    if (goal) break;
  }
  ASSERT_TRUE(goal.has_value());
  seedMotionPlanning(3);
  const auto quiet = planner.plan(robot().homeConfiguration(), *goal, nullptr, Budget(30.0));
  ASSERT_TRUE(quiet.has_value());
  std::atomic<bool> stop{false};
  std::vector<std::thread> load;
  for (int i = 0; i < 3; ++i)
    load.emplace_back([&] {
      volatile double x = 0.0;
      while (!stop) x = x + 1.0;
    });
  seedMotionPlanning(3);
  const auto busy = planner.plan(robot().homeConfiguration(), *goal, nullptr, Budget(30.0));
  stop = true;
  for (std::thread& t : load) t.join();
  ASSERT_TRUE(busy.has_value());
  ASSERT_EQ(busy->size(), quiet->size());
  for (size_t i = 0; i < quiet->size(); ++i) EXPECT_EQ((*busy)[i], (*quiet)[i]) << "waypoint " << i;
}

TEST_F(SealedPocket, CancelStopsWithin50ms) {
  ASSERT_TRUE(goal.has_value());
  MotionPlannerOptions opt;
  opt.max_time = 30.0;
  opt.max_iterations = 100000000;  // still running when cancelled
  MotionPlanner planner(*world, opt);
  CancelToken token;
  const Budget budget(30.0, &token);
  Clock::time_point cancelled_at;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    cancelled_at = Clock::now();
    token.cancel();
  });
  EXPECT_FALSE(planner.plan(robot().homeConfiguration(), *goal, nullptr, budget).has_value());
  const double latency = std::chrono::duration<double>(Clock::now() - cancelled_at).count();
  canceller.join();
  // 50 ms in a Release build; an instrumented build (sanitize.sh) runs every check many times
  // slower and scales every planner guard by RETRIEVAL_TIME_SCALE, so the bound scales with them.
  EXPECT_LT(latency, 0.05 * timeScale());
}

TEST(SweptVolume, DenseSamplingSkipsNoCell) {
  const Scene s = oneTarget(0.35, -0.1);
  const WorldModel map = WorldModel::fromScene(s, 0.01);
  CollisionWorld world(robot(), map);
  world.setAllEnabled(false);
  MotionPlanner planner(world);
  SweptVolumeBuilder sweeper(robot(), s.cabinet, map.grid());
  int checked = 0;
  for (const auto& g : grasps().grasps(s.objects[0])) {
    auto path = planner.reach(g.grasp_in_cabinet, s.objects[0], nullptr, robot().homeConfiguration());
    if (!path) continue;
    // The builder subdivides each segment itself; ten configurations per segment are the reference.
    const VoxelSet coarse = sweeper.sweep(*path);
    VoxelSet fine;
    for (size_t i = 1; i < path->size(); ++i)
      for (int k = 0; k <= 10; ++k)
        fine = fine.unionWith(sweeper.at((*path)[i - 1] + ((*path)[i] - (*path)[i - 1]) * (k / 10.0)));
    EXPECT_GT(fine.size(), 100u);
    EXPECT_EQ(coarse.intersectionSize(fine), fine.size()) << "coarse " << coarse.size() << " fine " << fine.size();
    // Carrying the object adds its cells at the grasp.
    HeldObject held{s.objects[0], g.grasp_in_cabinet.inverse() * s.objects[0].poseInCabinet()};
    const VoxelSet with = sweeper.sweep(*path, &held);
    EXPECT_TRUE(with.intersectionSize(map.objectCells(s.objects[0])) > 0.9 * map.objectCells(s.objects[0]).size());
    if (++checked >= 3) break;
  }
  EXPECT_GT(checked, 0);
}

namespace {

// A target alone, its map, the first of its grasps the arm reaches, that reach and the target held
// by that grasp.
struct OneReach {
  Scene scene = oneTarget(0.35, -0.1);
  WorldModel map = WorldModel::fromScene(scene, 0.01);
  JointPath path;
  HeldObject held;
  bool found = false;
  OneReach() {
    CollisionWorld world(robot(), map);
    world.setAllEnabled(false);
    const MotionPlanner planner(world);
    const SceneObject& o = scene.objects[0];
    for (const auto& g : grasps().grasps(o)) {
      if (auto reach = planner.reach(g.grasp_in_cabinet, o, nullptr, robot().homeConfiguration())) {
        path = *reach;
        held = HeldObject{o, g.grasp_in_cabinet.inverse() * o.poseInCabinet()};
        found = true;
        return;
      }
    }
  }
};

}  // namespace

// A cache shared by builders gives every sweep exactly what a builder without one makes: the same
// sweep again comes from it, another held object or grid is swept afresh, an interrupted sweep is
// not kept.
TEST(SweptVolume, CacheServesOnlyTheSameSweep) {
  const OneReach one;
  ASSERT_TRUE(one.found);
  const Cabinet& cabinet = one.scene.cabinet;
  const CabinetGrid coarse_grid = CabinetGrid::forCabinet(cabinet, 0.02);
  auto cache = std::make_shared<SweepCache>();
  const SweptVolumeBuilder fresh(robot(), cabinet, one.map.grid());
  const SweptVolumeBuilder fresh_coarse(robot(), cabinet, coarse_grid);
  const SweptVolumeBuilder cached(robot(), cabinet, one.map.grid(), cache);
  const SweptVolumeBuilder cached_coarse(robot(), cabinet, coarse_grid, cache);

  const VoxelSet empty_hand = fresh.sweep(one.path), carrying = fresh.sweep(one.path, &one.held);
  ASSERT_FALSE(empty_hand == carrying);
  EXPECT_EQ(cached.sweep(one.path), empty_hand);
  EXPECT_EQ(cache->entries(), 1u);
  EXPECT_EQ(cache->cells(), empty_hand.size());
  EXPECT_EQ(cached.sweep(one.path), empty_hand);  // from the cache: nothing added
  EXPECT_EQ(cache->entries(), 1u);
  EXPECT_EQ(cached.sweep(one.path, &one.held), carrying);
  HeldObject taller = one.held;
  taller.model.size.z() += 0.05;
  EXPECT_EQ(cached.sweep(one.path, &taller), fresh.sweep(one.path, &taller));
  EXPECT_EQ(cached_coarse.sweep(one.path), fresh_coarse.sweep(one.path));
  EXPECT_EQ(cache->entries(), 4u);

  JointPath other = one.path;
  other.back()[0] += 0.01;
  const Budget stopped(0.0);
  bool complete = true;
  cached.sweep(other, nullptr, &stopped, &complete);
  EXPECT_FALSE(complete);
  EXPECT_EQ(cache->entries(), 4u);
  EXPECT_EQ(cached.sweep(other), fresh.sweep(other));
  EXPECT_EQ(cache->entries(), 5u);
}

TEST(SweptVolume, CacheStaysWithinItsBound) {
  const OneReach one;
  ASSERT_TRUE(one.found);
  const SweptVolumeBuilder fresh(robot(), one.scene.cabinet, one.map.grid());
  const VoxelSet a = fresh.sweep(one.path), b = fresh.sweep(one.path, &one.held);
  auto cache = std::make_shared<SweepCache>(a.size() + b.size() - 1);  // room for one of them, not both
  const SweptVolumeBuilder cached(robot(), one.scene.cabinet, one.map.grid(), cache);
  EXPECT_EQ(cached.sweep(one.path), a);
  EXPECT_EQ(cached.sweep(one.path, &one.held), b);
  EXPECT_EQ(cache->entries(), 1u) << "emptied before the second sweep went in";
  EXPECT_EQ(cache->cells(), b.size());
  EXPECT_EQ(cached.sweep(one.path, &one.held), b);
  EXPECT_EQ(cache->entries(), 1u);

  auto tiny = std::make_shared<SweepCache>(a.size() - 1);  // no sweep fits
  const SweptVolumeBuilder none_kept(robot(), one.scene.cabinet, one.map.grid(), tiny);
  EXPECT_EQ(none_kept.sweep(one.path), a);
  EXPECT_EQ(tiny->entries(), 0u);
}

TEST(SweptVolume, ColumnMapMatchesVoxelIntersection) {
  const Scene s = oneTarget();
  const WorldModel map = WorldModel::fromScene(s, 0.01);
  const auto& g = map.grid();
  Random rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<uint32_t> cells;
    for (int n = 0; n < 200; ++n) cells.push_back(static_cast<uint32_t>(rng.uniformInt(0, static_cast<int>(g.size()) - 1)));
    const VoxelSet v(cells);
    const ColumnMap cols(v, g);
    // One draw a statement, in GCC's old order (height, y, x): a seed gives the same on any compiler.
    const double height = rng.uniform(0.03, 0.3), y = rng.uniform(-0.35, 0.35);
    SceneObject o = cylinder("o", rng.uniform(0.05, 0.45), y, 0.04, height);
    const VoxelSet oc = map.objectCells(o);
    std::vector<uint32_t> fp;
    for (uint32_t c : oc.cells()) fp.push_back(c % static_cast<uint32_t>(g.nx * g.ny));
    const int hk = static_cast<int>(std::floor(o.height() / g.resolution + 0.5));
    EXPECT_EQ(cols.blocks(fp, hk), oc.intersects(v));
  }
}

// The row-interval voxelisation against a brute-force test of every cell centre.
TEST(SweptVolume, VoxelisationMatchesBruteForce) {
  const Scene s = oneTarget(0.30, 0.05);
  const WorldModel map = WorldModel::fromScene(s, 0.01);
  CollisionWorld world(robot(), map);
  world.setAllEnabled(false);
  MotionPlanner planner(world);
  SweptVolumeBuilder sweeper(robot(), s.cabinet, map.grid());
  const auto& grid = map.grid();
  const Eigen::Isometry3d to_cab = s.cabinet.pose().inverse();
  const double grow = 0.5 * grid.resolution;
  int checked = 0;
  for (const auto& g : grasps().grasps(s.objects[0])) {
    for (const JointVector& q : planner.graspIK(g.grasp_in_cabinet, robot().homeConfiguration())) {
      if (!world.valid(q)) continue;
      const SceneObject& o = s.objects[0];
      HeldObject held{o, g.grasp_in_cabinet.inverse() * o.poseInCabinet()};
      const auto poses = robot().shapePoses(q);
      const auto& shapes = robot().collisionShapes();
      const Eigen::Isometry3d obj = to_cab * robot().forward(q) * robot().tool0ToGrasp() * held.object_in_grasp;
      std::vector<uint32_t> expected;
      for (uint32_t c = 0; c < grid.size(); ++c) {
        const Eigen::Vector3d p = grid.centre(c);
        bool in = false;
        for (size_t i = 0; i < shapes.size() && !in; ++i) {
          const Eigen::Isometry3d sp = to_cab * poses[i];
          const Eigen::Vector3d l = sp.inverse() * p;
          if (shapes[i].type == LinkShape::Type::kCapsule) {
            const double z = std::clamp(l.z(), -0.5 * shapes[i].length, 0.5 * shapes[i].length);
            in = (l - Eigen::Vector3d(0, 0, z)).norm() <= shapes[i].radius + grow;
          } else {
            in = (l.cwiseAbs().array() <= (0.5 * shapes[i].box_size).array() + grow).all();
          }
        }
        if (!in) {
          const Eigen::Vector3d l = obj.inverse() * p;
          in = std::hypot(l.x(), l.y()) <= o.radius() + grow && l.z() >= -grow && l.z() <= o.height() + grow;
        }
        if (in) expected.push_back(c);
      }
      const VoxelSet got = sweeper.at(q, &held);
      const VoxelSet want(expected);
      // Cells on the very boundary may differ by rounding; nothing more.
      EXPECT_LE(got.minus(want).size() + want.minus(got).size(), want.size() / 200 + 2)
          << "got " << got.size() << " want " << want.size();
      EXPECT_GT(want.size(), 100u);
      if (++checked >= 4) return;
    }
  }
  EXPECT_GT(checked, 0);
}
