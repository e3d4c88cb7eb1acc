// The scene generator's promises, checked with the planner's own models: on every generated scene
// the target has a straight reach-and-retrieve path (movable objects ignored, as f_orp plans it)
// and every object standing alone has a straight pick motion. The generator decides with
// retrieval_core's reachability check, so its rules must be the planner's.
#include <gtest/gtest.h>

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
  EXPECT_DOUBLE_EQ(core.pregrasp_outside, motion.pregrasp_outside);
  EXPECT_DOUBLE_EQ(core.max_seat_back, motion.max_seat_back);
  EXPECT_DOUBLE_EQ(core.seat_step, motion.seat_step);
  EXPECT_DOUBLE_EQ(core.object_clearance, motion.object_clearance);
  EXPECT_DOUBLE_EQ(core.insertion_step, motion.cartesian_step);
  EXPECT_DOUBLE_EQ(core.max_joint_step, motion.max_joint_jump);
  EXPECT_DOUBLE_EQ(core.check_step, motion.check_step);
  // The carried object's bottom is checked at the same height above where it stood.
  EXPECT_DOUBLE_EQ(core.carry_lift, world.held_lift + world.held_shrink);
  EXPECT_TRUE(core.carry && core.seat);
}

// Every grasp frame the generator may have found an object pickable with is one the planner tries.
TEST(GeneratorAgreement, PlannerGraspsHoldTheGenerators) {
  const ReachabilityParams core;
  const PrimitiveGraspGenerator planner_grasps;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    for (const SceneObject& o : generateScene(seed, sizeOf(seed), SceneStyle::kEasy).objects) {
      const auto planner = planner_grasps.grasps(o);
      for (const GraspCandidate& c : sampleSideGrasps(o, core.grasps))
        for (double roll : core.rolls) {
          const Eigen::Isometry3d g = c.grasp_in_cabinet * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ());
          bool found = false;
          for (const GraspCandidate& p : planner) found = found || p.grasp_in_cabinet.isApprox(g, 1e-9);
          EXPECT_TRUE(found) << o.name << " seed " << seed << " yaw " << c.approach_yaw << " tilt " << c.tilt
                             << " roll " << roll;
        }
    }
  }
}

TEST(GeneratorAgreement, TargetPathAndEveryPickOnGeneratedScenes) {
  const UR5eModel robot;
  const PrimitiveGraspGenerator grasps;
  ReachabilityOptions options;
  options.ompl_fallback = false;  // the generator promises straight insertions
  int picks = 0;
  for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const Scene scene = generateScene(seed, sizeOf(seed), SceneStyle::kEasy);
    const WorldModel map = WorldModel::fromScene(scene, 0.01);
    const ReachabilityResult r = planReachability(robot, map, grasps, options, Budget(60.0));
    EXPECT_TRUE(r.ok) << scene.name << ": " << r.message;

    // Each object standing alone: every other object (the target too) switched off.
    CollisionWorldOptions wopt;
    wopt.unobserved_is_obstacle = false;
    CollisionWorld world(robot, map, wopt);
    world.setAllEnabled(false);
    const MotionPlanner planner(world, options.motion);
    const SweptVolumeBuilder sweeper(robot, map.cabinet(), map.grid());
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const auto m = bestGraspMotion(planner, sweeper, grasps, map, static_cast<int>(i), false, Budget(30.0));
      EXPECT_TRUE(m.has_value()) << scene.name << ": no straight pick of " << scene.objects[i].name;
      picks += m.has_value();
    }
  }
  EXPECT_GT(picks, 6 * kSeeds - 1);
}
