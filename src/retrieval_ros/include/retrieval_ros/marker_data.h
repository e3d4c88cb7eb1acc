// RViz markers as plain data, without ROS: what the shells build (marker_builders.h), publish
// (marker_conversion.h turns them into visualization_msgs) and what retrieval_viz draws. The
// meaning of every field is visualization_msgs/Marker's, in one frame the publisher chooses.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace retrieval_ros {

struct Rgba {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;
};

// The marker types with visualization_msgs/Marker's numbers (MESH_RESOURCE and TRIANGLE_LIST are
// not drawn here).
enum class MarkerType : int {
  kArrow = 0,
  kCube = 1,
  kSphere = 2,
  kCylinder = 3,
  kLineStrip = 4,
  kLineList = 5,
  kCubeList = 6,
  kSphereList = 7,
  kPoints = 8,
  kText = 9,  // TEXT_VIEW_FACING
};
// False for any other number (a received marker of an unknown type).
bool isKnownMarkerType(int type);
const char* markerTypeName(MarkerType type);

struct MarkerData {
  std::string ns;
  int id = 0;
  MarkerType type = MarkerType::kCube;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // CUBE/SPHERE/CYLINDER: full extents; *_LIST: each element's size; LINE_*: x = line width;
  // ARROW with two points: x shaft diameter, y head diameter, z head length (0 = default); ARROW
  // without points: x length, y and z width; TEXT: z = letter height.
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Rgba colour;
  std::vector<Eigen::Vector3d> points;  // lists, lines, arrows (in the marker's pose)
  std::vector<Rgba> colours;            // one per point, or empty for `colour` everywhere
  std::string text;
};

// "" when the marker can be drawn, else why not (non-finite pose, scale, points or colours, a
// scale that makes it invisible, an arrow with other than 0 or 2 points, per-point colours that
// do not match the points, an empty text).
std::string checkMarker(const MarkerData& marker);

}  // namespace retrieval_ros
