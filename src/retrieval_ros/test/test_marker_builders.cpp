// The marker builders: what each draws, where, in which namespace and colour; stable ids.
#include <gtest/gtest.h>

#include <cmath>

#include "retrieval_ros/marker_builders.h"

using retrieval_core::CabinetGrid;
using retrieval_core::CellState;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;
using namespace retrieval_ros;

namespace {

retrieval_core::Cabinet smallCabinet() {
  retrieval_core::Cabinet cab;
  cab.depth = 0.08, cab.width = 0.08, cab.height = 0.08;
  return cab;
}

retrieval_core::ObjectEstimate object(int label, const std::string& name, const std::string& cls,
                                      retrieval_core::ShapeType shape, bool target) {
  retrieval_core::ObjectEstimate e;
  e.label = label;
  e.model.name = name;
  e.model.cls = cls;
  e.model.shape = shape;
  e.model.size = {0.04, 0.02, 0.06};
  e.model.pose = {0.2, -0.1, 0.5};
  e.model.target = target;
  e.seen_fraction = 0.42;
  return e;
}

const MarkerData* find(const std::vector<MarkerData>& markers, const std::string& ns, int id) {
  for (const auto& m : markers)
    if (m.ns == ns && m.id == id) return &m;
  return nullptr;
}

}  // namespace

TEST(MapCellMarkers, EveryOccupiedCellAndUnobservedBlocksWhereMostCellsAreUnobserved) {
  WorldModel map(smallCabinet(), 0.01);  // 8 x 8 x 8 cells, all unobserved
  for (uint32_t c = 0; c < map.grid().size(); ++c)
    if (map.grid().cell(c).z() < 4) map.setState(c, CellState::kFree);
  for (int i = 0; i < 3; ++i) map.setState(map.grid().linear(i, 0, 0), CellState::kOccupied);
  const auto markers = mapCellMarkers(map, 4);
  const MarkerData* occ = find(markers, "occupied", 0);
  const MarkerData* unk = find(markers, "unobserved", 0);
  ASSERT_TRUE(occ && unk);
  EXPECT_EQ(occ->type, MarkerType::kCubeList);
  ASSERT_EQ(occ->points.size(), 3u);
  EXPECT_TRUE(occ->points[1].isApprox(map.grid().centre(1, 0, 0)));
  EXPECT_DOUBLE_EQ(occ->scale.x(), 0.01);
  EXPECT_EQ(unk->points.size(), 4u);  // the upper layer of 2 x 2 x 2 blocks of 4 cells
  for (const auto& p : unk->points) EXPECT_GT(p.z(), 0.04);
  EXPECT_NEAR(unk->scale.x(), 0.036, 1e-12);
  EXPECT_LT(unk->colour.a, 0.5f);  // translucent
  for (const auto& m : markers) EXPECT_EQ(checkMarker(m), "") << m.ns;
}

TEST(ObjectMarkers, PrimitivePerObjectWithItsLabelAndTheTargetHighlighted) {
  const std::vector<retrieval_core::ObjectEstimate> objects = {
      object(3, "can_2", "soup_can", retrieval_core::ShapeType::kCylinder, false),
      object(5, "box_4", "sugar_box", retrieval_core::ShapeType::kBox, true)};
  const auto markers = objectMarkers(objects);
  ASSERT_EQ(markers.size(), 4u);
  const MarkerData* can = find(markers, "objects", 3);
  const MarkerData* box = find(markers, "objects", 5);
  ASSERT_TRUE(can && box);
  EXPECT_EQ(can->type, MarkerType::kCylinder);
  EXPECT_EQ(box->type, MarkerType::kCube);
  EXPECT_TRUE(box->pose.translation().isApprox(Eigen::Vector3d(0.2, -0.1, 0.03)));
  EXPECT_NEAR(Eigen::AngleAxisd(box->pose.linear()).angle(), 0.5, 1e-12);
  EXPECT_TRUE(box->scale.isApprox(Eigen::Vector3d(0.04, 0.02, 0.06)));
  // The target stands out: red where the others are green.
  EXPECT_GT(box->colour.r, 0.8f);
  EXPECT_LT(box->colour.g, 0.2f);
  EXPECT_GT(can->colour.g, 0.7f);
  EXPECT_LT(can->colour.r, 0.3f);
  const MarkerData* label = find(markers, "labels", 5);
  ASSERT_TRUE(label);
  EXPECT_EQ(label->type, MarkerType::kText);
  EXPECT_EQ(label->text, "box_4 [sugar_box] (42%)");
  EXPECT_NEAR(label->pose.translation().z(), 0.09, 1e-12);
}

TEST(ObjectMarkers, AGlimpseIsFainterThanAnObjectAndSaysSo) {
  const retrieval_core::ObjectEstimate box = object(5, "box_4", "sugar_box", retrieval_core::ShapeType::kBox, true);
  const auto listed = objectMarkers({box});
  const auto glimpsed = glimpseMarkers({box});
  ASSERT_EQ(glimpsed.size(), 2u);
  const MarkerData* shape = find(glimpsed, "glimpses", 5);
  const MarkerData* label = find(glimpsed, "glimpse_labels", 5);
  ASSERT_TRUE(shape && label);
  EXPECT_EQ(find(glimpsed, "objects", 5), nullptr);
  EXPECT_LT(shape->colour.a, find(listed, "objects", 5)->colour.a);
  EXPECT_TRUE(shape->pose.isApprox(find(listed, "objects", 5)->pose));
  EXPECT_EQ(label->text, "box_4 [sugar_box] glimpsed (42%)");
  for (const auto& m : glimpsed) EXPECT_EQ(checkMarker(m), "") << m.ns;
}

TEST(SweptVolumeMarkers, VTargetAndEachPickVolumeInColoursOfTheirOwn) {
  const CabinetGrid grid = CabinetGrid::forCabinet(smallCabinet(), 0.01);
  const VoxelSet v_target({1, 2, 3}), v0({10, 11}), v2({20}), empty;
  const auto markers = sweptVolumeMarkers(grid, v_target, {&v0, nullptr, &v2, &empty});
  ASSERT_EQ(markers.size(), 3u);
  const MarkerData* target = find(markers, "v_target", 0);
  const MarkerData* first = find(markers, "pick_volumes", 0);
  const MarkerData* third = find(markers, "pick_volumes", 2);
  ASSERT_TRUE(target && first && third);
  EXPECT_EQ(target->points.size(), 3u);
  EXPECT_TRUE(target->points[0].isApprox(grid.centre(1)));
  EXPECT_EQ(first->points.size(), 2u);
  EXPECT_EQ(third->points.size(), 1u);
  for (const MarkerData* m : {target, first, third}) {
    EXPECT_EQ(m->type, MarkerType::kCubeList);
    EXPECT_LT(m->colour.a, 0.5f);
  }
  auto differ = [](const Rgba& a, const Rgba& b) {
    return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) > 0.3f;
  };
  EXPECT_TRUE(differ(target->colour, first->colour));
  EXPECT_TRUE(differ(target->colour, third->colour));
  EXPECT_TRUE(differ(first->colour, third->colour));
  // Same input, same markers (stable namespaces and ids).
  const auto again = sweptVolumeMarkers(grid, v_target, {&v0, nullptr, &v2, &empty});
  ASSERT_EQ(again.size(), markers.size());
  for (size_t i = 0; i < markers.size(); ++i) {
    EXPECT_EQ(again[i].ns, markers[i].ns);
    EXPECT_EQ(again[i].id, markers[i].id);
  }
}

TEST(ViewpointFrusta, EdgesRunFromTheCameraThroughTheImageCorners) {
  retrieval_core::CameraIntrinsics cam = retrieval_core::CameraIntrinsics::wristCamera(0.25);
  ViewMarker view;
  view.camera = Eigen::Translation3d(0.1, 0.2, 0.3) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  view.colour = {1.0f, 0.5f, 0.0f, 1.0f};
  const auto markers = viewpointFrusta({view, view}, cam, 0.2);
  ASSERT_EQ(markers.size(), 2u);
  EXPECT_EQ(markers[1].ns, "viewpoints");
  EXPECT_EQ(markers[1].id, 1);
  const MarkerData& m = markers[0];
  EXPECT_EQ(m.type, MarkerType::kLineList);
  ASSERT_EQ(m.points.size(), 16u);
  EXPECT_TRUE(m.pose.isApprox(view.camera));
  std::vector<Eigen::Vector2d> corners;
  for (size_t i = 0; i < m.points.size(); i += 4) {
    EXPECT_TRUE(m.points[i].isZero());  // from the optical centre
    const Eigen::Vector3d c = m.points[i + 1];
    EXPECT_NEAR(c.z(), 0.2, 1e-12);
    corners.emplace_back(cam.fx * c.x() / c.z() + cam.cx, cam.fy * c.y() / c.z() + cam.cy);
    EXPECT_TRUE(m.points[i + 2].isApprox(c));  // then along the image border
  }
  const std::vector<Eigen::Vector2d> expected = {
      {-0.5, -0.5}, {cam.width - 0.5, -0.5}, {cam.width - 0.5, cam.height - 0.5}, {-0.5, cam.height - 0.5}};
  for (size_t i = 0; i < 4; ++i) EXPECT_TRUE(corners[i].isApprox(expected[i], 1e-9)) << corners[i].transpose();
  EXPECT_EQ(checkMarker(m), "");
}

TEST(ClusterMarkers, ColouredByScoreFromBlueToRed) {
  const CabinetGrid grid = CabinetGrid::forCabinet(smallCabinet(), 0.01);
  const VoxelSet low({1, 2}), high({100, 101, 102}), mid({200});
  const auto markers = clusterMarkers(grid, {{&low, 0.0}, {&high, 0.04}, {&mid, 0.02}});
  const MarkerData* l = find(markers, "fas_clusters", 0);
  const MarkerData* h = find(markers, "fas_clusters", 1);
  const MarkerData* m = find(markers, "fas_clusters", 2);
  ASSERT_TRUE(l && h && m);
  EXPECT_GT(l->colour.b, 0.9f);
  EXPECT_LT(l->colour.r, 0.1f);
  EXPECT_GT(h->colour.r, 0.9f);
  EXPECT_LT(h->colour.b, 0.1f);
  EXPECT_LT(h->colour.g, 0.1f);
  EXPECT_GT(m->colour.r, 0.9f);  // half way: yellow
  EXPECT_GT(m->colour.g, 0.9f);
  EXPECT_EQ(h->points.size(), 3u);
  const MarkerData* score = find(markers, "fas_scores", 1);
  ASSERT_TRUE(score);
  EXPECT_EQ(score->text, "2: 0.040 m2");
}

TEST(MoveMarkers, NumberedArrowsFromPickToPlace) {
  const auto markers =
      moveMarkers({{{0.1, 0.0, 0.03}, {0.3, 0.2, 0.03}, "can_1"}, {{0.2, 0.1, 0.03}, {0.4, -0.2, 0.03}, "box_2"}});
  ASSERT_EQ(markers.size(), 4u);
  const MarkerData* second = find(markers, "moves", 1);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->type, MarkerType::kArrow);
  ASSERT_EQ(second->points.size(), 2u);
  EXPECT_TRUE(second->points[0].isApprox(Eigen::Vector3d(0.2, 0.1, 0.03)));
  EXPECT_TRUE(second->points[1].isApprox(Eigen::Vector3d(0.4, -0.2, 0.03)));
  const MarkerData* label = find(markers, "move_labels", 1);
  ASSERT_TRUE(label);
  EXPECT_EQ(label->text, "2: box_2");
  for (const auto& m : markers) EXPECT_EQ(checkMarker(m), "") << m.ns << m.id;
}

TEST(CheckMarker, RefusesWhatCannotBeDrawn) {
  MarkerData good;
  good.type = MarkerType::kCube;
  good.scale = {0.1, 0.1, 0.1};
  EXPECT_EQ(checkMarker(good), "");
  MarkerData m = good;
  m.pose.translation().x() = std::nan("");
  EXPECT_NE(checkMarker(m), "");
  m = good;
  m.scale.y() = 0.0;
  EXPECT_NE(checkMarker(m), "");
  m = good;
  m.type = static_cast<MarkerType>(42);
  EXPECT_NE(checkMarker(m), "");
  m = good;
  m.type = MarkerType::kArrow;
  m.points = {Eigen::Vector3d::Zero()};
  EXPECT_NE(checkMarker(m), "");
  m = good;
  m.type = MarkerType::kCubeList;
  m.points = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()};
  m.colours = {Rgba()};
  EXPECT_NE(checkMarker(m), "");
  m = good;
  m.type = MarkerType::kText;
  EXPECT_NE(checkMarker(m), "");  // no text
  m.text = "x";
  EXPECT_EQ(checkMarker(m), "");
}

TEST(Colours, NeighboursOfTheDistinctSequenceDiffer) {
  for (size_t i = 0; i < 20; ++i) {
    const Rgba a = distinctColour(i, 1.0f), b = distinctColour(i + 1, 1.0f);
    EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 0.5f) << i;
  }
  EXPECT_EQ(scoreColour(std::nan(""), 1.0f).b, scoreColour(0.0, 1.0f).b);
  EXPECT_EQ(scoreColour(7.0, 1.0f).r, scoreColour(1.0, 1.0f).r);
}
