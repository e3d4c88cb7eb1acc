#include <gtest/gtest.h>

#include "retrieval_core/scene_file.h"
#include "viewpoint_selection/viewpoint_selector.h"

using namespace viewpoint_selection;
using retrieval_core::Cabinet;
using retrieval_core::CameraIntrinsics;
using retrieval_core::CellState;
using retrieval_core::JointVector;
using retrieval_core::UR5eModel;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;

namespace {

Cabinet largeCabinet() {
  Cabinet c;
  c.depth = 0.8;
  c.width = 1.1;
  c.height = 0.55;
  return retrieval_core::defaultCabinetPlacement(c);
}

SelectorParams fastParams(uint64_t seed = 3) {
  SelectorParams p;
  p.sampler.candidates = 40;
  p.ray_cols = 32;
  p.ray_rows = 18;
  p.seed = seed;
  return p;
}

WorldModel freeMap(double resolution = 0.02) {
  WorldModel map(largeCabinet(), resolution);
  for (uint32_t c = 0; c < map.grid().size(); ++c) map.setState(c, CellState::kFree);
  return map;
}

// Cells whose centres lie in an axis-aligned box.
VoxelSet boxCells(const WorldModel& map, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::vector<uint32_t> out;
  for (uint32_t c = 0; c < map.grid().size(); ++c) {
    const Eigen::Vector3d p = map.grid().centre(c);
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) out.push_back(c);
  }
  return VoxelSet(out);
}

// A free map but for a box of unobserved cells low in the cabinet's right half, the region to sense.
struct UnobservedBox {
  WorldModel map = freeMap();
  VoxelSet region = boxCells(map, {0.45, -0.15, 0.0}, {0.6, 0.0, 0.12});
  UnobservedBox() {
    for (uint32_t c : region.cells()) map.setState(c, CellState::kUnobserved);
  }
};

// Every returned candidate is an IK solution within the limits that puts the camera where claimed,
// with the arm clear of walls, occupied and unobserved cells.
void expectFeasible(const UR5eModel& model, const WorldModel& map, const std::vector<Viewpoint>& candidates) {
  const ArmCollisionChecker checker(model, 0.01);
  for (const Viewpoint& v : candidates) {
    EXPECT_TRUE(model.withinLimits(v.joints));
    const Eigen::Isometry3d cam = model.forward(v.joints) * model.tool0ToCameraOptical();
    EXPECT_LT((cam.translation() - v.camera_in_base.translation()).norm(), 1e-6);
    EXPECT_TRUE(cam.linear().isApprox(v.camera_in_base.linear(), 1e-6));
    EXPECT_TRUE((map.cabinet().pose() * v.camera_in_cabinet).isApprox(v.camera_in_base, 1e-9));
    EXPECT_TRUE(checker.isFree(map, v.joints));
  }
}

}  // namespace

TEST(Selector, BestRegionViewLooksAtTheRegionAndItsGainIsTheCountOfReachedCells) {
  const UR5eModel model;
  const UnobservedBox box;
  const WorldModel& map = box.map;
  const VoxelSet& region = box.region;
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), fastParams());
  const Selection s = selector.selectRegion(map, region, model.homeConfiguration());
  ASSERT_TRUE(s.ok) << s.message;
  // The focus is the region's centroid, inside its box.
  EXPECT_TRUE((s.best.focus.array() >= Eigen::Array3d(0.45, -0.15, 0.0)).all());
  EXPECT_TRUE((s.best.focus.array() <= Eigen::Array3d(0.6, 0.0, 0.12)).all());
  // It is near the image centre: within 15 degrees of the optical axis (the aim is perturbed by a few cm).
  const Eigen::Vector3d o = s.best.camera_in_cabinet.translation(), z = s.best.camera_in_cabinet.linear().col(2);
  EXPECT_GT(z.dot((s.best.focus - o).normalized()), std::cos(15.0 * M_PI / 180.0));
  // Gain = number of region cells its rays reach; it is the best of all candidates.
  const VoxelSet reached = selector.scorer().reachedCells(map, s.best.camera_in_cabinet, &region);
  EXPECT_EQ(s.best.gain, static_cast<double>(reached.size()));
  EXPECT_GT(s.best.gain, 0.3 * region.size());
  for (const Viewpoint& v : s.candidates) EXPECT_LE(v.gain, s.best.gain);
  expectFeasible(model, map, s.candidates);
}

TEST(Selector, ARegionHiddenBehindAnOccupiedWallIsReportedAsNotGainable) {
  const UR5eModel model;
  WorldModel map = freeMap();
  // A wall across the whole cabinet at x = 0.40..0.44, the region behind it.
  const VoxelSet wall = boxCells(map, {0.40, -1, -1}, {0.44, 1, 1});
  for (uint32_t c : wall.cells()) map.setState(c, CellState::kOccupied);
  const VoxelSet region = boxCells(map, {0.5, -0.3, 0.0}, {0.7, 0.3, 0.3});
  for (uint32_t c : region.cells()) map.setState(c, CellState::kUnobserved);
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), fastParams());
  const Selection s = selector.selectRegion(map, region, model.homeConfiguration());
  EXPECT_FALSE(s.ok);
  ASSERT_FALSE(s.candidates.empty());
  for (const Viewpoint& v : s.candidates) EXPECT_EQ(v.gain, 0.0);
  EXPECT_NE(s.message.find("no reachable view gains anything"), std::string::npos) << s.message;
}

TEST(Selector, UnreachableCabinetGivesNoCandidateAndSaysSo) {
  const UR5eModel model;
  Cabinet far = largeCabinet();
  far.x = 3.0;  // beyond the UR5e's 0.85 m reach
  WorldModel map(far, 0.02);
  SelectorParams p = fastParams();
  p.sampler.max_attempts = 200;
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), p);
  const Selection s = selector.selectCoverage(map, model.homeConfiguration());
  EXPECT_FALSE(s.ok);
  EXPECT_TRUE(s.candidates.empty());
  EXPECT_NE(s.message.find("no reachable"), std::string::npos);
  // A pose 2 m away from the base is refused by the feasibility test on its own.
  Viewpoint v;
  EXPECT_FALSE(selector.sampler().feasible(freeMap(), lookAt({2.0, 0, 0.2}, {2.5, 0, 0.1}), model.homeConfiguration(), &v));
}

TEST(Selector, CandidatesAreReachableAndNeverInsideUnobservedSpace) {
  const UR5eModel model;
  // A fresh map: all unobserved, so the arm must stay out of the cabinet entirely.
  WorldModel map(largeCabinet(), 0.02);
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), fastParams());
  const Selection s = selector.selectCoverage(map, model.homeConfiguration());
  ASSERT_TRUE(s.ok) << s.message;
  ASSERT_GE(s.candidates.size(), 20u);
  expectFeasible(model, map, s.candidates);
  for (const Viewpoint& v : s.candidates) EXPECT_LT(v.camera_in_cabinet.translation().x(), 0.0);
  // Once the cabinet is known free, candidates inside it appear.
  const WorldModel known = freeMap();
  const Selection inside = selector.selectRegion(known, VoxelSet(), model.homeConfiguration());
  EXPECT_FALSE(inside.ok);  // empty region: nothing to gain
  WorldModel almost = known;
  const VoxelSet back = boxCells(almost, {0.6, -0.5, 0}, {0.8, 0.5, 0.55});
  for (uint32_t c : back.cells()) almost.setState(c, CellState::kUnobserved);
  const Selection deep = selector.selectRegion(almost, back, model.homeConfiguration());
  ASSERT_TRUE(deep.ok) << deep.message;
  expectFeasible(model, almost, deep.candidates);
  size_t in = 0;
  for (const Viewpoint& v : deep.candidates) in += v.camera_in_cabinet.translation().x() > 0.0;
  EXPECT_GT(in, 0u);
}

TEST(Selector, CollisionCheckerRefusesTheArmInsideAnOccupiedBlock) {
  const UR5eModel model;
  WorldModel map = freeMap();
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), fastParams());
  const Eigen::Isometry3d cam = lookAt({0.15, 0.0, 0.25}, {0.5, 0.0, 0.2});
  Viewpoint v;
  ASSERT_TRUE(selector.sampler().feasible(map, cam, model.homeConfiguration(), &v));
  const ArmCollisionChecker checker(model, 0.01);
  EXPECT_TRUE(checker.isFree(map, v.joints));
  // Occupy the cells around the wrist: the same configuration now collides.
  const Eigen::Vector3d wrist = map.cabinet().pose().inverse() * model.forward(v.joints).translation();
  const VoxelSet block = boxCells(map, wrist.array() - 0.03, wrist.array() + 0.03);
  ASSERT_FALSE(block.empty());
  for (uint32_t c : block.cells()) map.setState(c, CellState::kOccupied);
  EXPECT_FALSE(checker.isFree(map, v.joints));
  EXPECT_FALSE(selector.sampler().feasible(map, cam, model.homeConfiguration(), &v));
}

TEST(Selector, SameSeedSameAnswerAcrossThreadCounts) {
  const UR5eModel model;
  WorldModel map(largeCabinet(), 0.02);
  SelectorParams one = fastParams(11), two = fastParams(11);
  one.sampler.threads = 1;
  ViewpointSelector a(model, CameraIntrinsics::wristCamera(), one), b(model, CameraIntrinsics::wristCamera(), two);
  const Selection sa = a.selectCoverage(map, model.homeConfiguration());
  const Selection sb = b.selectCoverage(map, model.homeConfiguration());
  ASSERT_TRUE(sa.ok && sb.ok);
  ASSERT_EQ(sa.candidates.size(), sb.candidates.size());
  for (size_t i = 0; i < sa.candidates.size(); ++i) {
    EXPECT_TRUE(sa.candidates[i].camera_in_base.isApprox(sb.candidates[i].camera_in_base));
    EXPECT_EQ(sa.candidates[i].joints, sb.candidates[i].joints);
    EXPECT_EQ(sa.candidates[i].gain, sb.candidates[i].gain);
  }
}

TEST(Selector, BadParametersAndBadRegionsAreRefusedClearly) {
  const UR5eModel model;
  SelectorParams p = fastParams();
  p.ray_cols = 0;
  EXPECT_THROW(ViewpointSelector(model, CameraIntrinsics::wristCamera(), p), std::invalid_argument);
  p = fastParams();
  p.sampler.candidates = 0;
  EXPECT_THROW(ViewpointSelector(model, CameraIntrinsics::wristCamera(), p), std::invalid_argument);
  p = fastParams();
  p.refused_radius = -0.1;
  EXPECT_THROW(ViewpointSelector(model, CameraIntrinsics::wristCamera(), p), std::invalid_argument);
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), fastParams());
  const WorldModel map(largeCabinet(), 0.02);
  const Selection s = selector.selectRegion(map, VoxelSet({static_cast<uint32_t>(map.grid().size())}), model.homeConfiguration());
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.message.find("outside the map grid"), std::string::npos);
  const Selection full = selector.selectCoverage(freeMap(), model.homeConfiguration());
  EXPECT_FALSE(full.ok);
  EXPECT_NE(full.message.find("fully observed"), std::string::npos);
}

// Refinement adds the best candidates' neighbours to the random ones: the random candidates stay
// what they were (the same stream, drawn first), the chosen view is never worse than the best of
// them, the neighbours are feasible and inside the sampling box, and over a few seeds they do find
// better views than the random candidates alone.
TEST(Selector, RefinementKeepsTheRandomCandidatesAndFindsBetterViewsNearTheBest) {
  const UR5eModel model;
  const UnobservedBox box;
  const WorldModel& map = box.map;
  const VoxelSet& region = box.region;
  int improved = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    SelectorParams plain = fastParams(seed), refined = fastParams(seed);
    plain.refine_best = 0;
    refined.sampler.x_max = 0.2;  // the box the neighbours must keep to
    plain.sampler.x_max = 0.2;
    ViewpointSelector a(model, CameraIntrinsics::wristCamera(), plain), b(model, CameraIntrinsics::wristCamera(), refined);
    const Selection sa = a.selectRegion(map, region, model.homeConfiguration());
    const Selection sb = b.selectRegion(map, region, model.homeConfiguration());
    ASSERT_TRUE(sa.ok && sb.ok) << sa.message << " / " << sb.message;
    ASSERT_GT(sb.candidates.size(), sa.candidates.size()) << "seed " << seed << ": no neighbour was feasible";
    for (size_t i = 0; i < sa.candidates.size(); ++i) {
      EXPECT_TRUE(sa.candidates[i].camera_in_cabinet.isApprox(sb.candidates[i].camera_in_cabinet));
      EXPECT_EQ(sa.candidates[i].gain, sb.candidates[i].gain);
    }
    EXPECT_GE(sb.best.gain, sa.best.gain);
    improved += sb.best.gain > sa.best.gain;
    const std::vector<Viewpoint> added(sb.candidates.begin() + sa.candidates.size(), sb.candidates.end());
    expectFeasible(model, map, added);
    for (const Viewpoint& v : added) EXPECT_LE(v.camera_in_cabinet.translation().x(), 0.2);
  }
  EXPECT_GE(improved, 3) << "of 12 seeds";
}

// A refused view takes its neighbourhood with it: on the same map and stream, the selection after
// the refusal offers no candidate within refused_radius of the refused camera (nor the refinement
// round the best), where without it the best view and its neighbours were there.
TEST(Selector, NoCandidateNearARefusedViewIsOfferedAgain) {
  const UR5eModel model;
  const UnobservedBox box;
  const WorldModel& map = box.map;
  const VoxelSet& region = box.region;
  ViewpointSelector selector(model, CameraIntrinsics::wristCamera(), fastParams());
  const Selection first = selector.selectRegion(map, region, model.homeConfiguration());
  ASSERT_TRUE(first.ok) << first.message;
  const Eigen::Vector3d refused = first.best.camera_in_cabinet.translation();
  const double radius = selector.params().refused_radius;
  auto within = [&](const Selection& s) {
    int n = 0;
    for (const Viewpoint& v : s.candidates) n += (v.camera_in_cabinet.translation() - refused).norm() < radius;
    return n;
  };
  ASSERT_GE(within(first), 2) << "the best view and at least one neighbour lie within the radius";

  selector.refuse(first.best);
  selector.reseed(fastParams().seed);  // the same stream as the first selection
  const Selection again = selector.selectRegion(map, region, model.homeConfiguration());
  ASSERT_TRUE(again.ok) << again.message;
  EXPECT_EQ(within(again), 0);
  EXPECT_GE((again.best.camera_in_cabinet.translation() - refused).norm(), radius);

  // The nodelet replaces the list per request: an empty list offers the neighbourhood again.
  selector.setRefused({});
  selector.reseed(fastParams().seed);
  const Selection restored = selector.selectRegion(map, region, model.homeConfiguration());
  ASSERT_TRUE(restored.ok);
  EXPECT_TRUE(restored.best.camera_in_cabinet.isApprox(first.best.camera_in_cabinet));
}
