// The shipped default scene with the real UR5e: valid, the home configuration is collision-free and
// the camera at home sees into the cabinet (the target among what it sees); the arm itself is unseen.
#include <gtest/gtest.h>

#include <set>

#include "retrieval_core/scene_file.h"
#include "ur5e_bullet_sim/sim_world.h"
#include "ur5e_bullet_sim/ur5e_arm.h"

using namespace ur5e_bullet_sim;

TEST(DefaultScene, LoadsAndIsSeenFromHome) {
  const auto scene = retrieval_core::loadSceneFile(SIM_SCENES_DIR "/default.yaml");
  SimWorld world(scene, std::make_shared<UR5eArm>());
  const auto home = world.checkConfiguration(world.joints());
  EXPECT_TRUE(home.ok) << home.message;
  const auto cloud = world.capture(retrieval_core::CameraIntrinsics::wristCamera(0.25));
  std::set<uint32_t> seen(cloud.labels.begin(), cloud.labels.end());
  EXPECT_GE(seen.size(), 4u);  // walls/floor and at least three objects
  EXPECT_GT(cloud.points.size(), 40000u);
}

TEST(DefaultScene, AGripperDrivenIntoTheFloorIsReported) {
  const auto scene = retrieval_core::loadSceneFile(SIM_SCENES_DIR "/default.yaml");
  auto arm = std::make_shared<UR5eArm>();
  SimWorld world(scene, arm);
  const retrieval_core::JointVector home = world.joints();
  // Keep the home orientation, put the grasp frame 3 cm under a free spot of the cabinet floor.
  Eigen::Isometry3d grasp = arm->graspPose(home);
  grasp.translation() = scene.cabinet.pose() * Eigen::Vector3d(0.05, -0.20, -0.03);
  const Eigen::Isometry3d tool0 = grasp * arm->model().tool0ToGrasp().inverse();
  const auto solutions = arm->model().inverse(tool0, home);
  ASSERT_FALSE(solutions.empty());
  const auto r = world.checkPath({home, solutions.front()});
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.waypoint, 1);
  EXPECT_FALSE(r.link.empty());
  EXPECT_TRUE(r.object.rfind("cabinet_", 0) == 0 || scene.find(r.object) != nullptr) << r.object;
  EXPECT_FALSE(world.checkConfiguration(solutions.front()).ok);
}
