// The box prior (primitive_fit.h BoxPrior): a box seen from one face only gets a depth behind the
// face, stopped by known-free space; a second face seen replaces the guess by the true size.
#include <gtest/gtest.h>

#include <cmath>

#include "octomap_fusion/fusion.h"
#include "octomap_fusion/primitive_fit.h"
#include "synthetic_camera.h"

using namespace octomap_fusion;
using retrieval_core::CellState;
using retrieval_core::Scene;
using retrieval_core::SceneObject;
using retrieval_core::ShapeType;

namespace {

// The default scene's mustard bottle alone: front face (x = 0.3525) 0.06 wide, 0.095 deep.
constexpr double kFaceX = 0.40 - 0.0475, kDepth = 0.095, kWidth = 0.06, kHeight = 0.19;

Scene mustard() {
  Scene s;
  s.cabinet.depth = 0.6;
  s.cabinet.width = 0.9;
  s.cabinet.height = 0.4;
  SceneObject box;
  box.name = "mustard_0";
  box.cls = "mustard_bottle";
  box.shape = ShapeType::kBox;
  box.size = {kDepth, kWidth, kHeight};
  box.pose = {0.40, 0.02, 0.0};
  s.objects = {box};
  return s;
}

// Straight at the front face from below its top: nothing but that face of the box is seen.
const Eigen::Isometry3d kFront = octomap_fusion_test::lookAt({-0.15, 0.02, 0.12}, {0.40, 0.02, 0.12});
// From the +y side of the opening: the front and the +y faces.
const Eigen::Isometry3d kSide = octomap_fusion_test::lookAt({-0.10, 0.32, 0.12}, {0.40, 0.02, 0.10});

Fusion fusionFor(const Scene& s) {
  Fusion f(s.cabinet, {});
  f.setLabelTable({{1, {"mustard_0", "mustard_bottle"}}});
  f.setClassShapes({{"mustard_bottle", ShapeType::kBox}});
  return f;
}

// The box's x extent (yaw 0 up to quarter turns: the face normal is x).
void xExtent(const SceneObject& m, double& lo, double& hi) {
  const bool swapped = std::abs(std::remainder(m.pose.yaw, M_PI)) > M_PI / 4;
  const double sx = swapped ? m.size.y() : m.size.x();
  lo = m.pose.x - 0.5 * sx;
  hi = m.pose.x + 0.5 * sx;
}

std::vector<Eigen::Vector3f> frontPoints(const Scene& s) {
  Fusion f = fusionFor(s);
  EXPECT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
  return *f.tracker().points(1);
}

}  // namespace

TEST(BoxPrior, OneFaceSeenGetsADepthBehindTheFaceWithinThePrior) {
  const Scene s = mustard();
  Fusion f = fusionFor(s);
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
  const auto* pts = f.tracker().points(1);
  ASSERT_NE(pts, nullptr);
  // The case: the points alone span no depth.
  for (const auto& p : *pts) EXPECT_NEAR(p.x(), kFaceX, 0.003);
  const auto* e = f.tracker().find(1);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->model.shape, ShapeType::kBox);
  double lo = 0, hi = 0;
  xExtent(e->model, lo, hi);
  EXPECT_NEAR(lo, kFaceX, 0.003);           // the box starts at the visible face ...
  EXPECT_GT(hi - lo, 0.04);                 // ... and goes behind it
  EXPECT_LE(hi - lo, kWidth + 0.005);       // by no more than the square-footprint prior
  EXPECT_GT(e->model.pose.x, kFaceX + 0.02);  // centre inside the object, not on the face
  EXPECT_NEAR(e->model.pose.y, 0.02, 0.005);
  EXPECT_NEAR(e->model.height(), kHeight, 0.01);
  // The footprint holds the true visible face.
  for (double y = 0.02 - 0.5 * kWidth + 0.003; y <= 0.02 + 0.5 * kWidth - 0.003; y += 0.005)
    EXPECT_TRUE(e->model.footprintContains(kFaceX + 0.001, y, 0.002)) << y;
  // It is reported and its cells are in the map's object cells.
  ASSERT_EQ(f.map().objects.size(), 1u);
  EXPECT_GT(f.map().objectCells(f.map().objects[0].model).size(), 100u);
}

TEST(BoxPrior, WithoutSensorsOrWithSensorsOnBothSidesThereIsNoGuess) {
  const std::vector<Eigen::Vector3f> pts = frontPoints(mustard());
  ASSERT_GT(pts.size(), 100u);
  EXPECT_FALSE(fitBox(pts).valid);  // a zero-depth face is no box by itself
  BoxPrior none;
  EXPECT_FALSE(fitBox(pts, &none).valid);  // no sensor: no side to grow away from
  BoxPrior both;
  both.sensors = {Eigen::Vector3f(-0.15f, 0.02f, 0.12f), Eigen::Vector3f(0.55f, 0.02f, 0.12f)};
  EXPECT_FALSE(fitBox(pts, &both).valid);  // seen from behind too: it is that thin
  BoxPrior front;
  front.sensors = {Eigen::Vector3f(-0.15f, 0.02f, 0.12f)};
  front.min_extent = 0.0;  // the prior switched off
  EXPECT_FALSE(fitBox(pts, &front).valid);
  front.min_extent = 0.02;
  front.max_depth = 0.03;  // the clamp
  const PrimitiveFit fit = fitBox(pts, &front);
  ASSERT_TRUE(fit.valid);
  double lo = 0, hi = 0;
  xExtent(fit.model, lo, hi);
  EXPECT_NEAR(hi - lo, 0.03, 0.002);
  EXPECT_NEAR(fit.prior_depth, hi - lo, 0.002);
  // The cylinder path takes no prior.
  const PrimitiveFit cyl = fitPrimitive(pts, ShapeType::kCylinder, &front);
  const PrimitiveFit plain = fitCylinder(pts);
  EXPECT_EQ(cyl.valid, plain.valid);
  EXPECT_EQ(cyl.model.size, plain.model.size);
}

TEST(BoxPrior, KnownFreeSpaceBehindTheFaceStopsTheGuess) {
  const std::vector<Eigen::Vector3f> pts = frontPoints(mustard());
  BoxPrior p;
  p.sensors = {Eigen::Vector3f(-0.15f, 0.02f, 0.12f)};
  const double wall = 0.38;  // known free from here on
  p.excluded = [wall](const Eigen::Vector3d& q) { return q.x() >= wall; };
  const PrimitiveFit fit = fitBox(pts, &p);
  ASSERT_TRUE(fit.valid);
  double lo = 0, hi = 0;
  xExtent(fit.model, lo, hi);
  EXPECT_NEAR(lo, kFaceX, 0.003);
  EXPECT_LE(hi, wall);
  EXPECT_GT(hi, wall - p.cell);  // up to the last non-free sample, not short of it
  // Free space right behind the face: the face stays as thin as the points (nothing guessed).
  p.excluded = [](const Eigen::Vector3d& q) { return q.x() > kFaceX + 0.001; };
  const PrimitiveFit thin = fitBox(pts, &p);
  EXPECT_EQ(thin.prior_depth, 0.0);
}

TEST(BoxPrior, TheTrackerStopsAtFreeCellsOfTheMapAlsoLaterOnes) {
  const Scene s = mustard();
  retrieval_core::WorldModel map(s.cabinet, 0.01);
  ObjectTracker t;
  t.setClassShapes({{"unknown", ShapeType::kBox}});
  const FilteredCloud front = filterCloud(octomap_fusion_test::render(s, kFront), kFront, s.cabinet, {});
  t.update(front, &map);
  double lo = 0, hi = 0;
  xExtent(t.find(1)->model, lo, hi);
  EXPECT_NEAR(hi - lo, kWidth, 0.006);  // nothing known behind: the full prior
  // Cells from x = 0.39 on become known free (say another view saw through there); a scan that
  // does not see the object still cuts its guessed depth short.
  for (uint32_t c = 0; c < map.grid().size(); ++c) {
    const int i = static_cast<int>(c % static_cast<uint32_t>(map.grid().nx));
    if (map.grid().centre(i, 0, 0).x() > 0.39) map.setState(c, CellState::kFree);
  }
  FilteredCloud other;
  other.origin = front.origin;
  other.has_labels = true;
  t.update(other, &map);
  xExtent(t.find(1)->model, lo, hi);
  EXPECT_NEAR(lo, kFaceX, 0.003);
  EXPECT_LE(hi, 0.39);
  EXPECT_GT(hi, 0.37);
}

TEST(BoxPrior, TwoFacesSeenGiveTheTrueSize) {
  const Scene s = mustard();
  Fusion f = fusionFor(s);
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kSide), kSide).accepted);
  const auto* e = f.tracker().find(1);
  ASSERT_NE(e, nullptr);
  const bool swapped = std::abs(std::remainder(e->model.pose.yaw, M_PI)) > M_PI / 4;
  EXPECT_NEAR(swapped ? e->model.size.y() : e->model.size.x(), kDepth, 0.01);
  EXPECT_NEAR(swapped ? e->model.size.x() : e->model.size.y(), kWidth, 0.01);
  EXPECT_NEAR(e->model.height(), kHeight, 0.01);
  EXPECT_NEAR(e->model.pose.x, 0.40, 0.01);
  EXPECT_NEAR(e->model.pose.y, 0.02, 0.01);
  EXPECT_LT(std::abs(std::remainder(e->model.pose.yaw, M_PI / 2)), 0.05);
  // The second view alone does the same: two faces need no prior.
  const std::vector<Eigen::Vector3f> side_pts = [&] {
    Fusion g = fusionFor(s);
    EXPECT_TRUE(g.insert(octomap_fusion_test::render(s, kSide), kSide).accepted);
    return *g.tracker().points(1);
  }();
  BoxPrior p;
  p.sensors = {kSide.translation().cast<float>()};
  const PrimitiveFit fit = fitBox(side_pts, &p);
  ASSERT_TRUE(fit.valid);
  EXPECT_EQ(fit.prior_depth, 0.0);
}
