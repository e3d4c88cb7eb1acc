// The scene generator's promises, checked with the planner's own models: on every generated scene
// the target has a Cartesian reach-and-retrieve path (on easy scenes with the movable objects
// ignored, as f_orp plans it; on paper scenes standing alone) and, on easy scenes, every object
// standing alone has a pick motion. The generator decides with
// retrieval_core's reachability check, so its rules must be the planner's.
#include <gtest/gtest.h>

#include <cstdio>

#include "retrieval_core/reachability.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_planner/reachability.h"

using namespace retrieval_core;
using namespace retrieval_planner;

namespace {

// Scenes as the bench draws them: seed s, small for odd s and large for even s.
constexpr int kSeeds = 24;

SceneSize sizeOf(uint64_t seed) { return seed % 2 ? SceneSize::kSmall : SceneSize::kLarge; }

}  // namespace

TEST(GeneratorAgreement, SameRulesAsThePlanner) {
  const ReachabilityParams core;
  const MotionPlannerOptions motion;
  const CollisionWorldOptions world;
  EXPECT_DOUBLE_EQ(core.path.outside, motion.path.outside);
  EXPECT_DOUBLE_EQ(core.path.approach_clear, motion.path.approach_clear);
  EXPECT_DOUBLE_EQ(core.seat_step, motion.seat_step);
  EXPECT_DOUBLE_EQ(core.object_clearance, motion.object_clearance);
  EXPECT_DOUBLE_EQ(core.follow.step, motion.cartesian_step);
  EXPECT_DOUBLE_EQ(core.follow.max_joint_jump, motion.max_joint_jump);
  EXPECT_DOUBLE_EQ(core.follow.check_step, motion.check_step);
  // The carried object's bottom is checked at the same height above where it stood.
  EXPECT_DOUBLE_EQ(core.carry_lift, world.held_lift + world.held_shrink);
  EXPECT_TRUE(core.carry && core.seat);
}

// Every grasp frame a generator style may have found an object retrievable with is one the planner
// tries: the paper style uses the planner's own set, the easy style a subset of it.
TEST(GeneratorAgreement, PlannerGraspsHoldTheGenerators) {
  const PrimitiveGraspGenerator planner_grasps;
  for (SceneStyle style : {SceneStyle::kPaper, SceneStyle::kEasy}) {
    const ReachabilityParams core = styleGraspParams(style);
    for (uint64_t seed = 1; seed <= 4; ++seed) {
      for (const SceneObject& o : generateScene(seed, sizeOf(seed), style).objects) {
        const auto planner = planner_grasps.grasps(o);
        for (const GraspCandidate& c : sampleGrasps(o, core.grasps)) {
          bool found = false;
          for (const GraspCandidate& p : planner) found = found || p.grasp_in_cabinet.isApprox(c.grasp_in_cabinet, 1e-9);
          EXPECT_TRUE(found) << sceneStyleName(style) << " " << o.name << " seed " << seed << " yaw " << c.approach_yaw
                             << " pitch " << c.pitch << " roll " << c.roll;
        }
      }
    }
  }
}

// The generator promises, checked with f_orp itself (Cartesian reaches only): on easy scenes the
// target has a path with the movable objects ignored and every object alone has a pick; on paper
// scenes the target standing alone has a path (paper §IV: "an arbitrary target object", placed
// where some grasp retrieves it alone). Whether f_orp also finds every blocker of a paper scene
// pickable is not promised (the generator's check of that is its own, coarser geometry): the share
// is printed.
TEST(GeneratorAgreement, TargetPathAndEveryPickOnGeneratedScenes) {
  const UR5eModel robot;
  const PrimitiveGraspGenerator grasps;
  ReachabilityOptions options;
  options.choice.ompl_fallback = false;  // the generator promises Cartesian reaches
  int picks = 0, objects = 0, paper_whole = 0;
  for (SceneStyle style : {SceneStyle::kPaper, SceneStyle::kEasy}) {
    for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
      const Scene scene = generateScene(seed, sizeOf(seed), style);
      const WorldModel map = WorldModel::fromScene(scene, 0.01);
      const ReachabilityResult r = planReachability(robot, map, grasps, options, Budget(60.0));
      if (style == SceneStyle::kPaper) {
        paper_whole += r.ok;
        Scene alone = scene;
        alone.objects = {*scene.target()};
        const ReachabilityResult a =
            planReachability(robot, WorldModel::fromScene(alone, 0.01), grasps, options, Budget(60.0));
        EXPECT_TRUE(a.ok) << scene.name << " (target alone): " << a.message;
        continue;
      }
      EXPECT_TRUE(r.ok) << scene.name << ": " << r.message;
      // Each object standing alone: every other object (the target too) switched off.
      CollisionWorldOptions wopt;
      wopt.unobserved_is_obstacle = false;
      CollisionWorld world(robot, map, wopt);
      world.setAllEnabled(false);
      const MotionPlanner planner(world, options.motion);
      const SweptVolumeBuilder sweeper(robot, map.cabinet(), map.grid());
      for (size_t i = 0; i < scene.objects.size(); ++i) {
        const auto m = bestGraspMotion(planner, sweeper, grasps, map, static_cast<int>(i), options.choice, Budget(30.0));
        EXPECT_TRUE(m.has_value()) << scene.name << ": no pick of " << scene.objects[i].name;
        picks += m.has_value();
        ++objects;
      }
    }
  }
  EXPECT_EQ(picks, objects);
  std::printf("paper scenes whose whole f_orp (target path, every blocker's pick) succeeds: %d of %d\n", paper_whole,
              kSeeds);
}
