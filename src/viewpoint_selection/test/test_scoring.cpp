#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <sstream>

#include "retrieval_core/random.h"
#include "viewpoint_selection/candidate_sampler.h"
#include "viewpoint_selection/ray_scorer.h"

using namespace viewpoint_selection;
using retrieval_core::Cabinet;
using retrieval_core::CameraIntrinsics;
using retrieval_core::CellState;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;

namespace {

Cabinet testCabinet() {
  Cabinet c;
  c.depth = 0.40;
  c.width = 0.48;  // 24 cells of 2 cm: grid origin on a multiple of the resolution (octree round trip)
  c.height = 0.30;
  return c;
}

// A map with every state: free front half, unobserved back, an occupied pillar, at 2 cm.
WorldModel mixedMap() {
  WorldModel map(testCabinet(), 0.02);
  const auto& g = map.grid();
  for (uint32_t c = 0; c < g.size(); ++c) {
    const Eigen::Vector3d p = g.centre(c);
    if (p.x() < 0.18) map.setState(c, CellState::kFree);
    if (std::abs(p.x() - 0.26) < 0.03 && std::abs(p.y() - 0.05) < 0.05) map.setState(c, CellState::kOccupied);
  }
  return map;
}

// Exact reference: every cell whose box the ray crosses (slab test), in order of entry, stopping
// after the first occupied one; no DDA involved. Valid for rays that enter through the opening.
VoxelSet bruteForceReached(const WorldModel& map, const Eigen::Isometry3d& camera, const RayScorer& scorer,
                           const VoxelSet* region) {
  const auto& g = map.grid();
  std::vector<uint32_t> reached;
  for (const Eigen::Vector3d& d0 : scorer.directions()) {
    const Eigen::Vector3d d = camera.linear() * d0, o = camera.translation();
    std::vector<std::pair<double, uint32_t>> hits;
    for (uint32_t c = 0; c < g.size(); ++c) {
      const Eigen::Vector3i ijk = g.cell(c);
      const Eigen::Vector3d lo = g.origin + g.resolution * ijk.cast<double>();
      double tn = 0.0, tf = scorer.maxRange();
      for (int a = 0; a < 3; ++a) {
        double t1 = (lo[a] - o[a]) / d[a], t2 = (lo[a] + g.resolution - o[a]) / d[a];
        if (t1 > t2) std::swap(t1, t2);
        tn = std::max(tn, t1);
        tf = std::min(tf, t2);
      }
      if (tn < tf) hits.push_back({tn, c});
    }
    std::sort(hits.begin(), hits.end());
    for (const auto& h : hits) {
      const CellState s = map.state(h.second);
      if (s == CellState::kOccupied) break;
      if (s == CellState::kUnobserved && (region == nullptr || region->contains(h.second))) reached.push_back(h.second);
    }
  }
  return VoxelSet(reached);
}

}  // namespace

TEST(GridEntry, OnlyTheOpeningAdmitsRaysFromOutside) {
  const auto g = retrieval_core::CabinetGrid::forCabinet(testCabinet(), 0.02);
  EXPECT_NEAR(gridEntry(g, {-0.2, 0.0, 0.15}, {1, 0, 0}), 0.2, 1e-9);
  EXPECT_EQ(gridEntry(g, {0.1, 0.0, 0.1}, {0, 0, 1}), 0.0);                            // inside
  EXPECT_LT(gridEntry(g, {0.2, 0.5, 0.15}, {0, -1, 0}), 0.0);                          // through a side wall
  EXPECT_LT(gridEntry(g, {0.2, 0.0, 0.6}, {0, 0, -1}), 0.0);                           // through the top
  EXPECT_LT(gridEntry(g, {-0.2, 0.0, 0.15}, {-1, 0, 0}), 0.0);                         // looking away
  EXPECT_LT(gridEntry(g, {-0.2, 0.0, 0.15}, Eigen::Vector3d(1, 0, 3).normalized()), 0.0);  // misses the box
}

TEST(RayScorer, ReachedCellsEqualABruteForceSlabCount) {
  const WorldModel map = mixedMap();
  const RayScorer scorer(CameraIntrinsics::wristCamera(), 16, 9);
  const Eigen::Isometry3d inside = lookAt({0.05, -0.08, 0.12}, {0.33, 0.07, 0.09}, 0.2);
  const Eigen::Isometry3d outside = lookAt({-0.25, 0.03, 0.2}, {0.3, -0.02, 0.1}, -0.1);
  VoxelSet region;
  {
    std::vector<uint32_t> cells;
    for (uint32_t c = 0; c < map.grid().size(); c += 3) cells.push_back(c);
    region = VoxelSet(cells);
  }
  for (const Eigen::Isometry3d& cam : {inside, outside}) {
    const VoxelSet fast = scorer.reachedCells(map, cam);
    ASSERT_GT(fast.size(), 50u);
    EXPECT_EQ(fast, bruteForceReached(map, cam, scorer, nullptr));
    EXPECT_EQ(scorer.reachedCells(map, cam, &region), bruteForceReached(map, cam, scorer, &region));
    EXPECT_EQ(scorer.score(map, {cam}, nullptr)[0], static_cast<double>(fast.size()));
  }
}

TEST(RayScorer, ARegionBehindAnOccupiedWallGetsNoGain) {
  WorldModel map(testCabinet(), 0.02);
  const auto& g = map.grid();
  std::vector<uint32_t> behind;
  for (uint32_t c = 0; c < g.size(); ++c) {
    const double x = g.centre(c).x();
    map.setState(c, x < 0.20 ? CellState::kFree : x < 0.24 ? CellState::kOccupied : CellState::kUnobserved);
    if (x > 0.24) behind.push_back(c);
  }
  const VoxelSet region(behind);
  const RayScorer scorer(CameraIntrinsics::wristCamera(), 64, 36);
  std::vector<Eigen::Isometry3d> cams;
  for (double y : {-0.2, 0.0, 0.2})
    for (double x : {-0.3, 0.0, 0.15}) cams.push_back(lookAt({x, y, 0.15}, {0.35, -y, 0.1}));
  for (double gain : scorer.score(map, cams, &region)) EXPECT_EQ(gain, 0.0);
  for (double gain : scorer.score(map, cams, nullptr)) EXPECT_EQ(gain, 0.0);
  // Remove the wall and the same cameras see the region.
  for (uint32_t c = 0; c < g.size(); ++c)
    if (map.state(c) == CellState::kOccupied) map.setState(c, CellState::kFree);
  for (double gain : scorer.score(map, cams, &region)) EXPECT_GT(gain, 0.0);
}

TEST(RayScorer, ParallelScoringMatchesSerialScoring) {
  const WorldModel map = mixedMap();
  const RayScorer scorer(CameraIntrinsics::wristCamera(), 64, 36);
  std::vector<Eigen::Isometry3d> cams;
  for (int i = 0; i < 9; ++i) cams.push_back(lookAt({-0.2 + 0.03 * i, 0.02 * i - 0.1, 0.1 + 0.01 * i}, {0.3, 0.0, 0.1}));
  EXPECT_EQ(scorer.score(map, cams, nullptr, 1), scorer.score(map, cams, nullptr, 2));
  EXPECT_EQ(scorer.score(map, cams, nullptr, 2), scorer.score(map, cams, nullptr, 7));
  EXPECT_TRUE(scorer.score(map, {}, nullptr).empty());
}

TEST(RayScorer, GainEqualsTheReachedCellsWhateverTheMaxRange) {
  // Short ranges end rays inside the grid (the scoring loop's range test), long ones on a wall.
  const WorldModel map = mixedMap();
  const Eigen::Isometry3d inside = lookAt({0.05, -0.08, 0.12}, {0.33, 0.07, 0.09}, 0.2);
  const Eigen::Isometry3d outside = lookAt({-0.25, 0.03, 0.2}, {0.3, -0.02, 0.1}, -0.1);
  for (double range : {0.1, 0.3, 0.45, 0.6, 2.0}) {
    CameraIntrinsics in = CameraIntrinsics::wristCamera();
    in.max_range = range;
    const RayScorer scorer(in, 32, 18);
    for (const Eigen::Isometry3d& cam : {inside, outside})
      EXPECT_EQ(scorer.score(map, {cam}, nullptr)[0], static_cast<double>(scorer.reachedCells(map, cam).size()))
          << "max range " << range;
  }
}

TEST(RayScorer, EveryPoseCountsOnItsOwnHoweverManyAWorkerScores) {
  // One worker scoring more poses than it has per-pose stamps (253) must still count each pose alone.
  const WorldModel map = mixedMap();
  const RayScorer scorer(CameraIntrinsics::wristCamera(), 8, 5);
  std::vector<Eigen::Isometry3d> cams;
  for (int i = 0; i < 600; ++i)
    cams.push_back(lookAt({-0.2 + 0.0004 * i, 0.1 - 0.0003 * i, 0.1 + 0.0001 * i}, {0.3, 0.0, 0.1}));
  const std::vector<double> together = scorer.score(map, cams, nullptr, 1);
  ASSERT_EQ(together.size(), cams.size());
  for (size_t i = 0; i < cams.size(); ++i) {
    ASSERT_GT(together[i], 0.0);
    EXPECT_EQ(together[i], scorer.score(map, {cams[i]}, nullptr, 1)[0]) << "pose " << i;
  }
}

TEST(RayScorer, FourRayAndOneRayWalksGiveTheSameGains) {
  // On a CPU without AVX2 both runs take the one-ray walk (setVectorWalk(true) cannot enable it).
  const WorldModel map = mixedMap();
  VoxelSet region;
  {
    std::vector<uint32_t> cells;
    for (uint32_t c = 0; c < map.grid().size(); c += 2) cells.push_back(c);
    region = VoxelSet(cells);
  }
  std::vector<Eigen::Isometry3d> cams;
  for (int i = 0; i < 12; ++i)
    cams.push_back(lookAt({-0.3 + 0.04 * i, 0.015 * i - 0.09, 0.05 + 0.015 * i}, {0.3, 0.05 - 0.01 * i, 0.12}, 0.1 * i));
  for (double range : {0.3, 2.0}) {
    CameraIntrinsics in = CameraIntrinsics::wristCamera();
    in.max_range = range;
    RayScorer scorer(in, 64, 36);
    for (const VoxelSet* r : std::vector<const VoxelSet*>{nullptr, &region}) {
      scorer.setVectorWalk(true);
      const std::vector<double> four = scorer.score(map, cams, r, 2);
      scorer.setVectorWalk(false);
      EXPECT_FALSE(scorer.vectorWalk());
      const std::vector<double> one = scorer.score(map, cams, r, 1);
      EXPECT_EQ(four, one) << "max range " << range << (r ? ", region" : "");
      EXPECT_GT(*std::max_element(one.begin(), one.end()), 0.0);
      for (size_t i = 0; i < cams.size(); ++i)
        EXPECT_EQ(one[i], static_cast<double>(scorer.reachedCells(map, cams[i], r).size())) << "pose " << i;
    }
  }
}

TEST(RayScorer, RejectsAnEmptyRayGrid) {
  EXPECT_THROW(RayScorer(CameraIntrinsics::wristCamera(), 0, 36), std::invalid_argument);
  EXPECT_THROW(RayScorer(CameraIntrinsics::wristCamera(), 64, -1), std::invalid_argument);
}

TEST(LookAt, OpticalAxisPointsAtTheTargetImageUpright) {
  const Eigen::Isometry3d T = lookAt({0, 0, 0}, {1, 0, 0});
  EXPECT_TRUE(T.linear().col(2).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(T.linear().col(1).isApprox(Eigen::Vector3d(0, 0, -1)));  // image down = world down
  EXPECT_TRUE(T.linear().col(0).isApprox(Eigen::Vector3d(0, -1, 0)));  // image right = world -y
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-12);
  // Straight down: still a proper rotation with the optical axis on target.
  const Eigen::Isometry3d D = lookAt({0, 0, 1}, {0, 0, 0}, 0.3);
  EXPECT_TRUE(D.linear().col(2).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_NEAR(D.linear().determinant(), 1.0, 1e-12);
  EXPECT_TRUE((D.linear().transpose() * D.linear()).isIdentity(1e-12));
}
