#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "octomap_fusion/cloud_filter.h"
#include "octomap_fusion/ray_inserter.h"
#include "synthetic_camera.h"

using namespace octomap_fusion;
using retrieval_core::CellState;
using retrieval_core::WorldModel;

namespace {

retrieval_core::Cabinet smallCabinet() {
  retrieval_core::Cabinet c;
  c.depth = 0.5;
  c.width = 0.6;
  c.height = 0.4;
  return c;
}

FilteredCloud rays(const Eigen::Vector3f& origin, std::vector<Eigen::Vector3f> ends, bool hit = true) {
  FilteredCloud f;
  f.origin = origin;
  f.ends = std::move(ends);
  f.labels.assign(f.ends.size(), 0);
  f.hit.assign(f.ends.size(), hit ? 1 : 0);
  return f;
}

CellState at(const WorldModel& m, double x, double y, double z) { return m.stateAt({x, y, z}); }

}  // namespace

TEST(RayInserter, SingleRayMarksFreeThenOccupied) {
  WorldModel map(smallCabinet(), 0.01);
  RayInserter ins;
  // Along x at y = z = 0.105 (cell centres), from inside the cabinet to x = 0.305.
  const InsertStats s = ins.insert(rays({0.005f, 0.005f, 0.105f}, {{0.305f, 0.005f, 0.105f}}), map);
  EXPECT_EQ(s.hit_cells, 1u);
  EXPECT_EQ(s.miss_cells, 30u);  // cells 0..29 passed, cell 30 is the end
  for (int i = 0; i < 30; ++i) EXPECT_EQ(at(map, 0.005 + 0.01 * i, 0.005, 0.105), CellState::kFree) << i;
  EXPECT_EQ(at(map, 0.305, 0.005, 0.105), CellState::kOccupied);
  EXPECT_EQ(at(map, 0.315, 0.005, 0.105), CellState::kUnobserved);  // behind the end: never seen
  EXPECT_EQ(at(map, 0.105, 0.015, 0.105), CellState::kUnobserved);  // beside the ray
  EXPECT_EQ(map.count(CellState::kOccupied), 1u);
  EXPECT_EQ(map.count(CellState::kFree), 30u);
}

TEST(RayInserter, LogOddsFollowOctomapWithClamping) {
  WorldModel map(smallCabinet(), 0.01);
  RayInserter ins;
  const FilteredCloud one = rays({0.005f, 0.005f, 0.105f}, {{0.055f, 0.005f, 0.105f}});
  const uint32_t end = map.grid().linear(map.grid().cellOf({0.055, 0.005, 0.105}));
  const uint32_t passed = map.grid().linear(map.grid().cellOf({0.025, 0.005, 0.105}));
  ins.insert(one, map);
  EXPECT_NEAR(map.logOdds(end), std::log(0.7 / 0.3), 1e-5);
  EXPECT_NEAR(map.logOdds(passed), std::log(0.4 / 0.6), 1e-5);
  for (int i = 0; i < 20; ++i) ins.insert(one, map);
  EXPECT_NEAR(map.logOdds(end), std::log(0.97 / 0.03), 1e-5);
  EXPECT_NEAR(map.logOdds(passed), std::log(0.12 / 0.88), 1e-5);
}

TEST(RayInserter, CellBothHitAndPassedInOneScanCountsAsHit) {
  WorldModel map(smallCabinet(), 0.01);
  RayInserter ins;
  // The first ray ends in cell x=10; the second passes through it to x=20.
  ins.insert(rays({0.005f, 0.005f, 0.105f}, {{0.105f, 0.005f, 0.105f}, {0.205f, 0.005f, 0.105f}}), map);
  EXPECT_EQ(at(map, 0.105, 0.005, 0.105), CellState::kOccupied);
  EXPECT_NEAR(map.logOdds(map.grid().linear(map.grid().cellOf({0.105, 0.005, 0.105}))), std::log(0.7 / 0.3), 1e-5);
}

TEST(RayInserter, WallBlocksWhatIsBehindIt) {
  retrieval_core::Scene scene;
  scene.cabinet = smallCabinet();
  retrieval_core::SceneObject wall;
  wall.name = "wall";
  wall.cls = "board";
  wall.shape = retrieval_core::ShapeType::kBox;
  wall.size = {0.02, 0.5, 0.35};
  wall.pose = {0.25, 0.0, 0.0};
  scene.objects.push_back(wall);
  const Eigen::Isometry3d sensor = octomap_fusion_test::lookAt({-0.2, 0.0, 0.2}, {0.3, 0.0, 0.15});
  WorldModel map(scene.cabinet, 0.01);
  RayInserter ins;
  FilterStats fs;
  ins.insert(filterCloud(octomap_fusion_test::render(scene, sensor), sensor, scene.cabinet, {}, &fs), map);
  EXPECT_GT(fs.kept, 1000u);
  EXPECT_EQ(at(map, 0.10, 0.0, 0.15), CellState::kFree);      // in front of the board
  EXPECT_EQ(at(map, 0.235, 0.0, 0.15), CellState::kOccupied);  // its front face
  // Behind it nothing is known, however close to it.
  for (double x : {0.275, 0.30, 0.40, 0.49})
    for (double y : {-0.2, 0.0, 0.2}) EXPECT_EQ(at(map, x, y, 0.15), CellState::kUnobserved) << x << " " << y;
}

TEST(RayInserter, RaysFromOutsideEnterOnlyThroughTheOpening) {
  WorldModel map(smallCabinet(), 0.01);
  RayInserter ins;
  // From above the top wall, down through it to the floor: the top wall stops the ray.
  InsertStats s = ins.insert(rays({0.205f, 0.005f, 0.6f}, {{0.205f, 0.005f, 0.05f}}), map);
  EXPECT_EQ(s.blocked_by_wall, 1u);
  EXPECT_EQ(map.coverage(), 0.0);
  // From in front of the opening: enters at x = 0.
  s = ins.insert(rays({-0.3f, 0.005f, 0.105f}, {{0.105f, 0.005f, 0.105f}}), map);
  EXPECT_EQ(s.blocked_by_wall, 0u);
  EXPECT_EQ(at(map, 0.005, 0.005, 0.105), CellState::kFree);
  EXPECT_EQ(at(map, 0.105, 0.005, 0.105), CellState::kOccupied);
  // A ray only clearing space (e.g. a wall return) marks no cell occupied.
  s = ins.insert(rays({-0.3f, 0.105f, 0.105f}, {{0.5f, 0.105f, 0.105f}}, false), map);
  EXPECT_EQ(s.hit_cells, 0u);
  EXPECT_EQ(at(map, 0.495, 0.105, 0.105), CellState::kFree);
}

TEST(RayInserter, AgreesCellForCellWithOctomapWhenEveryRayIsCast) {
  const retrieval_core::Scene scene = octomap_fusion_test::benchScene(false);
  const Eigen::Isometry3d sensor = octomap_fusion_test::lookAt({-0.1, 0.05, 0.28}, {0.35, 0.0, 0.05});
  retrieval_core::CameraIntrinsics cam = retrieval_core::CameraIntrinsics::wristCamera(0.1);
  const retrieval_core::LabelledCloud cloud = octomap_fusion_test::render(scene, sensor, cam);
  FilterParams fp;
  fp.surface_tolerance = 0.0;  // octomap has no notion of the cabinet's own surfaces
  const FilteredCloud f = filterCloud(cloud, sensor, scene.cabinet, fp);
  WorldModel map(scene.cabinet, 0.01);
  RayInserter ins;
  InsertParams every;
  every.dedupe_subdivision = 0;
  ins.insert(f, map, every);

  octomap::OcTree tree(0.01);
  octomap::Pointcloud pc;
  for (const auto& p : f.ends) pc.push_back(p.x(), p.y(), p.z());
  tree.insertPointCloud(pc, octomap::point3d(f.origin.x(), f.origin.y(), f.origin.z()));
  size_t differ = 0;
  for (uint32_t c = 0; c < map.grid().size(); ++c) {
    const Eigen::Vector3d x = map.grid().centre(c);
    const octomap::OcTreeNode* n = tree.search(x.x(), x.y(), x.z());
    const CellState s = !n ? CellState::kUnobserved : tree.isNodeOccupied(n) ? CellState::kOccupied : CellState::kFree;
    differ += s != map.state(c);
  }
  EXPECT_GT(map.count(CellState::kFree), 10000u);
  EXPECT_EQ(differ, 0u);
}

TEST(RayInserter, ThreadCountDoesNotChangeTheMap) {
  const retrieval_core::Scene scene = octomap_fusion_test::benchScene(false);
  const Eigen::Isometry3d sensor = octomap_fusion_test::lookAt({-0.1, 0.05, 0.28}, {0.35, 0.0, 0.05});
  const FilteredCloud f = filterCloud(octomap_fusion_test::render(scene, sensor), sensor, scene.cabinet, {});
  std::vector<std::vector<float>> maps;
  for (int threads : {1, 2, 3}) {
    WorldModel map(scene.cabinet, 0.01);
    RayInserter ins;
    InsertParams p;
    p.threads = threads;
    p.dedupe_subdivision = 0;
    for (int scan = 0; scan < 2; ++scan) ins.insert(f, map, p);
    std::vector<float> l(map.grid().size());
    for (uint32_t c = 0; c < map.grid().size(); ++c) l[c] = std::isnan(map.logOdds(c)) ? -99.f : map.logOdds(c);
    maps.push_back(l);
  }
  EXPECT_TRUE(maps[0] == maps[1]);
  EXPECT_TRUE(maps[0] == maps[2]);
}

TEST(Coverage, FullySeenAndUnseenRegions) {
  WorldModel map(smallCabinet(), 0.01);
  RayInserter ins;
  // A fan of rays from the opening fills the slab z in [0.10, 0.11), y in [0, 0.01) up to x = 0.30.
  std::vector<Eigen::Vector3f> ends;
  ends.emplace_back(0.305f, 0.005f, 0.105f);
  ins.insert(rays({-0.2f, 0.005f, 0.105f}, ends), map);
  EXPECT_DOUBLE_EQ(map.coverage(Eigen::Vector3d(0.0, 0.0, 0.10), Eigen::Vector3d(0.30, 0.01, 0.11)), 1.0);
  EXPECT_DOUBLE_EQ(map.coverage(Eigen::Vector3d(0.32, -0.2, 0.2), Eigen::Vector3d(0.5, 0.2, 0.4)), 0.0);
  EXPECT_NEAR(map.coverage(), 31.0 / map.grid().size(), 1e-12);
}

// Found by fuzz_cloud: a free-space ray ending ~1e30 m away (max_range unlimited keeps such a
// point) made the end-key dedupe cast an out-of-range float to int64 (undefined), and on x86 every
// such end got the same key, so all but the first far ray were skipped. Far ends are always cast.
TEST(RayInserter, FreeRaysEndingFarBeyondTheKeyRangeAreEachCast) {
  WorldModel map(smallCabinet(), 0.01);
  RayInserter ins;
  InsertParams params;
  params.dedupe_subdivision = 1;
  const Eigen::Vector3f origin(-0.3f, 0.0f, 0.205f);
  const Eigen::Vector3f left = origin + 1e30f * Eigen::Vector3f(1.0f, 0.2f, 0.0f);
  const Eigen::Vector3f right = origin + 1e30f * Eigen::Vector3f(1.0f, -0.2f, 0.0f);
  const InsertStats s = ins.insert(rays(origin, {left, right}, false), map, params);
  EXPECT_EQ(s.cast, 2u);
  EXPECT_EQ(s.hit_cells, 0u);
  // At x = 0.255 (a cell centre) both rays are 0.111 m off the middle: the cells they cross are free.
  EXPECT_EQ(at(map, 0.255, 0.111, 0.205), CellState::kFree);
  EXPECT_EQ(at(map, 0.255, -0.111, 0.205), CellState::kFree);
}
