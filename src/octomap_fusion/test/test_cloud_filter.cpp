// Cloud preparation: ranges, crop, surfaces, downsampling.
#include <gtest/gtest.h>

#include <limits>

#include "octomap_fusion/cloud_filter.h"
#include "synthetic_camera.h"

using namespace octomap_fusion;

namespace {
retrieval_core::Cabinet cabinet() {
  retrieval_core::Cabinet c;
  c.depth = 0.5, c.width = 0.6, c.height = 0.4;
  return c;
}
// Sensor at the cabinet origin looking along cabinet +x (optical z = cabinet x).
const Eigen::Isometry3d kSensor = octomap_fusion_test::lookAt({-0.2, 0.0, 0.2}, {1.0, 0.0, 0.2});
}  // namespace

TEST(CloudFilter, RangesAndNonFinitePoints) {
  retrieval_core::LabelledCloud c;
  c.points = {{0.f, 0.f, 0.02f},                                    // nearer than min_range
              {0.f, 0.f, 0.5f},                                     // inside the cabinet: a hit
              {0.f, 0.f, 3.0f},                                     // beyond max_range: shortened, free only
              {std::numeric_limits<float>::quiet_NaN(), 0.f, 1.f}};  // dropped
  c.labels = {0, 3, 0, 0};
  FilterParams p;
  p.max_range = 0.6;
  FilterStats s;
  const FilteredCloud f = filterCloud(c, kSensor, cabinet(), p, &s);
  EXPECT_EQ(s.too_near, 1u);
  EXPECT_EQ(s.non_finite, 1u);
  EXPECT_EQ(s.beyond_max_range, 1u);
  ASSERT_EQ(f.ends.size(), 2u);
  EXPECT_TRUE(f.has_labels);
  for (size_t i = 0; i < f.ends.size(); ++i) {
    if (f.hit[i]) {
      EXPECT_NEAR(f.ends[i].x(), 0.3f, 1e-5);
      EXPECT_EQ(f.labels[i], 3u);
    } else {
      EXPECT_NEAR(f.ends[i].x(), 0.4f, 1e-5);  // 0.6 m from the sensor at x = -0.2
    }
  }
}

TEST(CloudFilter, CropKeepsOnlyRaysThatReachTheCabinet) {
  retrieval_core::LabelledCloud c;
  c.points = {{0.f, -0.5f, 0.1f},   // up in front of the opening, above the top: never reaches the box
              {0.f, 0.f, 2.0f},     // far behind the back wall: its ray crosses the box (free only)
              {0.f, 0.f, 0.45f}};   // inside
  FilterStats s;
  const FilteredCloud f = filterCloud(c, kSensor, cabinet(), {}, &s);
  EXPECT_EQ(s.cropped, 1u);
  ASSERT_EQ(f.ends.size(), 2u);
  EXPECT_FALSE(f.has_labels);
  EXPECT_EQ(f.hit[0] + f.hit[1], 1);
}

TEST(CloudFilter, CabinetSurfacesAreNotObstacles) {
  retrieval_core::Scene scene;
  scene.cabinet = cabinet();
  const Eigen::Isometry3d cam = octomap_fusion_test::lookAt({-0.2, 0.0, 0.3}, {0.3, 0.0, 0.1});
  FilterStats s;
  const FilteredCloud f = filterCloud(octomap_fusion_test::render(scene, cam), cam, scene.cabinet, {}, &s);
  EXPECT_GT(s.surface, 1000u);
  size_t hits = 0;
  for (uint8_t h : f.hit) hits += h;
  EXPECT_EQ(hits, 0u);  // an empty cabinet has nothing in it
}

TEST(CloudFilter, VoxelGridDownsamplesAndKeepsTheMajorityLabel) {
  retrieval_core::LabelledCloud c;
  // 5 points in one 2 cm voxel inside the cabinet, 4 of them label 7.
  for (int i = 0; i < 5; ++i) {
    c.points.emplace_back(0.005f + 0.001f * i, 0.0f, 0.405f);  // cabinet y in (-0.01, -0.005]
    c.labels.push_back(i < 4 ? 7u : 2u);
  }
  FilterParams p;
  p.voxel_leaf = 0.02;
  FilterStats s;
  const FilteredCloud f = filterCloud(c, kSensor, cabinet(), p, &s);
  ASSERT_EQ(f.ends.size(), 1u);
  EXPECT_EQ(s.downsampled_away, 4u);
  EXPECT_EQ(f.labels[0], 7u);
}
