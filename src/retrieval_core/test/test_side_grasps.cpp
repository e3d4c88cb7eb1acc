// Side grasp sampling: frames, widths, yaw cone, ordering, objects too wide for the gripper.
#include <gtest/gtest.h>

#include <cmath>

#include "retrieval_core/side_grasps.h"

using namespace retrieval_core;

namespace {

SceneObject cylinder(double r, double h, double x = 0.3, double y = 0.0) {
  SceneObject o;
  o.name = "can";
  o.cls = "soup_can";
  o.shape = ShapeType::kCylinder;
  o.size = Eigen::Vector3d(2 * r, 2 * r, h);
  o.pose = {x, y, 0.0};
  return o;
}

SceneObject box(double sx, double sy, double h, double yaw) {
  SceneObject o;
  o.name = "box";
  o.cls = "mustard_bottle";
  o.shape = ShapeType::kBox;
  o.size = Eigen::Vector3d(sx, sy, h);
  o.pose = {0.4, 0.1, yaw};
  return o;
}

void expectWellFormed(const std::vector<GraspCandidate>& grasps, const SceneObject& o, const SideGraspParams& p) {
  double last_yaw = -1.0;
  for (const GraspCandidate& g : grasps) {
    const Eigen::Matrix3d r = g.grasp_in_cabinet.linear();
    EXPECT_TRUE((r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_NEAR(r.col(1).z(), 0.0, 1e-12);   // jaws close horizontally
    EXPECT_GT(r.col(0).z(), 0.9);            // tool x (camera side) up
    EXPECT_GT(r.col(2).x(), 0.0);            // approach into the cabinet
    EXPECT_LE(r.col(2).z(), 1e-12);          // level or down
    EXPECT_LE(std::abs(g.approach_yaw), p.max_yaw + 1e-12);
    EXPECT_GE(g.tilt, 0.0);
    EXPECT_LE(g.tilt, p.max_down_tilt + 1e-12);
    EXPECT_LE(g.width + 2 * p.clearance, p.max_opening + 1e-12);
    EXPECT_NEAR(g.grasp_in_cabinet.translation().x(), o.pose.x, 1e-12);
    EXPECT_NEAR(g.grasp_in_cabinet.translation().y(), o.pose.y, 1e-12);
    EXPECT_GE(std::abs(g.approach_yaw), last_yaw - 1e-12);  // straightest first
    last_yaw = std::abs(g.approach_yaw);
  }
}

}  // namespace

TEST(SideGrasps, CylinderGetsEveryYawAndTilt) {
  const SceneObject can = cylinder(0.034, 0.10);
  SideGraspParams p;
  const auto grasps = sampleSideGrasps(can, p);
  ASSERT_EQ(grasps.size(), static_cast<size_t>(p.yaw_steps * p.tilt_steps));
  expectWellFormed(grasps, can, p);
  EXPECT_NEAR(grasps[0].approach_yaw, 0.0, 1e-12);
  EXPECT_NEAR(grasps[0].tilt, 0.0, 1e-12);
  EXPECT_NEAR(grasps[1].tilt, p.max_down_tilt, 1e-12);
  EXPECT_NEAR(grasps[0].width, 0.068, 1e-12);
  EXPECT_NEAR(grasps[0].grasp_in_cabinet.translation().z(), 0.05, 1e-12);
}

TEST(SideGrasps, TooWideGivesNone) {
  EXPECT_TRUE(sampleSideGrasps(cylinder(0.051, 0.14)).empty());  // master chef can: 0.102 m
  EXPECT_TRUE(sampleSideGrasps(box(0.16, 0.21, 0.06, 0.0)).empty());
}

TEST(SideGrasps, BoxIsGrippedAcrossItsNarrowSide) {
  SideGraspParams p;
  // 0.095 along the object's x, 0.06 along its y. Yaw 0: closing along cabinet y = object y.
  const SceneObject straight = box(0.095, 0.06, 0.19, 0.0);
  const auto g0 = sampleSideGrasps(straight, p);
  ASSERT_EQ(g0.size(), static_cast<size_t>(p.tilt_steps));  // oblique yaws make it too wide
  expectWellFormed(g0, straight, p);
  EXPECT_NEAR(g0[0].width, 0.06, 1e-12);
  EXPECT_NEAR(g0[0].grasp_in_cabinet.translation().z(), 0.095, 1e-12);
  // Turned 90 deg the wide side faces the opening: no side grasp fits.
  EXPECT_TRUE(sampleSideGrasps(box(0.095, 0.06, 0.19, M_PI / 2), p).empty());
  // Turned 30 deg: the face normal at 30 deg is sampled exactly.
  const SceneObject turned = box(0.095, 0.06, 0.19, 30.0 * M_PI / 180.0);
  const auto g30 = sampleSideGrasps(turned, p);
  ASSERT_FALSE(g30.empty());
  expectWellFormed(g30, turned, p);
  EXPECT_NEAR(g30[0].approach_yaw, 30.0 * M_PI / 180.0, 1e-9);
  EXPECT_NEAR(g30[0].width, 0.06, 1e-9);
}

TEST(SideGrasps, HeightsRespectMinimumAndObject) {
  SideGraspParams p;
  p.height_fractions = {0.1, 0.5, 0.9};
  const auto grasps = sampleSideGrasps(cylinder(0.03, 0.10), p);
  ASSERT_EQ(grasps.size(), static_cast<size_t>(3 * p.yaw_steps * p.tilt_steps));
  EXPECT_NEAR(grasps[0].grasp_in_cabinet.translation().z(), p.min_height, 1e-12);  // 0.01 raised to 0.03
  EXPECT_NEAR(grasps[1].grasp_in_cabinet.translation().z(), 0.05, 1e-12);
  EXPECT_NEAR(grasps[2].grasp_in_cabinet.translation().z(), 0.09, 1e-12);
  // An object lower than the minimum grasp height cannot be side-grasped.
  EXPECT_TRUE(sampleSideGrasps(cylinder(0.03, 0.02)).empty());
}

TEST(SideGrasps, BadInputGivesNone) {
  SceneObject bad = cylinder(0.03, 0.1);
  bad.size.z() = -0.1;
  EXPECT_TRUE(sampleSideGrasps(bad).empty());
  bad.size.z() = std::nan("");
  EXPECT_TRUE(sampleSideGrasps(bad).empty());
  SideGraspParams p;
  p.max_opening = -1.0;
  EXPECT_TRUE(sampleSideGrasps(cylinder(0.03, 0.1), p).empty());
}
