// Plain markers <-> visualization_msgs: DELETEALL first, frame and stamp everywhere, a lossless
// round trip, and every malformed received marker refused with a reason.
#include <gtest/gtest.h>

#include <cmath>

#include "retrieval_ros/marker_builders.h"
#include "retrieval_ros/marker_conversion.h"

using namespace retrieval_ros;
using visualization_msgs::Marker;

namespace {

MarkerData sample() {
  MarkerData d =
      pointList("cells", 4, MarkerType::kCubeList, {{0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}}, 0.01, {0.1f, 0.2f, 0.3f, 0.4f});
  d.pose = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY());
  d.colours = {{1, 0, 0, 1}, {0, 1, 0, 1}};
  return d;
}

Marker validMsg() { return toMarkerMsg(sample(), "cabinet", ros::Time(5.0)); }

std::string refusal(const Marker& m) {
  MarkerAction action;
  MarkerData d;
  std::string why;
  return fromMarkerMsg(m, &action, &d, &why) ? "" : why;
}

}  // namespace

TEST(MarkerConversion, ArrayStartsWithDeleteAllAndSetsFrameAndStampEverywhere) {
  const auto array =
      toMarkerArray({sample(), textMarker("t", 0, {0, 0, 1}, 0.02, "hi", {})}, "cabinet", ros::Time(7.5));
  ASSERT_EQ(array.markers.size(), 3u);
  EXPECT_EQ(array.markers[0].action, Marker::DELETEALL);
  for (const auto& m : array.markers) {
    EXPECT_EQ(m.header.frame_id, "cabinet");
    EXPECT_EQ(m.header.stamp, ros::Time(7.5));
  }
  EXPECT_EQ(array.markers[1].action, Marker::ADD);
  EXPECT_EQ(array.markers[1].type, Marker::CUBE_LIST);
  EXPECT_EQ(array.markers[2].type, Marker::TEXT_VIEW_FACING);
  EXPECT_EQ(array.markers[2].text, "hi");
  EXPECT_NEAR(array.markers[1].pose.orientation.w, std::cos(0.15), 1e-12);
}

TEST(MarkerConversion, RoundTripKeepsEveryField) {
  const MarkerData in = sample();
  MarkerAction action;
  MarkerData out;
  std::string why;
  ASSERT_TRUE(fromMarkerMsg(toMarkerMsg(in, "world", ros::Time(1.0)), &action, &out, &why)) << why;
  EXPECT_EQ(action, MarkerAction::kAdd);
  EXPECT_EQ(out.ns, in.ns);
  EXPECT_EQ(out.id, in.id);
  EXPECT_EQ(out.type, in.type);
  EXPECT_TRUE(out.pose.isApprox(in.pose, 1e-12));
  EXPECT_TRUE(out.scale.isApprox(in.scale));
  EXPECT_FLOAT_EQ(out.colour.a, in.colour.a);
  ASSERT_EQ(out.points.size(), 2u);
  EXPECT_TRUE(out.points[1].isApprox(in.points[1]));
  ASSERT_EQ(out.colours.size(), 2u);
  EXPECT_FLOAT_EQ(out.colours[1].g, 1.0f);
}

TEST(MarkerConversion, MalformedReceivedMarkersAreRefusedWithAReason) {
  Marker m = validMsg();
  EXPECT_EQ(refusal(m), "");
  m.pose.position.y = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal(m), "");
  m = validMsg();
  m.pose.orientation.x = m.pose.orientation.y = m.pose.orientation.z = m.pose.orientation.w = 0.0;
  EXPECT_NE(refusal(m).find("quaternion"), std::string::npos);
  m = validMsg();
  m.scale.z = 0.0;
  EXPECT_NE(refusal(m).find("scale"), std::string::npos);
  m = validMsg();
  m.type = 42;
  EXPECT_NE(refusal(m).find("42"), std::string::npos);
  m = validMsg();
  m.type = Marker::MESH_RESOURCE;
  EXPECT_NE(refusal(m), "");
  m = validMsg();
  m.action = 7;
  EXPECT_NE(refusal(m).find("action"), std::string::npos);
  m = validMsg();
  m.points[0].z = std::numeric_limits<double>::infinity();
  EXPECT_NE(refusal(m), "");
  m = validMsg();
  m.colors.pop_back();
  EXPECT_NE(refusal(m), "");
}

TEST(MarkerConversion, DeletesNeedNoGeometryAndQuaternionsAreNormalised) {
  Marker del;
  del.action = Marker::DELETE;
  del.ns = "moves";
  del.id = 3;
  MarkerAction action;
  MarkerData d;
  std::string why;
  ASSERT_TRUE(fromMarkerMsg(del, &action, &d, &why)) << why;
  EXPECT_EQ(action, MarkerAction::kDelete);
  EXPECT_EQ(d.ns, "moves");
  EXPECT_EQ(d.id, 3);
  del.action = Marker::DELETEALL;
  ASSERT_TRUE(fromMarkerMsg(del, &action, &d, &why)) << why;
  EXPECT_EQ(action, MarkerAction::kDeleteAll);

  Marker m = validMsg();
  m.pose.orientation.x = m.pose.orientation.y = 0.0;
  m.pose.orientation.z = 0.0;
  m.pose.orientation.w = 2.0;  // not unit: RViz normalises it
  ASSERT_TRUE(fromMarkerMsg(m, &action, &d, &why)) << why;
  EXPECT_TRUE(d.pose.linear().isIdentity(1e-12));
}
