#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "retrieval_core/world_model.h"

using namespace retrieval_core;

namespace {
SceneObject object(const std::string& name, ShapeType shape, const Eigen::Vector3d& size, const Pose2D& pose) {
  SceneObject o;
  o.name = name;
  o.cls = name == "can" ? "soup_can" : name;
  o.shape = shape;
  o.size = size;
  o.pose = pose;
  return o;
}

Scene oneCanScene() {
  Scene s;
  s.cabinet.depth = 0.5;
  s.cabinet.width = 0.8;
  s.cabinet.height = 0.4;
  s.objects.push_back(object("can", ShapeType::kCylinder, {0.068, 0.068, 0.10}, {0.25, 0.0, 0.0}));
  s.objects.back().target = true;
  return s;
}
}  // namespace

TEST(CabinetGrid, SizesRoundToWholeCells) {
  Cabinet c;
  c.depth = 0.6;
  c.width = 0.9;
  c.height = 0.4;
  const CabinetGrid g = CabinetGrid::forCabinet(c, 0.01);
  EXPECT_EQ(g.nx, 60);
  EXPECT_EQ(g.ny, 90);
  EXPECT_EQ(g.nz, 40);
  const uint32_t idx = g.linear(7, 11, 13);
  EXPECT_EQ(g.cell(idx), Eigen::Vector3i(7, 11, 13));
  EXPECT_EQ(g.cellOf(g.centre(7, 11, 13)), Eigen::Vector3i(7, 11, 13));
}

TEST(WorldModel, StartsUnobservedAndCoverageFollowsEquationOne) {
  WorldModel m(oneCanScene().cabinet, 0.02);
  EXPECT_DOUBLE_EQ(m.coverage(), 0.0);
  const size_t n = m.grid().size();
  for (uint32_t c = 0; c < n / 4; ++c) m.setState(c, CellState::kFree);
  EXPECT_NEAR(m.coverage(), static_cast<double>(n / 4) / n, 1e-12);
  EXPECT_EQ(m.count(CellState::kUnobserved), n - n / 4);
}

TEST(WorldModel, HitsAndMissesFollowOctomapLogOdds) {
  WorldModel m(oneCanScene().cabinet, 0.02);
  m.integrateMiss(5);
  EXPECT_EQ(m.state(5), CellState::kFree);
  m.integrateHit(5);  // 0.4 then 0.7: log-odds -0.405 + 0.847 > 0
  EXPECT_EQ(m.state(5), CellState::kOccupied);
  for (int i = 0; i < 50; ++i) m.integrateHit(6);
  EXPECT_NEAR(m.logOdds(6), std::log(0.97 / 0.03), 1e-5);  // clamped
}

TEST(WorldModel, FromSceneMarksObjectCellsOccupied) {
  const Scene s = oneCanScene();
  const WorldModel m = WorldModel::fromScene(s, 0.01);
  EXPECT_DOUBLE_EQ(m.coverage(), 1.0);
  EXPECT_EQ(m.stateAt(Eigen::Vector3d(0.25, 0.0, 0.05)), CellState::kOccupied);
  EXPECT_EQ(m.stateAt(Eigen::Vector3d(0.25, 0.0, 0.15)), CellState::kFree);
  EXPECT_EQ(m.stateAt(Eigen::Vector3d(0.25, 0.1, 0.05)), CellState::kFree);
  // Brute force: the cells whose centres lie inside the 3.4 cm x 10 cm cylinder.
  size_t inside = 0;
  for (uint32_t c = 0; c < m.grid().size(); ++c) {
    const Eigen::Vector3d p = m.grid().centre(c);
    inside += std::hypot(p.x() - 0.25, p.y()) <= 0.034 && p.z() <= 0.10;
  }
  EXPECT_EQ(m.count(CellState::kOccupied), inside);
  EXPECT_EQ(inside, 320u);  // 32 lattice points per 1 cm layer, 10 layers
  ASSERT_EQ(m.objects.size(), 1u);
  EXPECT_EQ(m.objects[0].label, 1);
}

// Unknown space: unobserved, not inside a known object, in a pocket big enough to hide one.
TEST(WorldModel, UnknownSpaceLeavesOutObjectInsidesAndTinyPockets) {
  const Scene s = oneCanScene();
  WorldModel map = WorldModel::fromScene(s, 0.01);
  const CabinetGrid& g = map.grid();
  const auto cube = [&](int i0, int j0, int n) {
    std::vector<uint32_t> cells;
    for (int k = 0; k < n; ++k)  // on the floor, as anything hidden stands
      for (int j = j0; j < j0 + n; ++j)
        for (int i = i0; i < i0 + n; ++i) cells.push_back(g.linear(i, j, k));
    return cells;
  };
  const std::vector<uint32_t> small = cube(5, 5, 4);    // 64 cells: 64 cm^3 < 100 cm^3
  const std::vector<uint32_t> large = cube(5, 30, 5);   // 125 cells
  const VoxelSet inside = map.objectCells(s.objects[0]);
  for (uint32_t c : small) map.setState(c, CellState::kUnobserved);
  for (uint32_t c : large) map.setState(c, CellState::kUnobserved);
  for (uint32_t c : inside.cells()) map.setState(c, CellState::kUnobserved);
  ASSERT_GT(inside.size(), 200u);
  const std::vector<uint8_t> unknown = map.unknownSpaceMask();
  ASSERT_EQ(unknown.size(), g.size());
  size_t n_unknown = 0;
  for (uint8_t u : unknown) n_unknown += u;
  EXPECT_EQ(n_unknown, large.size());
  for (uint32_t c : large) EXPECT_TRUE(unknown[c]);
  for (uint32_t c : small) EXPECT_FALSE(unknown[c]);
  for (uint32_t c : inside.cells()) EXPECT_FALSE(unknown[c]);
  // Joined to the big pocket, the small one is part of unknown space too.
  for (int k = 0; k < 4; ++k)
    for (int j = 9; j < 30; ++j) map.setState(g.linear(6, j, k), CellState::kUnobserved);
  const std::vector<uint8_t> joined = map.unknownSpaceMask();
  for (uint32_t c : small) EXPECT_TRUE(joined[c]);
  // A fresh map is all unknown space.
  const WorldModel fresh(s.cabinet, 0.01);
  const std::vector<uint8_t> all = fresh.unknownSpaceMask();
  EXPECT_EQ(static_cast<size_t>(std::count(all.begin(), all.end(), 1)), g.size());
}

// cellMeets against brute force, for a yawed box and a can off the cells' lattice: a cell below an
// object's top meets it when some point of the cell square's outline, sampled every 0.01 mm, lies
// in the footprint (neither shape here fits inside a cell).
TEST(WorldModel, CellMeetsMatchesBruteForce) {
  Scene s = oneCanScene();
  s.objects[0].pose = {0.2537, -0.0412, 0.0};
  s.objects.push_back(object("box", ShapeType::kBox, {0.095, 0.06, 0.187}, {0.3513, 0.1276, 0.304}));
  const WorldModel map(s.cabinet, 0.01);
  const CabinetGrid& g = map.grid();
  const double half = 0.5 * g.resolution;
  for (const SceneObject& o : s.objects) {
    int meets = 0, beyond_half_cell = 0;
    const VoxelSet near = map.objectCells(o, 0.02);  // kept: a range-for over a temporary's cells() dangles
    for (uint32_t c : near.cells()) {
      const Eigen::Vector3d centre = g.centre(c);
      bool inside = false;
      for (int k = 0; k < 4000 && !inside; ++k) {
        const double t = -half + (k % 1000) * (2 * half / 1000);  // along one of the four edges
        const Eigen::Vector2d p = k < 1000 ? Eigen::Vector2d(t, -half) : k < 2000 ? Eigen::Vector2d(half, t)
                                : k < 3000 ? Eigen::Vector2d(-t, half) : Eigen::Vector2d(-half, -t);
        inside = o.footprintContains(centre.x() + p.x(), centre.y() + p.y(), 0.0);
      }
      inside = inside && centre.z() - half < o.height();
      EXPECT_EQ(map.cellMeets(c, o), inside) << o.name << " cell (" << centre.transpose() << ")";
      meets += inside;
      // Met, with its centre more than half a cell outside: what objectMask(half a cell) misses.
      beyond_half_cell += inside && !o.footprintContains(centre.x(), centre.y(), half);
    }
    EXPECT_GT(meets, 100) << o.name;
    EXPECT_GT(beyond_half_cell, 0) << o.name;
  }
}

TEST(WorldModel, UnknownSpaceLeavesOutCellsAboveAnObservedFreeCell) {
  const Scene s = oneCanScene();
  WorldModel map = WorldModel::fromScene(s, 0.01);
  const CabinetGrid& g = map.grid();
  // A 6 x 6 x 6 pocket standing on the floor, then the same block lifted by two cells over free ones.
  std::vector<uint32_t> standing, lifted;
  for (int k = 0; k < 6; ++k)
    for (int j = 30; j < 36; ++j)
      for (int i = 5; i < 11; ++i) {
        standing.push_back(g.linear(i, j, k));
        lifted.push_back(g.linear(i, j - 20, k + 2));
      }
  for (uint32_t c : standing) map.setState(c, CellState::kUnobserved);
  for (uint32_t c : lifted) map.setState(c, CellState::kUnobserved);
  std::vector<uint8_t> unknown = map.unknownSpaceMask();
  for (uint32_t c : standing) EXPECT_TRUE(unknown[c]);
  for (uint32_t c : lifted) EXPECT_FALSE(unknown[c]) << "a cell over a free one can hold no object";
  // One column of the lifted block made unknown down to the floor: that column counts again, and
  // the cells of the block that still have a free cell below them do not (the column joins the
  // standing pocket through a strip along the floor).
  for (int j = 10; j < 36; ++j)
    for (int k = 0; k < 2; ++k) map.setState(g.linear(5, j, k), CellState::kUnobserved);
  unknown = map.unknownSpaceMask();
  for (int k = 2; k < 8; ++k) EXPECT_TRUE(unknown[g.linear(5, 10, k)]);
  EXPECT_FALSE(unknown[g.linear(7, 12, 4)]);
}

// A pocket standing on the floor whose floor columns hold no 2 x 2 square (at 1 cm: a 3 cm
// footprint, the thinnest class's, covers the centres of such a square wherever it stands) cannot
// hide an object, however large it is; two columns wide, it can.
TEST(WorldModel, UnknownSpaceLeavesOutPocketsTooThinToHideAnObject) {
  const Scene s = oneCanScene();
  WorldModel map = WorldModel::fromScene(s, 0.01);
  const CabinetGrid& g = map.grid();
  ASSERT_EQ(2, static_cast<int>(std::floor(WorldModel::kMinHiddenObjectWidth / (std::sqrt(2.0) * g.resolution))));
  const auto wall = [&](int i0, int j0, int width) {  // 20 columns long, 10 cells high
    std::vector<uint32_t> cells;
    for (int k = 0; k < 10; ++k)
      for (int j = j0; j < j0 + 20; ++j)
        for (int i = i0; i < i0 + width; ++i) cells.push_back(g.linear(i, j, k));
    return cells;
  };
  const std::vector<uint32_t> sliver = wall(5, 5, 1), strip = wall(12, 5, 2);
  ASSERT_GT(sliver.size() * std::pow(g.resolution, 3), WorldModel::kMinHiddenObjectVolume);
  for (uint32_t c : sliver) map.setState(c, CellState::kUnobserved);
  for (uint32_t c : strip) map.setState(c, CellState::kUnobserved);
  std::vector<uint8_t> unknown = map.unknownSpaceMask();
  for (uint32_t c : sliver) EXPECT_FALSE(unknown[c]) << "one column wide: no object fits";
  for (uint32_t c : strip) EXPECT_TRUE(unknown[c]);
  // Joined to a pocket an object fits in, the sliver is part of its unknown space.
  for (int k = 0; k < 10; ++k)
    for (int i = 6; i < 12; ++i) map.setState(g.linear(i, 10, k), CellState::kUnobserved);
  unknown = map.unknownSpaceMask();
  for (uint32_t c : sliver) EXPECT_TRUE(unknown[c]);
}

TEST(VoxelSet, SetOperations) {
  const VoxelSet a({5, 1, 3, 3, 9}), b({3, 4, 9, 10});
  EXPECT_EQ(a.size(), 4u);
  EXPECT_TRUE(a.contains(9));
  EXPECT_FALSE(a.contains(4));
  EXPECT_TRUE(a.intersects(b));
  EXPECT_EQ(a.intersectionSize(b), 2u);
  const std::vector<uint32_t> all{1, 3, 4, 5, 9, 10}, only_a{1, 5};
  EXPECT_EQ(a.unionWith(b).cells(), all);
  EXPECT_EQ(a.minus(b).cells(), only_a);
  const VoxelSet c({1, 2}), d({3, 4});
  EXPECT_FALSE(c.intersects(d));
}
