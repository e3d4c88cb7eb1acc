// Path collision checks: which link hit what, at which waypoint, nothing skipped between waypoints.
#include <gtest/gtest.h>

#include "sim_test_helpers.h"

using namespace ur5e_bullet_sim;
using retrieval_core::JointPath;

// The FloatingArm's wrist capsule spans 0.05..0.21 m behind the grasp frame (radius 0.03).
TEST(CheckPath, FreePathIsOk) {
  const auto s = smallScene();
  auto world = makeWorld(s);
  const JointPath path{graspAt(inCabinet(s, 0.35, 0.25, 0.30)), graspAt(inCabinet(s, 0.45, 0.25, 0.30)),
                       graspAt(inCabinet(s, 0.45, 0.10, 0.30))};
  const auto r = world->checkPath(path);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.waypoint, -1);
}

TEST(CheckPath, NamesTheLinkAndTheWallAndTheWaypoint) {
  const auto s = smallScene();
  auto world = makeWorld(s);
  const JointPath path{graspAt(inCabinet(s, 0.45, 0.0, 0.30)), graspAt(inCabinet(s, 0.45, 0.20, 0.30)),
                       graspAt(inCabinet(s, 0.45, 0.70, 0.30))};  // through the left wall (y = 0.45..0.48)
  const auto r = world->checkPath(path);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.waypoint, 2);
  EXPECT_EQ(r.link, "floating_wrist");
  EXPECT_EQ(r.object, "cabinet_left_wall");
  EXPECT_GT(r.q[1], s.cabinet.y + 0.42 - 0.01);  // stopped near first contact, not at the far waypoint
  EXPECT_LT(r.q[1], s.cabinet.y + 0.45);
  EXPECT_NE(r.message.find("floating_wrist collides with cabinet_left_wall"), std::string::npos) << r.message;
}

TEST(CheckPath, CatchesAnObjectBetweenFarApartWaypoints) {
  const auto s = smallScene();
  auto world = makeWorld(s);
  // Both ends are clear of the box (cabinet y -0.30..-0.20, z up to 0.2); the straight line between them is not.
  const JointPath path{graspAt(inCabinet(s, 0.43, 0.05, 0.16)), graspAt(inCabinet(s, 0.43, -0.40, 0.16))};
  EXPECT_TRUE(world->checkConfiguration(path[0]).ok);
  EXPECT_TRUE(world->checkConfiguration(path[1]).ok);
  const auto r = world->checkPath(path);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.waypoint, 1);
  EXPECT_EQ(r.object, "box_1");
  // A coarse resolution may skip it, which is why the default is 5 mm.
  EXPECT_TRUE(world->checkPath(path, 1.0).ok);
}

TEST(CheckPath, TheHeldObjectCounts) {
  const auto s = smallScene();
  auto world = makeWorld(s);
  world->setJoints(graspAt(inCabinet(s, 0.30, 0.0, 0.05)));
  ASSERT_TRUE(world->grasp(1).ok);
  // Resting on the floor is touching, not colliding; the gripper around it is no collision either.
  EXPECT_TRUE(world->checkConfiguration(world->joints()).ok);
  // Carry the can sideways into the box at y = -0.25 (wrist stays above and behind nothing).
  const JointPath path{graspAt(inCabinet(s, 0.30, 0.0, 0.06)), graspAt(inCabinet(s, 0.30, -0.25, 0.06))};
  const auto r = world->checkPath(path);
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.link, "held:soup_0");
  EXPECT_EQ(r.object, "box_1");
  EXPECT_EQ(r.waypoint, 1);
}

TEST(CheckPath, BadInputAndFirstWaypoint) {
  const auto s = smallScene();
  auto world = makeWorld(s);
  auto r = world->checkPath({});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.message, "empty path");
  r = world->checkPath({world->joints()}, 0.0);
  EXPECT_FALSE(r.ok);
  // Wrist inside the floor at the very first waypoint.
  r = world->checkPath({graspAt(inCabinet(s, 0.45, 0.25, -0.01)), graspAt(inCabinet(s, 0.45, 0.25, 0.30))});
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.waypoint, 0);
  EXPECT_EQ(r.object, "cabinet_floor");
}

TEST(SimWorld, RefusesAnInvalidScene) {
  auto s = smallScene();
  s.objects[1].pose.y = 0.0;  // on top of the can
  EXPECT_THROW(makeWorld(s), retrieval_core::SceneError);
  s = smallScene();
  EXPECT_THROW(SimWorld(s, nullptr), std::invalid_argument);
}
