#include "retrieval_core/scene.h"

#include <algorithm>
#include <cmath>

namespace retrieval_core {

const char* shapeName(ShapeType shape) { return shape == ShapeType::kBox ? "box" : "cylinder"; }

Eigen::Isometry3d Cabinet::pose() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

bool Cabinet::containsInner(const Eigen::Vector3d& p, double margin) const {
  return p.x() >= margin && p.x() <= depth - margin && std::abs(p.y()) <= 0.5 * width - margin &&
         p.z() >= margin && p.z() <= height - margin;
}

double SceneObject::footprintRadius() const {
  return shape == ShapeType::kCylinder ? radius() : 0.5 * std::hypot(size.x(), size.y());
}

Eigen::Isometry3d SceneObject::poseInCabinet() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
  t.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

bool SceneObject::footprintContains(double px, double py, double margin) const {
  const double dx = px - pose.x, dy = py - pose.y;
  if (shape == ShapeType::kCylinder) return std::hypot(dx, dy) <= radius() + margin;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  const double qx = std::max(std::abs(lx) - 0.5 * size.x(), 0.0), qy = std::max(std::abs(ly) - 0.5 * size.y(), 0.0);
  return std::hypot(qx, qy) <= margin;
}

SceneObject grownBy(SceneObject o, double margin) {
  o.size += Eigen::Vector3d(2.0 * margin, 2.0 * margin, margin);
  return o;
}

const SceneObject* Scene::target() const {
  int i = targetIndex();
  return i < 0 ? nullptr : &objects[i];
}

int Scene::targetIndex() const {
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].target) return static_cast<int>(i);
  return -1;
}

const SceneObject* Scene::find(const std::string& name) const {
  for (const auto& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

namespace {

using Vec2 = Eigen::Vector2d;

// Corners of a box footprint in the cabinet frame.
std::array<Vec2, 4> boxCorners(const SceneObject& o) {
  const double c = std::cos(o.pose.yaw), s = std::sin(o.pose.yaw);
  const Vec2 ex(c * 0.5 * o.size.x(), s * 0.5 * o.size.x()), ey(-s * 0.5 * o.size.y(), c * 0.5 * o.size.y());
  const Vec2 p(o.pose.x, o.pose.y);
  return {p + ex + ey, p - ex + ey, p - ex - ey, p + ex - ey};
}

double segmentPointDistance(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Distance between two convex polygons (negative when they overlap), by separating axes + edge distances.
double polygonDistance(const std::array<Vec2, 4>& a, const std::array<Vec2, 4>& b) {
  auto separated = [](const std::array<Vec2, 4>& p, const std::array<Vec2, 4>& q) {
    for (int i = 0; i < 4; ++i) {
      const Vec2 e = p[(i + 1) % 4] - p[i];
      const Vec2 n(-e.y(), e.x());
      double pmin = 1e18, pmax = -1e18, qmin = 1e18, qmax = -1e18;
      for (const auto& v : p) { pmin = std::min(pmin, n.dot(v)); pmax = std::max(pmax, n.dot(v)); }
      for (const auto& v : q) { qmin = std::min(qmin, n.dot(v)); qmax = std::max(qmax, n.dot(v)); }
      if (pmax < qmin || qmax < pmin) return true;
    }
    return false;
  };
  if (!separated(a, b) && !separated(b, a)) return -1.0;
  double d = 1e18;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      d = std::min(d, segmentPointDistance(a[i], a[(i + 1) % 4], b[j]));
      d = std::min(d, segmentPointDistance(b[i], b[(i + 1) % 4], a[j]));
    }
  return d;
}

}  // namespace

bool footprintsOverlap(const SceneObject& a, const SceneObject& b, double clearance) {
  const double gap = 2.0 * clearance;
  const bool ac = a.shape == ShapeType::kCylinder, bc = b.shape == ShapeType::kCylinder;
  if (ac && bc) return std::hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y) < a.radius() + b.radius() + gap;
  if (ac || bc) {
    const SceneObject& cyl = ac ? a : b;
    const SceneObject& box = ac ? b : a;
    // footprintContains measures distance from the box outline.
    return box.footprintContains(cyl.pose.x, cyl.pose.y, cyl.radius() + gap - 1e-12);
  }
  return polygonDistance(boxCorners(a), boxCorners(b)) < gap;
}

}  // namespace retrieval_core
