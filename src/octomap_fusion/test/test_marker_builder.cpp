// The shell's RViz markers: every occupied cell, unobserved blocks, one primitive and one label per object.
#include <gtest/gtest.h>

#include "marker_builder.h"

using retrieval_core::CellState;
using visualization_msgs::Marker;

TEST(MarkerBuilder, ShowsOccupiedCellsUnobservedBlocksAndObjects) {
  retrieval_core::Cabinet cab;
  cab.depth = 0.08, cab.width = 0.08, cab.height = 0.08;
  retrieval_core::WorldModel map(cab, 0.01);  // 8 x 8 x 8 cells, all unobserved
  // Observe the lower half (k < 4) as free, with three occupied cells.
  for (uint32_t c = 0; c < map.grid().size(); ++c)
    if (map.grid().cell(c).z() < 4) map.setState(c, CellState::kFree);
  for (int i = 0; i < 3; ++i) map.setState(map.grid().linear(i, 0, 0), CellState::kOccupied);
  retrieval_core::ObjectEstimate e;
  e.label = 7;
  e.model.name = "can";
  e.model.cls = "soup_can";
  e.model.size = {0.02, 0.02, 0.03};
  e.model.pose = {0.04, 0.0, 0.0};
  map.objects.push_back(e);

  const auto out = octomap_fusion::buildMarkers(map, "cabinet", ros::Time(1.0), 4);
  size_t occupied = 0, unobserved = 0, cylinders = 0, texts = 0;
  EXPECT_EQ(out.markers.front().action, Marker::DELETEALL);
  for (const auto& m : out.markers) {
    if (m.action == Marker::DELETEALL) continue;
    EXPECT_EQ(m.header.frame_id, "cabinet");
    if (m.ns == "occupied") occupied += m.points.size();
    if (m.ns == "unobserved") unobserved += m.points.size();
    if (m.type == Marker::CYLINDER) {
      ++cylinders;
      EXPECT_EQ(m.id, 7);
      EXPECT_DOUBLE_EQ(m.pose.position.z, 0.015);
    }
    if (m.type == Marker::TEXT_VIEW_FACING) {
      ++texts;
      EXPECT_NE(m.text.find("soup_can"), std::string::npos);
    }
  }
  EXPECT_EQ(occupied, 3u);
  EXPECT_EQ(unobserved, 4u);  // the upper layer of 2 x 2 x 2 blocks of 4 cells
  EXPECT_EQ(cylinders, 1u);
  EXPECT_EQ(texts, 1u);
}
