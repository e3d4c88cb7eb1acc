// Grasp (attach between the jaws) and release (upright on the floor where it is).
#include <gtest/gtest.h>

#include "sim_test_helpers.h"

using namespace ur5e_bullet_sim;

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(Grasp, AttachesTheObjectAndMovesItWithTheGripper) {
  const auto s = smallScene();
  auto world = makeWorld(s);
  world->setJoints(graspAt(inCabinet(s, 0.31, 0.0, 0.05)));
  const auto r = world->grasp(1);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(world->heldLabel(), 1);
  world->setJoints(graspAt(inCabinet(s, 0.21, 0.10, 0.08)));
  const auto moved = world->scene().objects[0];
  EXPECT_NEAR(moved.pose.x, 0.20, 1e-9);  // grasped 1 cm off-centre: the offset is kept
  EXPECT_NEAR(moved.pose.y, 0.10, 1e-9);
  const Primitive& p = world->primitives()[cabinetPrimitives(s.cabinet).size()];
  EXPECT_TRUE(p.pose.translation().isApprox(inCabinet(s, 0.20, 0.10, 0.08), 1e-9));
}

TEST(Grasp, RefusesWithAReason) {
  auto s = smallScene();
  addBox(s, "wide_2", "wide_box", {0.12, 0.12, 0.15}, 0.45, 0.25);
  auto world = makeWorld(s);
  const auto q0 = world->joints();

  world->setJoints(graspAt(inCabinet(s, 0.20, 0.0, 0.05)));  // 10 cm in front of the can
  auto r = world->grasp(1);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.message, "not between the jaws")) << r.message;

  world->setJoints(graspAt(inCabinet(s, 0.30, 0.0, 0.16)));  // above the 10 cm can
  r = world->grasp(1);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.message, "not between the jaws")) << r.message;

  world->setJoints(graspAt(inCabinet(s, 0.45, 0.25, 0.07)));
  r = world->grasp(3);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.message, "too wide")) << r.message;

  // Jaws closing vertically (rolled 90 degrees about the approach).
  Eigen::Isometry3d rolled = FloatingArm::toPose(graspAt(inCabinet(s, 0.30, 0.0, 0.05)));
  rolled.linear() = rolled.linear() * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  world->setJoints(FloatingArm::toJoints(rolled));
  r = world->grasp(1);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.message, "along its axis")) << r.message;

  EXPECT_FALSE(world->grasp(0).ok);
  EXPECT_FALSE(world->grasp(99).ok);
  EXPECT_EQ(world->heldLabel(), 0);

  world->setJoints(graspAt(inCabinet(s, 0.30, 0.0, 0.05)));
  ASSERT_TRUE(world->grasp(1).ok);
  r = world->grasp(2);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(contains(r.message, "already holding soup_0")) << r.message;
  (void)q0;
}

TEST(Release, PlacesUprightOnTheFloorWhereItIs) {
  const auto s = smallScene();
  auto world = makeWorld(s);
  world->setJoints(graspAt(inCabinet(s, 0.30, 0.0, 0.05)));
  ASSERT_TRUE(world->grasp(1).ok);
  world->setJoints(graspAt(inCabinet(s, 0.45, 0.20, 0.12)));  // lifted 7 cm, moved
  const auto r = world->release();
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.name, "soup_0");
  EXPECT_NEAR(r.pose.x, 0.45, 1e-9);
  EXPECT_NEAR(r.pose.y, 0.20, 1e-9);
  EXPECT_EQ(world->heldLabel(), 0);
  // Standing on the floor again (centre at half height), no longer following the gripper.
  const size_t i = cabinetPrimitives(s.cabinet).size();
  EXPECT_TRUE(world->primitives()[i].pose.translation().isApprox(inCabinet(s, 0.45, 0.20, 0.05), 1e-9));
  world->setJoints(graspAt(inCabinet(s, 0.10, 0.0, 0.30)));
  EXPECT_TRUE(world->primitives()[i].pose.translation().isApprox(inCabinet(s, 0.45, 0.20, 0.05), 1e-9));
  EXPECT_NEAR(world->scene().objects[0].pose.x, 0.45, 1e-9);
}

TEST(Release, RefusesOverlapsAndPlacesOutsideAndKeepsHolding) {
  const auto s = smallScene();
  auto world = makeWorld(s);
  EXPECT_FALSE(world->release().ok);  // nothing held
  world->setJoints(graspAt(inCabinet(s, 0.30, 0.0, 0.05)));
  ASSERT_TRUE(world->grasp(1).ok);
  world->setJoints(graspAt(inCabinet(s, 0.30, -0.20, 0.25)));  // over the box at y = -0.25
  auto r = world->release();
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("overlap box_1"), std::string::npos) << r.message;
  EXPECT_EQ(world->heldLabel(), 1);
  world->setJoints(graspAt(inCabinet(s, -0.10, 0.0, 0.25)));  // out of the opening
  r = world->release();
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("inside the cabinet"), std::string::npos) << r.message;
  EXPECT_EQ(world->heldLabel(), 1);
}
