// Arm-vs-cabinet clearance geometry, grasp reachability and the default cabinet placement.
#include <gtest/gtest.h>

#include <cmath>

#include "retrieval_core/arm_clearance.h"
#include "retrieval_core/reachability.h"
#include "retrieval_core/scene_file.h"

using namespace retrieval_core;

namespace {

OrientedBox unitBox() {
  OrientedBox b;
  b.name = "b";
  b.size = Eigen::Vector3d(1.0, 1.0, 1.0);
  return b;
}

Cabinet largeCabinet() {
  Cabinet c;
  c.depth = 0.9, c.width = 1.2, c.height = 0.55;
  return defaultCabinetPlacement(c);
}

Cabinet smallCabinet() {
  Cabinet c;
  c.depth = 0.5, c.width = 0.8, c.height = 0.40;
  return defaultCabinetPlacement(c);
}

Scene sceneWithCan(const Cabinet& cabinet, double x, double y) {
  Scene s;
  s.cabinet = cabinet;
  SceneObject can;
  can.name = "soup_can_0";
  can.cls = "soup_can";
  can.shape = ShapeType::kCylinder;
  can.size = Eigen::Vector3d(0.068, 0.068, 0.10);
  can.pose = {x, y, 0.0};
  can.target = true;
  s.objects.push_back(can);
  return s;
}

}  // namespace

TEST(ArmClearance, CapsuleAgainstBox) {
  const OrientedBox b = unitBox();  // [-0.5, 0.5]^3
  // Parallel to a face at distance 0.2 from it.
  EXPECT_TRUE(capsuleClearsBox({0.7, -1, 0}, {0.7, 1, 0}, 0.19, b));
  EXPECT_FALSE(capsuleClearsBox({0.7, -1, 0}, {0.7, 1, 0}, 0.21, b));
  EXPECT_FALSE(capsuleClearsBox({0.7, -1, 0}, {0.7, 1, 0}, 0.15, b, 0.06));
  // Diagonal past an edge: nearest distance sqrt(2) * 0.6 - 0.5 * sqrt(2) = 0.1414.
  EXPECT_TRUE(capsuleClearsBox({1.1, 0.1, -1}, {0.1, 1.1, 1}, 0.14, b));
  EXPECT_FALSE(capsuleClearsBox({1.1, 0.1, -1}, {0.1, 1.1, 1}, 0.145, b));
  // Through the box, and entirely inside it.
  EXPECT_FALSE(capsuleClearsBox({-2, 0, 0}, {2, 0, 0}, 0.01, b));
  EXPECT_FALSE(capsuleClearsBox({0, 0, 0}, {0.1, 0, 0}, 0.01, b));
  // A box turned 45 deg about z at x = 3: its corner pokes out to x = 3 - 0.707, and a segment
  // parallel to y at 0.11 m from that corner passes nearest to it at y = 0.
  OrientedBox r = b;
  r.pose = Eigen::Translation3d(3, 0, 0) * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ());
  const double x = 3 - 0.5 * std::sqrt(2.0) - 0.11;
  EXPECT_TRUE(capsuleClearsBox({x, -1, 0}, {x, 1, 0}, 0.105, r));
  EXPECT_FALSE(capsuleClearsBox({x, -1, 0}, {x, 1, 0}, 0.115, r));
}

TEST(ArmClearance, BoxAgainstBox) {
  const OrientedBox a = unitBox();
  OrientedBox b = unitBox();
  b.pose = Eigen::Translation3d(1.05, 0, 0) * Eigen::Isometry3d::Identity();
  EXPECT_TRUE(boxesClear(a, b));
  EXPECT_FALSE(boxesClear(a, b, 0.06));
  b.pose = Eigen::Translation3d(1.1, 0, 0) * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ());
  EXPECT_FALSE(boxesClear(a, b));  // the rotated corner reaches x = 1.1 - 0.707
  b.pose = Eigen::Translation3d(1.25, 0, 0) * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(boxesClear(a, b));
}

TEST(ArmClearance, CabinetWallsEncloseTheInnerBox) {
  Cabinet c = largeCabinet();
  const auto walls = cabinetWallBoxes(c);
  ASSERT_EQ(walls.size(), 5u);
  // A point just inside the inner box is in no wall; one just beyond each wall is in that wall.
  auto inside = [](const OrientedBox& b, const Eigen::Vector3d& p) {
    return ((b.pose.inverse() * p).cwiseAbs() - 0.5 * b.size).maxCoeff() < 0.0;
  };
  const Eigen::Isometry3d cab = c.pose();
  for (const auto& w : walls) EXPECT_FALSE(inside(w, cab * Eigen::Vector3d(0.45, 0.0, 0.2))) << w.name;
  EXPECT_TRUE(inside(walls[0], cab * Eigen::Vector3d(0.45, 0.0, -0.01)));
  EXPECT_TRUE(inside(walls[1], cab * Eigen::Vector3d(0.91, 0.0, 0.2)));
  EXPECT_TRUE(inside(walls[2], cab * Eigen::Vector3d(0.45, 0.61, 0.2)));
  EXPECT_TRUE(inside(walls[3], cab * Eigen::Vector3d(0.45, -0.61, 0.2)));
  EXPECT_TRUE(inside(walls[4], cab * Eigen::Vector3d(0.45, 0.0, 0.56)));
}

TEST(Reachability, HomeClearsBothCabinets) {
  const UR5eModel model;
  for (const Cabinet& c : {largeCabinet(), smallCabinet()}) {
    std::string hit;
    EXPECT_TRUE(armClearsBoxes(model, model.homeConfiguration(), cabinetWallBoxes(c), 0.02, &hit)) << hit;
  }
}

TEST(Reachability, FrontReachableBackAndWallsNot) {
  const Cabinet c = largeCabinet();
  ReachableGrasp g;
  const ReachabilityParams params;
  ASSERT_TRUE(reachableAlone(sceneWithCan(c, 0.3, 0.0), 0, params, &g));
  // The returned configurations really put the gripper at the grasp and at the first waypoint.
  const UR5eModel model;
  const Eigen::Isometry3d tcp = model.forward(g.q_grasp) * model.tool0ToGrasp();
  EXPECT_TRUE(tcp.isApprox(c.pose() * g.grasp.grasp_in_cabinet, 1e-9));
  ASSERT_GE(g.waypoints.size(), 2u);
  EXPECT_TRUE(g.waypoints.back().isApprox(g.grasp.grasp_in_cabinet, 1e-12));
  const Eigen::Isometry3d entry = c.pose().inverse() * model.forward(g.q_entry) * model.tool0ToGrasp();
  EXPECT_TRUE(entry.isApprox(g.waypoints.front(), 1e-9));
  EXPECT_LT(entry.translation().x(), -0.02);  // the TCP starts outside the opening
  EXPECT_TRUE(model.withinLimits(g.q_grasp) && model.withinLimits(g.q_entry));
  EXPECT_TRUE(armClearsBoxes(model, g.q_grasp, cabinetWallBoxes(c)));

  EXPECT_FALSE(reachableAlone(sceneWithCan(c, 0.86, 0.0), 0));    // beyond the arm's reach
  // 1 mm from the side wall no straight-in grasp fits, but one pointing at the wall does.
  ASSERT_TRUE(reachableAlone(sceneWithCan(c, 0.3, 0.565), 0, params, &g));
  EXPECT_GT(g.grasp.approach_yaw, 45.0 * M_PI / 180.0);
  EXPECT_FALSE(reachableAlone(sceneWithCan(c, 0.3, 0.0), 1));     // bad index
  EXPECT_FALSE(reachableAlone(sceneWithCan(c, 0.3, 0.0), -1));
}

// The placement requirement: grasps reach the front 70 % of the depth across the middle 60 %
// of the width of the largest cabinet (5 cm grid here; the tool surveys at 1-2 cm).
TEST(Reachability, DefaultPlacementCoversTheRequiredRegion) {
  const Cabinet c = largeCabinet();
  const UR5eModel model;
  SceneObject probe;
  probe.shape = ShapeType::kCylinder;
  probe.size = Eigen::Vector3d(0.06, 0.06, 0.16);
  const ReachabilityParams params;
  int checked = 0;
  for (double x = 0.03; x <= 0.7 * c.depth + 1e-9; x += 0.05) {
    for (double y = -0.3 * c.width; y <= 0.3 * c.width + 1e-9; y += 0.05) {
      probe.pose = {x, y, 0.0};
      EXPECT_FALSE(reachableGrasps(model, c, probe, params, true).empty()) << "x " << x << " y " << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}
