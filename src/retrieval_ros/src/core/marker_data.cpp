#include "retrieval_ros/marker_data.h"

#include <cmath>

namespace retrieval_ros {

namespace {

bool finite(const Rgba& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

}  // namespace

bool isKnownMarkerType(int type) {
  return type >= static_cast<int>(MarkerType::kArrow) && type <= static_cast<int>(MarkerType::kText);
}

const char* markerTypeName(MarkerType type) {
  switch (type) {
    case MarkerType::kArrow:
      return "ARROW";
    case MarkerType::kCube:
      return "CUBE";
    case MarkerType::kSphere:
      return "SPHERE";
    case MarkerType::kCylinder:
      return "CYLINDER";
    case MarkerType::kLineStrip:
      return "LINE_STRIP";
    case MarkerType::kLineList:
      return "LINE_LIST";
    case MarkerType::kCubeList:
      return "CUBE_LIST";
    case MarkerType::kSphereList:
      return "SPHERE_LIST";
    case MarkerType::kPoints:
      return "POINTS";
    case MarkerType::kText:
      return "TEXT_VIEW_FACING";
  }
  return "unknown";
}

std::string checkMarker(const MarkerData& m) {
  if (!isKnownMarkerType(static_cast<int>(m.type))) return "unknown type " + std::to_string(static_cast<int>(m.type));
  if (!m.pose.matrix().allFinite()) return "pose is not finite";
  if (!m.scale.allFinite()) return "scale is not finite";
  if (!finite(m.colour)) return "colour is not finite";
  for (const Eigen::Vector3d& p : m.points)
    if (!p.allFinite()) return "a point is not finite";
  if (!m.colours.empty() && m.colours.size() != m.points.size())
    return std::to_string(m.colours.size()) + " colours for " + std::to_string(m.points.size()) + " points";
  for (const Rgba& c : m.colours)
    if (!finite(c)) return "a point colour is not finite";
  const Eigen::Vector3d& s = m.scale;
  switch (m.type) {
    case MarkerType::kCube:
    case MarkerType::kSphere:
    case MarkerType::kCylinder:
    case MarkerType::kCubeList:
    case MarkerType::kSphereList:
      if (!(s.minCoeff() > 0.0)) return "scale must be > 0 on every axis";
      break;
    case MarkerType::kPoints:
      if (!(s.x() > 0.0 && s.y() > 0.0)) return "scale.x and scale.y must be > 0";
      break;
    case MarkerType::kLineStrip:
    case MarkerType::kLineList:
      if (!(s.x() > 0.0)) return "scale.x (line width) must be > 0";
      break;
    case MarkerType::kArrow:
      if (m.points.size() != 0 && m.points.size() != 2) return "an arrow takes 0 or 2 points";
      if (m.points.empty() ? !(s.minCoeff() > 0.0) : !(s.x() > 0.0 && s.y() > 0.0 && s.z() >= 0.0))
        return "arrow scale must be > 0";
      break;
    case MarkerType::kText:
      if (!(s.z() > 0.0)) return "scale.z (letter height) must be > 0";
      if (m.text.empty()) return "text is empty";
      break;
  }
  return "";
}

}  // namespace retrieval_ros
