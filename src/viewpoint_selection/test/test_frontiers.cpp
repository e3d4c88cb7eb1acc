#include <gtest/gtest.h>

#include "viewpoint_selection/frontiers.h"

using namespace viewpoint_selection;
using retrieval_core::Cabinet;
using retrieval_core::CellState;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;

namespace {
Cabinet smallCabinet() {
  Cabinet c;
  c.depth = 0.10;
  c.width = 0.10;
  c.height = 0.10;
  return c;
}
}  // namespace

// Free slab i <= 3 (one cell occupied on its face), an isolated free cell deep in the unknown, and
// an unobserved pocket fully inside the free slab: the frontier is exactly the free cells with an
// unobserved 6-neighbour, counted by hand.
TEST(Frontiers, HandMadeMapGivesExactlyTheBorderingFreeCells) {
  WorldModel map(smallCabinet(), 0.01);
  const auto& g = map.grid();
  ASSERT_EQ(g.nx, 10);
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i <= 3; ++i) map.setState(g.linear(i, j, k), CellState::kFree);
  map.setState(g.linear(3, 5, 5), CellState::kOccupied);
  map.setState(g.linear(8, 8, 8), CellState::kFree);
  map.setState(g.linear(1, 1, 1), CellState::kUnobserved);  // pocket: its 6 free neighbours border it

  std::vector<uint32_t> expected;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      if (!(j == 5 && k == 5)) expected.push_back(g.linear(3, j, k));
  expected.push_back(g.linear(8, 8, 8));
  for (const Eigen::Vector3i& n : {Eigen::Vector3i(0, 1, 1), Eigen::Vector3i(2, 1, 1), Eigen::Vector3i(1, 0, 1),
                                   Eigen::Vector3i(1, 2, 1), Eigen::Vector3i(1, 1, 0), Eigen::Vector3i(1, 1, 2)})
    expected.push_back(g.linear(n));
  EXPECT_EQ(frontierCells(map), VoxelSet(expected));
}

TEST(Frontiers, BruteForceAgreesOnARandomMap) {
  WorldModel map(smallCabinet(), 0.01);
  const auto& g = map.grid();
  for (uint32_t c = 0; c < g.size(); ++c) map.setState(c, static_cast<CellState>((c * 7919u + c / 13) % 3));
  std::vector<uint32_t> expected;
  for (uint32_t c = 0; c < g.size(); ++c) {
    if (map.state(c) != CellState::kFree) continue;
    const Eigen::Vector3i p = g.cell(c);
    bool border = false;
    for (int a = 0; a < 3; ++a)
      for (int s : {-1, 1}) {
        Eigen::Vector3i q = p;
        q[a] += s;
        border |= g.inside(q) && map.state(g.linear(q)) == CellState::kUnobserved;
      }
    if (border) expected.push_back(c);
  }
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(frontierCells(map), VoxelSet(expected));
}

TEST(Frontiers, FullyKnownOrFullyUnknownMapsHaveNone) {
  WorldModel map(smallCabinet(), 0.01);
  EXPECT_TRUE(frontierCells(map).empty());
  for (uint32_t c = 0; c < map.grid().size(); ++c) map.setState(c, CellState::kFree);
  EXPECT_TRUE(frontierCells(map).empty());
  EXPECT_TRUE(frontierClusters(map).empty());
}

TEST(Clusters, RegionGrowingSplitsComponentsLargestFirst) {
  WorldModel map(smallCabinet(), 0.01);
  const auto& g = map.grid();
  // A 3-cell diagonal chain (26-connected), a 2-cell pair, a singleton.
  const VoxelSet cells({g.linear(0, 0, 0), g.linear(1, 1, 1), g.linear(2, 2, 2), g.linear(6, 0, 0), g.linear(7, 0, 0),
                        g.linear(9, 9, 9)});
  const auto clusters = clusterCells(g, cells);
  ASSERT_EQ(clusters.size(), 3u);
  EXPECT_EQ(clusters[0].cells.size(), 3u);
  EXPECT_EQ(clusters[1].cells.size(), 2u);
  EXPECT_EQ(clusters[2].cells.size(), 1u);
  EXPECT_TRUE(clusters[0].centroid.isApprox(g.centre(1, 1, 1)));
  EXPECT_TRUE(clusters[1].centroid.isApprox(0.5 * (g.centre(6, 0, 0) + g.centre(7, 0, 0))));
  // The minimum size drops the small ones.
  EXPECT_EQ(clusterCells(g, cells, 2).size(), 2u);
  EXPECT_TRUE(clusterCells(g, VoxelSet()).empty());
}
