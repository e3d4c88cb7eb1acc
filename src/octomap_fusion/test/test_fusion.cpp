// The fusion core end to end: scans in, map and objects out; rearrangement; bad input refused with
// the map intact; octree export.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "octomap_fusion/fusion.h"
#include "octomap_fusion/octree_export.h"
#include "synthetic_camera.h"

using namespace octomap_fusion;
using retrieval_core::CellState;
using retrieval_core::Scene;

namespace {

Scene scene() {
  Scene s = octomap_fusion_test::benchScene(false);
  return s;
}

const Eigen::Isometry3d kFront = octomap_fusion_test::lookAt({-0.15, 0.0, 0.35}, {0.35, 0.0, 0.05});

Fusion fused(const Scene& s) {
  Fusion f(s.cabinet, {});
  std::map<uint32_t, LabelInfo> table;
  for (size_t i = 0; i < s.objects.size(); ++i) table[Scene::labelOf(i)] = {s.objects[i].name, s.objects[i].cls};
  f.setLabelTable(table);
  return f;
}

// Snapshot of everything a refused message must leave alone.
struct Snapshot {
  std::vector<uint8_t> states;
  size_t objects, scans;
  explicit Snapshot(const Fusion& f) : objects(f.map().objects.size()), scans(f.scans()) {
    for (uint32_t c = 0; c < f.map().grid().size(); ++c) states.push_back(static_cast<uint8_t>(f.map().state(c)));
  }
  bool operator==(const Snapshot& o) const { return states == o.states && objects == o.objects && scans == o.scans; }
};

size_t occupiedIn(const Fusion& f, const retrieval_core::SceneObject& o) {
  return f.map().cellsInState(CellState::kOccupied, f.map().objectCells(o)).size();
}

}  // namespace

TEST(Fusion, OneViewMapsObjectsAndCoverageGrowsWithASecond) {
  const Scene s = scene();
  Fusion f = fused(s);
  const InsertReport r = f.insert(octomap_fusion_test::render(s, kFront), kFront);
  ASSERT_TRUE(r.accepted) << r.error;
  const double c1 = f.map().coverage();
  EXPECT_GT(c1, 0.2);
  EXPECT_GE(f.map().objects.size(), 4u);
  for (const auto& e : f.map().objects) {
    const auto& truth = s.objects[e.label - 1];
    EXPECT_EQ(e.model.cls, truth.cls);
    EXPECT_LT(std::hypot(e.model.pose.x - truth.pose.x, e.model.pose.y - truth.pose.y), 0.02) << truth.name;
  }
  const Eigen::Isometry3d side = octomap_fusion_test::lookAt({-0.1, 0.4, 0.3}, {0.35, -0.1, 0.05});
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, side), side).accepted);
  EXPECT_GT(f.map().coverage(), c1 + 0.02);
}

TEST(Fusion, TheCloudsOwnSensorPoseGivesTheSameMap) {
  Scene s = scene();
  s.cabinet.x = 0.3, s.cabinet.y = -0.1, s.cabinet.z = 0.05, s.cabinet.yaw = 0.2;  // not at the base origin
  Fusion a = fused(s), b = fused(s);
  const retrieval_core::LabelledCloud cloud = octomap_fusion_test::render(s, kFront);  // sets sensor_in_base
  ASSERT_TRUE(a.insert(cloud, kFront).accepted);
  ASSERT_TRUE(b.insert(cloud).accepted);
  EXPECT_TRUE(Snapshot(a) == Snapshot(b));
  EXPECT_GT(a.map().coverage(), 0.2);
}

TEST(Fusion, PickAndPlaceLeavesNoGhost) {
  Scene s = scene();
  Fusion f = fused(s);
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
  const int label = 1;  // can_1
  const retrieval_core::SceneObject before = f.tracker().find(label)->model;
  ASSERT_GT(occupiedIn(f, before), 10u);

  ASSERT_TRUE(f.objectPicked(label));
  EXPECT_EQ(occupiedIn(f, before), 0u);
  EXPECT_EQ(f.map().cellsInState(CellState::kFree, f.map().objectCells(before)).size(), 0u);  // unknown, not free
  for (const auto& e : f.map().objects) EXPECT_NE(e.label, label);  // held: not in the scene

  const retrieval_core::Pose2D place{0.15, 0.25, 0.0};
  ASSERT_TRUE(f.objectPlaced(label, place));
  const retrieval_core::ObjectEstimate* moved = f.tracker().find(label);
  EXPECT_NEAR(moved->model.pose.x, 0.15, 1e-9);
  EXPECT_GT(occupiedIn(f, moved->model), 10u);
  EXPECT_EQ(occupiedIn(f, before), 0u);
  for (const auto& p : *f.tracker().points(label)) EXPECT_LT(std::hypot(p.x() - 0.15, p.y() - 0.25), 0.05);

  // The simulator moves the can too; a new view sees the old place empty and the can where it was put.
  s.objects[0].pose = place;
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
  EXPECT_EQ(occupiedIn(f, before), 0u);
  const auto& objs = f.map().objects;
  size_t seen = 0;
  for (const auto& e : objs)
    if (e.label == label) {
      ++seen;
      EXPECT_LT(std::hypot(e.model.pose.x - 0.15, e.model.pose.y - 0.25), 0.01);
    }
  EXPECT_EQ(seen, 1u);
}

TEST(Fusion, AHeldObjectSeenInTheGripperLeavesNoCells) {
  Scene s = scene();
  Fusion f = fused(s);
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
  ASSERT_TRUE(f.objectPicked(1));
  // The camera sees the can where it is being carried.
  s.objects[0].pose = {0.15, 0.25, 0.0};
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
  EXPECT_EQ(occupiedIn(f, s.objects[0]), 0u);
  for (const auto& e : f.map().objects) EXPECT_NE(e.label, 1);
  ASSERT_TRUE(f.objectPlaced(1, s.objects[0].pose));
  EXPECT_GT(occupiedIn(f, s.objects[0]), 10u);
}

TEST(Fusion, RearrangementRefusesBadRequests) {
  const Scene s = scene();
  Fusion f = fused(s);
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
  const Snapshot snap(f);
  std::string err;
  EXPECT_FALSE(f.objectPicked(42, &err));
  EXPECT_NE(err.find("42"), std::string::npos);
  EXPECT_FALSE(f.objectPlaced(1, {0.1, 0.1, 0.0}, &err));  // not picked
  ASSERT_TRUE(f.objectPicked(1));
  EXPECT_FALSE(f.objectPicked(1, &err));  // already held
  const Snapshot held(f);
  EXPECT_FALSE(f.objectPlaced(1, {std::nan(""), 0.1, 0.0}, &err));
  EXPECT_FALSE(f.objectPlaced(1, {2.0, 0.1, 0.0}, &err));
  EXPECT_NE(err.find("outside"), std::string::npos);
  EXPECT_TRUE(Snapshot(f) == held);
  EXPECT_FALSE(snap == held);
}

TEST(Fusion, BadCloudsAreRefusedOrFilteredAndTheMapStaysIntact) {
  const Scene s = scene();
  Fusion f = fused(s);
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
  const Snapshot snap(f);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();

  retrieval_core::LabelledCloud empty;
  InsertReport r = f.insert(empty, kFront);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.error, "empty cloud");

  retrieval_core::LabelledCloud all_bad;
  all_bad.points = {{nan, 0.f, 1.f}, {0.f, inf, 1.f}, {0.f, 0.f, -inf}};
  r = f.insert(all_bad, kFront);
  EXPECT_FALSE(r.accepted);
  EXPECT_EQ(r.filter.non_finite, 3u);

  retrieval_core::LabelledCloud mismatch = octomap_fusion_test::render(s, kFront);
  mismatch.labels.pop_back();
  EXPECT_FALSE(f.insert(mismatch, kFront).accepted);

  Eigen::Isometry3d bad_pose = kFront;
  bad_pose.translation().x() = nan;
  EXPECT_FALSE(f.insert(octomap_fusion_test::render(s, kFront), bad_pose).accepted);

  // Far away from the cabinet, every ray misses it.
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.translation() = Eigen::Vector3d(-5.0, 0.0, 0.0);
  retrieval_core::LabelledCloud backwards;
  backwards.points = {{0.f, 0.f, 0.5f}};  // looking away along +z of an identity pose: up
  EXPECT_FALSE(f.insert(backwards, away).accepted);
  EXPECT_TRUE(Snapshot(f) == snap);

  // Some NaN/inf among good points: filtered and counted, the rest used.
  retrieval_core::LabelledCloud mixed = octomap_fusion_test::render(s, kFront);
  const size_t good = mixed.points.size();
  mixed.points.push_back({nan, nan, nan});
  mixed.labels.push_back(1);
  mixed.points.push_back({inf, 0.f, 0.f});
  mixed.labels.push_back(1);
  r = f.insert(mixed, kFront);
  EXPECT_TRUE(r.accepted);
  EXPECT_EQ(r.filter.non_finite, 2u);
  EXPECT_EQ(r.filter.input, good + 2);
}

TEST(Fusion, NonsenseParametersAreRefusedWithAReason) {
  FusionParams p;
  EXPECT_EQ(validate(p), "");
  p.resolution = 0.0;
  EXPECT_NE(validate(p).find("resolution"), std::string::npos);
  p = {};
  p.occupancy.prob_hit = 0.3;
  EXPECT_NE(validate(p).find("hit"), std::string::npos);
  p = {};
  p.occupancy.clamping_thres_min = 0.99;
  EXPECT_NE(validate(p).find("sensor_model/min"), std::string::npos);
  p = {};
  p.insert.threads = 0;
  EXPECT_NE(validate(p).find("threads"), std::string::npos);
  p = {};
  p.tracker.target_seen_fraction = 1.5;
  EXPECT_NE(validate(p).find("target_seen_fraction"), std::string::npos);
  p = {};
  p.filter.max_range = 0.01;
  EXPECT_NE(validate(p).find("max_range"), std::string::npos);
  p.filter.max_range = -1.0;
  retrieval_core::Cabinet tiny;
  tiny.depth = 0.0;
  EXPECT_THROW(Fusion(tiny, p), std::invalid_argument);
  p.resolution = -1.0;
  EXPECT_THROW(Fusion(retrieval_core::Cabinet(), p), std::invalid_argument);
}

TEST(Fusion, ResetForgetsEverything) {
  const Scene s = scene();
  Fusion f = fused(s);
  ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
  f.reset();
  EXPECT_EQ(f.map().coverage(), 0.0);
  EXPECT_TRUE(f.map().objects.empty());
  EXPECT_EQ(f.tracker().find(1), nullptr);
}

// Also for widths of an odd number of cells (cell centres on octree cell borders) and of no whole
// number of cells (the grid off the octree's key lattice).
TEST(OctreeExport, RoundTripKeepsEveryObservedCell) {
  for (const double extra_width : {0.0, 0.05, 0.055}) {
    Scene s = scene();
    s.cabinet.width += extra_width;
    Fusion f = fused(s);
    ASSERT_TRUE(f.insert(octomap_fusion_test::render(s, kFront), kFront).accepted);
    const auto tree = toOcTree(f.map());
    const std::vector<int8_t> data = binaryData(*tree);
    std::stringstream ss(std::string(data.begin(), data.end()));
    octomap::OcTree back(f.map().grid().resolution);
    ASSERT_TRUE(back.readBinaryData(ss));
    const auto& g = f.map().grid();
    size_t differ = 0, observed = 0;
    for (uint32_t c = 0; c < g.size(); ++c) {
      const Eigen::Vector3d x = g.octreeCellCentre(c);
      const octomap::OcTreeNode* n = back.search(x.x(), x.y(), x.z());
      const CellState st = !n ? CellState::kUnobserved : back.isNodeOccupied(n) ? CellState::kOccupied : CellState::kFree;
      differ += st != f.map().state(c);
      observed += st != CellState::kUnobserved;
    }
    EXPECT_EQ(differ, 0u) << "width " << s.cabinet.width;
    EXPECT_GT(observed, g.size() / 10) << "width " << s.cabinet.width;
    // One octree leaf per observed cell: no two cells were folded into one.
    size_t leaves = 0;
    tree->expand();
    for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) ++leaves;
    EXPECT_EQ(leaves, observed) << "width " << s.cabinet.width;
  }
}
