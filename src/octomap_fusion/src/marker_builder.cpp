#include "marker_builder.h"

#include <tf2/LinearMath/Quaternion.h>

namespace octomap_fusion {

using retrieval_core::CellState;
using visualization_msgs::Marker;

namespace {

Marker base(const std::string& frame, const ros::Time& stamp, const std::string& ns, int id, int type) {
  Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

geometry_msgs::Point point(const Eigen::Vector3d& p) {
  geometry_msgs::Point q;
  q.x = p.x();
  q.y = p.y();
  q.z = p.z();
  return q;
}

}  // namespace

visualization_msgs::MarkerArray buildMarkers(const retrieval_core::WorldModel& map, const std::string& frame,
                                             const ros::Time& stamp, int stride) {
  visualization_msgs::MarkerArray out;
  Marker clear;
  clear.header.frame_id = frame;
  clear.header.stamp = stamp;
  clear.action = Marker::DELETEALL;  // objects come and go (picked, placed)
  out.markers.push_back(clear);

  const auto& g = map.grid();
  Marker occ = base(frame, stamp, "occupied", 0, Marker::CUBE_LIST);
  occ.scale.x = occ.scale.y = occ.scale.z = g.resolution;
  occ.color.r = 0.1f, occ.color.g = 0.4f, occ.color.b = 0.9f, occ.color.a = 1.0f;
  for (uint32_t c = 0; c < g.size(); ++c)
    if (map.state(c) == CellState::kOccupied) occ.points.push_back(point(g.centre(c)));
  out.markers.push_back(occ);

  stride = std::max(1, stride);
  Marker unk = base(frame, stamp, "unobserved", 0, Marker::CUBE_LIST);
  unk.scale.x = unk.scale.y = unk.scale.z = g.resolution * stride * 0.9;
  unk.color.r = 0.9f, unk.color.g = 0.5f, unk.color.b = 0.1f, unk.color.a = 0.25f;
  for (int k0 = 0; k0 < g.nz; k0 += stride)
    for (int j0 = 0; j0 < g.ny; j0 += stride)
      for (int i0 = 0; i0 < g.nx; i0 += stride) {
        int unseen = 0, all = 0;
        for (int k = k0; k < std::min(g.nz, k0 + stride); ++k)
          for (int j = j0; j < std::min(g.ny, j0 + stride); ++j)
            for (int i = i0; i < std::min(g.nx, i0 + stride); ++i, ++all)
              unseen += map.state(g.linear(i, j, k)) == CellState::kUnobserved;
        if (2 * unseen > all) {
          const double h = 0.5 * stride * g.resolution;
          unk.points.push_back(point(g.origin + Eigen::Vector3d(i0 * g.resolution + h, j0 * g.resolution + h, k0 * g.resolution + h)));
        }
      }
  out.markers.push_back(unk);

  for (const auto& e : map.objects) {
    const auto& o = e.model;
    Marker m = base(frame, stamp, "objects", e.label,
                    o.shape == retrieval_core::ShapeType::kBox ? Marker::CUBE : Marker::CYLINDER);
    m.pose.position = point(Eigen::Vector3d(o.pose.x, o.pose.y, 0.5 * o.height()));
    tf2::Quaternion q;
    q.setRPY(0.0, 0.0, o.pose.yaw);
    m.pose.orientation.x = q.x(), m.pose.orientation.y = q.y(), m.pose.orientation.z = q.z(), m.pose.orientation.w = q.w();
    m.scale.x = o.size.x(), m.scale.y = o.size.y(), m.scale.z = o.size.z();
    m.color.r = o.target ? 0.9f : 0.2f, m.color.g = o.target ? 0.1f : 0.8f, m.color.b = 0.2f, m.color.a = 0.6f;
    out.markers.push_back(m);
    Marker t = base(frame, stamp, "labels", e.label, Marker::TEXT_VIEW_FACING);
    t.pose.position = point(Eigen::Vector3d(o.pose.x, o.pose.y, o.height() + 0.03));
    t.scale.z = 0.025;
    t.color.r = t.color.g = t.color.b = t.color.a = 1.0f;
    char seen[32];
    std::snprintf(seen, sizeof(seen), " (%.0f%%)", 100.0 * e.seen_fraction);
    t.text = o.name + " [" + o.cls + "]" + seen;
    out.markers.push_back(t);
  }
  return out;
}

}  // namespace octomap_fusion
