#include "retrieval_core/arm_clearance.h"

#include <algorithm>
#include <cmath>

namespace retrieval_core {

namespace {

OrientedBox makeBox(const std::string& name, const Eigen::Isometry3d& cabinet_pose, const Eigen::Vector3d& lo,
                    const Eigen::Vector3d& hi) {
  OrientedBox b;
  b.name = name;
  b.pose = cabinet_pose * Eigen::Translation3d(0.5 * (lo + hi));
  b.size = hi - lo;
  return b;
}

// Distance from a point to an axis-aligned box of half extents h centred at the origin.
double pointBoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& h) {
  return (p.cwiseAbs() - h).cwiseMax(0.0).norm();
}

// Does the segment a-b meet the axis-aligned box of half extents h (slab test)?
bool segmentHitsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& h) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d d = b - a;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (std::abs(a[i]) > h[i]) return false;
      continue;
    }
    double ta = (-h[i] - a[i]) / d[i], tb = (h[i] - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

std::vector<OrientedBox> cabinetWallBoxes(const Cabinet& c) {
  const Eigen::Isometry3d p = c.pose();
  const double t = c.wall_thickness, d = c.depth, hw = 0.5 * c.width, h = c.height;
  return {makeBox("floor", p, {0.0, -hw - t, -t}, {d + t, hw + t, 0.0}),
          makeBox("back", p, {d, -hw - t, -t}, {d + t, hw + t, h + t}),
          makeBox("left", p, {0.0, hw, -t}, {d + t, hw + t, h + t}),
          makeBox("right", p, {0.0, -hw - t, -t}, {d + t, -hw, h + t}),
          makeBox("top", p, {0.0, -hw - t, h}, {d + t, hw + t, h + t})};
}

bool capsuleClearsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, const OrientedBox& box,
                      double margin) {
  const Eigen::Isometry3d inv = box.pose.inverse();
  const Eigen::Vector3d la = inv * a, lb = inv * b, h = 0.5 * box.size;
  const double needed = radius + margin;
  // Quick exits: far from the box grown by `needed`, or through the box itself.
  if (!segmentHitsBox(la, lb, h + Eigen::Vector3d::Constant(needed))) return true;
  if (segmentHitsBox(la, lb, h)) return false;
  // The point-box distance is convex along the segment: golden-section search for its minimum.
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0, hi = 1.0;
  auto dist = [&](double s) { return pointBoxDistance(la + s * (lb - la), h); };
  double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo), f1 = dist(m1), f2 = dist(m2);
  for (int i = 0; i < 60 && hi - lo > 1e-9; ++i) {
    if (f1 < f2) {
      hi = m2, m2 = m1, f2 = f1, m1 = hi - g * (hi - lo), f1 = dist(m1);
    } else {
      lo = m1, m1 = m2, f1 = f2, m2 = lo + g * (hi - lo), f2 = dist(m2);
    }
  }
  return std::min({f1, f2, dist(0.0), dist(1.0)}) > needed;
}

bool boxesClear(const OrientedBox& a, const OrientedBox& b, double margin) {
  const Eigen::Vector3d ha = 0.5 * a.size + Eigen::Vector3d::Constant(margin), hb = 0.5 * b.size;
  const Eigen::Vector3d d = b.pose.translation() - a.pose.translation();
  // Bounding spheres apart: clear (most link/wall pairs end here).
  const double reach = ha.norm() + hb.norm();
  if (d.squaredNorm() > reach * reach) return true;
  const Eigen::Matrix3d ra = a.pose.linear(), rb = b.pose.linear();
  auto separates = [&](const Eigen::Vector3d& n) {
    const double pa = (ra.transpose() * n).cwiseAbs().dot(ha), pb = (rb.transpose() * n).cwiseAbs().dot(hb);
    return std::abs(d.dot(n)) > pa + pb;
  };
  for (int i = 0; i < 3; ++i)
    if (separates(ra.col(i)) || separates(rb.col(i))) return true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = ra.col(i).cross(rb.col(j));
      if (c.squaredNorm() > 1e-12 && separates(c.normalized())) return true;
    }
  return false;
}

bool armClearsBoxes(const UR5eModel& model, const JointVector& q, const std::vector<OrientedBox>& boxes, double margin,
                    std::string* hit) {
  const auto poses = model.shapePoses(q);
  const auto& shapes = model.collisionShapes();
  for (size_t i = 0; i < shapes.size(); ++i) {
    const LinkShape& s = shapes[i];
    const Eigen::Vector3d half_axis = poses[i].linear().col(2) * (0.5 * s.length);
    OrientedBox shape_box{s.link, poses[i], s.box_size};
    for (const OrientedBox& box : boxes) {
      const bool clear = s.type == LinkShape::Type::kCapsule
                             ? capsuleClearsBox(poses[i].translation() - half_axis,
                                                poses[i].translation() + half_axis, s.radius, box, margin)
                             : boxesClear(shape_box, box, margin);
      if (!clear) {
        if (hit) *hit = s.link + "/" + box.name;
        return false;
      }
    }
  }
  return true;
}

}  // namespace retrieval_core
