// The grasp set and the jaw rule: frames, widths, yaws over the whole half-space, pitches, top
// grasps, both face pairs of a box, rolls, ordering, objects too wide for the jaws.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "retrieval_core/grasp_set.h"
#include "retrieval_core/gripper.h"

using namespace retrieval_core;

namespace {

constexpr double kDeg = M_PI / 180.0;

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

void expectWellFormed(const std::vector<GraspCandidate>& grasps, const SceneObject& o) {
  double last_cost = -1.0;
  for (const GraspCandidate& g : grasps) {
    const Eigen::Matrix3d r = g.grasp_in_cabinet.linear();
    EXPECT_TRUE((r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_NEAR(r.col(1).z(), 0.0, 1e-12);  // jaws close horizontally
    EXPECT_LE(r.col(2).z(), 1e-12);         // level or down
    EXPECT_LE(std::abs(g.approach_yaw), 90 * kDeg + 1e-12);
    if (g.kind == GraspKind::kSide) {
      EXPECT_GE(r.col(2).x(), -1e-12);  // towards the back of the cabinet
      EXPECT_LE(g.pitch, 60 * kDeg + 1e-12);
    } else {
      EXPECT_NEAR(r.col(2).z(), -1.0, 1e-12);
      EXPECT_NEAR(g.grasp_in_cabinet.translation().z(), o.height() - 0.025, 1e-12);
    }
    EXPECT_LE(g.width, Gripper2F85::maxWidth() + 1e-12);
    EXPECT_NEAR(g.grasp_in_cabinet.translation().x(), o.pose.x, 1e-12);
    EXPECT_NEAR(g.grasp_in_cabinet.translation().y(), o.pose.y, 1e-12);
    // Every sampled grasp is one the jaws hold, by the rule the simulator applies.
    EXPECT_TRUE(jawsHold(o, g.grasp_in_cabinet).holds) << jawsHold(o, g.grasp_in_cabinet).why;
    const double cost = std::abs(g.approach_yaw) + 0.5 * g.pitch;
    EXPECT_GE(cost, last_cost - 1e-12);  // cheapest-looking first
    last_cost = cost;
  }
}

}  // namespace

TEST(GraspSet, CylinderGetsEveryYawPitchHeightRollAndTop) {
  const SceneObject can = cylinder(0.034, 0.10);
  const GraspSetParams p;
  const auto grasps = sampleGrasps(can, p);
  // 13 yaws x 4 pitches x 3 heights x 2 rolls, and 12 top headings (-90 and +90 deg are the same
  // pair of top grasps) x 2 rolls.
  ASSERT_EQ(grasps.size(), 13u * 4 * 3 * 2 + 12 * 2);
  expectWellFormed(grasps, can);
  EXPECT_NEAR(grasps[0].approach_yaw, 0.0, 1e-12);
  EXPECT_NEAR(grasps[0].pitch, 0.0, 1e-12);
  EXPECT_NEAR(grasps[0].width, 0.068, 1e-12);
  EXPECT_NEAR(grasps[0].grasp_in_cabinet.translation().z(), 0.05, 1e-12);
  EXPECT_GT(grasps[0].grasp_in_cabinet.linear().col(0).z(), 0.99);   // roll 0: camera up
  EXPECT_LT(grasps[1].grasp_in_cabinet.linear().col(0).z(), -0.99);  // roll pi: camera down
  std::set<long> pitches, yaws;
  int top = 0;
  for (const auto& g : grasps) {
    pitches.insert(std::lround(g.pitch / kDeg));
    yaws.insert(std::lround(g.approach_yaw / kDeg));
    top += g.kind == GraspKind::kTop;
  }
  EXPECT_EQ(pitches, (std::set<long>{0, 20, 40, 60, 90}));
  EXPECT_EQ(yaws.size(), 13u);
  EXPECT_EQ(*yaws.begin(), -90);
  EXPECT_EQ(*yaws.rbegin(), 90);
  EXPECT_EQ(top, 24);
}

TEST(GraspSet, A76mmCanFitsTheJaws) {
  const SceneObject chips = cylinder(0.038, 0.25);
  const auto grasps = sampleGrasps(chips);
  ASSERT_FALSE(grasps.empty());
  EXPECT_NEAR(grasps[0].width, 0.076, 1e-12);
  EXPECT_TRUE(jawsHold(chips, grasps[0].grasp_in_cabinet).holds);
}

TEST(GraspSet, TooWideGivesNone) {
  EXPECT_TRUE(sampleGrasps(cylinder(0.051, 0.14)).empty());  // master chef can: 0.102 m
  EXPECT_TRUE(sampleGrasps(cylinder(0.043, 0.033)).empty());  // tuna can: 0.086 m
  EXPECT_TRUE(sampleGrasps(box(0.16, 0.21, 0.06, 0.3)).empty());
}

TEST(GraspSet, BoxIsGrippedAcrossEitherPairOfFaces) {
  // 0.07 x 0.06: the jaws fit across both pairs of faces.
  const SceneObject b = box(0.07, 0.06, 0.19, 0.0);
  const auto grasps = sampleGrasps(b);
  expectWellFormed(grasps, b);
  std::set<long> widths;
  for (const auto& g : grasps) widths.insert(std::lround(g.width * 1000));
  EXPECT_TRUE(widths.count(60) && widths.count(70));
}

TEST(GraspSet, WideSideTowardsTheOpeningIsGrippedFromTheSideOrAbove) {
  // A mustard bottle turned so that its wide side (0.095) faces the opening: jaws closing across
  // the cabinet meet the wide side. Approaches at +-90 deg and top grasps close across its narrow
  // side (0.06); the straight-in approach (yaw 0) is not offered.
  const SceneObject b = box(0.095, 0.06, 0.19, M_PI / 2);
  const auto grasps = sampleGrasps(b);
  ASSERT_FALSE(grasps.empty());
  expectWellFormed(grasps, b);
  bool side90 = false, top = false;
  for (const auto& g : grasps) {
    EXPECT_GT(std::abs(g.approach_yaw), 30 * kDeg);  // near-straight yaws meet the wide side
    side90 = side90 || (g.kind == GraspKind::kSide && std::abs(std::abs(g.approach_yaw) - M_PI / 2) < 1e-9);
    top = top || g.kind == GraspKind::kTop;
    if (std::abs(std::abs(g.approach_yaw) - M_PI / 2) < 1e-9) {
      EXPECT_NEAR(g.width, 0.06, 1e-9);
    }
  }
  EXPECT_TRUE(side90);
  EXPECT_TRUE(top);
}

TEST(GraspSet, BoxFaceNormalsAreSampledExactly) {
  const SceneObject turned = box(0.095, 0.06, 0.19, 33.0 * kDeg);
  const auto g = sampleGrasps(turned);
  ASSERT_FALSE(g.empty());
  expectWellFormed(g, turned);
  bool exact = false;
  for (const auto& c : g) exact = exact || (std::abs(c.approach_yaw - 33.0 * kDeg) < 1e-9 && std::abs(c.width - 0.06) < 1e-9);
  EXPECT_TRUE(exact);
}

TEST(GraspSet, HeightsRespectMinimumAndObject) {
  GraspSetParams p;
  p.height_fractions = {0.1, 0.5, 0.9};
  p.pitches = {0.0};
  p.top = false;
  p.rolls = {0.0};
  const auto grasps = sampleGrasps(cylinder(0.03, 0.10), p);
  ASSERT_EQ(grasps.size(), 13u * 3);
  EXPECT_NEAR(grasps[0].grasp_in_cabinet.translation().z(), p.min_height, 1e-12);  // 0.01 raised to 0.03
  EXPECT_NEAR(grasps[1].grasp_in_cabinet.translation().z(), 0.05, 1e-12);
  EXPECT_NEAR(grasps[2].grasp_in_cabinet.translation().z(), 0.09, 1e-12);
  // An object lower than the minimum side-grasp height has top grasps only.
  for (const auto& g : sampleGrasps(cylinder(0.03, 0.028))) EXPECT_EQ(g.kind, GraspKind::kTop);
}

TEST(GraspSet, BadInputGivesNone) {
  SceneObject bad = cylinder(0.03, 0.1);
  bad.size.z() = -0.1;
  EXPECT_TRUE(sampleGrasps(bad).empty());
  bad.size.z() = std::nan("");
  EXPECT_TRUE(sampleGrasps(bad).empty());
}

TEST(Jaws, HoldRuleNamesWhatIsWrong) {
  const SceneObject can = cylinder(0.034, 0.10);
  Eigen::Isometry3d g = sampleGrasps(can)[0].grasp_in_cabinet;
  EXPECT_TRUE(jawsHold(can, g).holds);
  // Backed off along the approach until the pads no longer overlap the can.
  Eigen::Isometry3d far = g;
  far.translation() -= 0.09 * g.linear().col(2);
  const JawVerdict v = jawsHold(can, far);
  EXPECT_FALSE(v.holds);
  EXPECT_NE(v.why.find("not between the jaws"), std::string::npos) << v.why;
  // Rolled a quarter turn the jaws close along the can's axis.
  const Eigen::Isometry3d rolled = g * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  EXPECT_NE(jawsHold(can, rolled).why.find("along its axis"), std::string::npos);
  // A can too wide: the message gives both widths.
  const SceneObject wide = cylinder(0.051, 0.14);
  const JawVerdict w = jawsHold(wide, g);
  EXPECT_FALSE(w.holds);
  EXPECT_NE(w.why.find("102 mm"), std::string::npos) << w.why;
  EXPECT_NE(w.why.find("77 mm"), std::string::npos) << w.why;
  // A long box gripped across its narrow side near its near end still holds (pads overlap 3 cm).
  SceneObject cracker = box(0.16, 0.06, 0.21, 0.0);
  cracker.pose = {0.4, 0.0, 0.0};
  Eigen::Isometry3d near_end = Eigen::Isometry3d::Identity();
  near_end.linear() << 0, 0, 1, 0, -1, 0, 1, 0, 0;  // x up, closing -y, approach +x
  near_end.translation() = Eigen::Vector3d(0.4 - 0.08 + 0.03, 0.0, 0.1);
  EXPECT_TRUE(jawsHold(cracker, near_end).holds) << jawsHold(cracker, near_end).why;
}
