#include "retrieval_ros/marker_conversion.h"

#include "retrieval_ros/pose_conversion.h"

namespace retrieval_ros {

using visualization_msgs::Marker;

namespace {

std_msgs::ColorRGBA toColourMsg(const Rgba& c) {
  std_msgs::ColorRGBA m;
  m.r = c.r;
  m.g = c.g;
  m.b = c.b;
  m.a = c.a;
  return m;
}

Rgba fromColourMsg(const std_msgs::ColorRGBA& c) { return {c.r, c.g, c.b, c.a}; }

}  // namespace

Marker toMarkerMsg(const MarkerData& d, const std::string& frame, const ros::Time& stamp) {
  Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = d.ns;
  m.id = d.id;
  m.type = static_cast<int>(d.type);
  m.action = Marker::ADD;
  m.pose = toPoseMsg(d.pose);
  m.scale.x = d.scale.x();
  m.scale.y = d.scale.y();
  m.scale.z = d.scale.z();
  m.color = toColourMsg(d.colour);
  m.points.reserve(d.points.size());
  for (const Eigen::Vector3d& p : d.points) m.points.push_back(toPointMsg(p));
  for (const Rgba& c : d.colours) m.colors.push_back(toColourMsg(c));
  m.text = d.text;
  return m;
}

visualization_msgs::MarkerArray toMarkerArray(const std::vector<MarkerData>& markers, const std::string& frame,
                                              const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  Marker clear;
  clear.header.frame_id = frame;
  clear.header.stamp = stamp;
  clear.action = Marker::DELETEALL;
  out.markers.reserve(markers.size() + 1);
  out.markers.push_back(clear);
  for (const MarkerData& d : markers) out.markers.push_back(toMarkerMsg(d, frame, stamp));
  return out;
}

bool fromMarkerMsg(const Marker& m, MarkerAction* action, MarkerData* d, std::string* why) {
  switch (m.action) {
    case Marker::ADD:
      *action = MarkerAction::kAdd;
      break;  // MODIFY is the same number
    case Marker::DELETE:
      *action = MarkerAction::kDelete;
      break;
    case Marker::DELETEALL:
      *action = MarkerAction::kDeleteAll;
      break;
    default:
      *why = "unknown action " + std::to_string(m.action);
      return false;
  }
  d->ns = m.ns;
  d->id = m.id;
  if (*action != MarkerAction::kAdd) return true;
  if (!isKnownMarkerType(m.type)) {
    *why = "type " + std::to_string(m.type) + " is not drawn (known: ARROW to TEXT_VIEW_FACING)";
    return false;
  }
  d->type = static_cast<MarkerType>(m.type);
  if (!fromPoseMsg(m.pose, &d->pose)) {
    *why = "pose is not finite or its quaternion is zero";
    return false;
  }
  d->scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
  d->colour = fromColourMsg(m.color);
  d->points.clear();
  d->points.reserve(m.points.size());
  for (const auto& p : m.points) d->points.push_back(fromPointMsg(p));
  d->colours.clear();
  for (const auto& c : m.colors) d->colours.push_back(fromColourMsg(c));
  d->text = m.text;
  *why = checkMarker(*d);
  return why->empty();
}

}  // namespace retrieval_ros
