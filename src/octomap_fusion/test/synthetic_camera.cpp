#include "synthetic_camera.h"

#include <cmath>
#include <limits>

namespace octomap_fusion_test {

using retrieval_core::Scene;
using retrieval_core::SceneObject;
using retrieval_core::ShapeType;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double rayBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double t0 = 0.0, t1 = kInf;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (o[i] < lo[i] || o[i] > hi[i]) return kInf;
      continue;
    }
    double a = (lo[i] - o[i]) / d[i], b = (hi[i] - o[i]) / d[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return kInf;
  }
  return t0;
}

double rayObject(const SceneObject& obj, const Eigen::Vector3d& o_c, const Eigen::Vector3d& d_c) {
  const Eigen::Isometry3d inv = obj.poseInCabinet().inverse();
  const Eigen::Vector3d o = inv * o_c, d = inv.linear() * d_c;
  const double h = obj.height();
  if (obj.shape == ShapeType::kBox) {
    const Eigen::Vector3d half(0.5 * obj.size.x(), 0.5 * obj.size.y(), 0.0);
    return rayBox(o, d, Eigen::Vector3d(-half.x(), -half.y(), 0.0), Eigen::Vector3d(half.x(), half.y(), h));
  }
  const double r = obj.radius();
  double best = kInf;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-15) {
    const double b = o.x() * d.x() + o.y() * d.y(), c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;
      const double z = o.z() + t * d.z();
      if (t > 0.0 && z >= 0.0 && z <= h) best = t;
    }
  }
  if (std::abs(d.z()) > 1e-15) {
    const double t = (h - o.z()) / d.z();
    const Eigen::Vector3d p = o + t * d;
    if (t > 0.0 && p.x() * p.x() + p.y() * p.y() <= r * r) best = std::min(best, t);
  }
  return best;
}
}  // namespace

Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY();
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);  // points down in the image
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

double castRay(const Scene& scene, const Eigen::Vector3d& o, const Eigen::Vector3d& d, uint32_t* label, bool walls) {
  double best = kInf;
  uint32_t best_label = 0;
  if (walls) {
    const auto& c = scene.cabinet;
    const double w = 0.5 * c.width, t = c.wall_thickness;
    const Eigen::Vector3d boxes[5][2] = {
        {{0, -w - t, -t}, {c.depth + t, w + t, 0}},                 // floor
        {{0, -w - t, c.height}, {c.depth + t, w + t, c.height + t}},  // top
        {{0, w, -t}, {c.depth + t, w + t, c.height + t}},           // left
        {{0, -w - t, -t}, {c.depth + t, -w, c.height + t}},         // right
        {{c.depth, -w - t, -t}, {c.depth + t, w + t, c.height + t}}};  // back
    for (const auto& b : boxes) best = std::min(best, rayBox(o, d, b[0], b[1]));
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const double t = rayObject(scene.objects[i], o, d);
    if (t < best) {
      best = t;
      best_label = static_cast<uint32_t>(Scene::labelOf(i));
    }
  }
  if (label) *label = best_label;
  return best;
}

retrieval_core::LabelledCloud render(const Scene& scene, const Eigen::Isometry3d& sensor_in_cabinet,
                                     const retrieval_core::CameraIntrinsics& cam, bool walls) {
  retrieval_core::LabelledCloud cloud;
  cloud.sensor_in_base = scene.cabinet.pose() * sensor_in_cabinet;
  const Eigen::Vector3d o = sensor_in_cabinet.translation();
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d ray_optical = cam.ray(u, v);
      const Eigen::Vector3d d = (sensor_in_cabinet.linear() * ray_optical).normalized();
      uint32_t label = 0;
      const double t = castRay(scene, o, d, &label, walls);
      if (!std::isfinite(t)) continue;
      const Eigen::Vector3d p_optical = ray_optical.normalized() * t;
      if (p_optical.z() < cam.min_range || p_optical.z() > cam.max_range) continue;
      cloud.points.push_back(p_optical.cast<float>());
      cloud.labels.push_back(label);
    }
  return cloud;
}

Scene benchScene(bool large) {
  Scene s;
  s.name = large ? "bench_large" : "bench_small";
  s.cabinet.depth = large ? 0.9 : 0.6;
  s.cabinet.width = large ? 1.2 : 0.9;
  s.cabinet.height = large ? 0.55 : 0.4;
  auto add = [&](const char* name, const char* cls, ShapeType shape, Eigen::Vector3d size, double x, double y,
                 double yaw) {
    SceneObject o;
    o.name = name;
    o.cls = cls;
    o.shape = shape;
    o.size = size;
    o.pose = {x, y, yaw};
    s.objects.push_back(o);
  };
  const double k = large ? 1.0 : 0.7;
  add("can_1", "soup_can", ShapeType::kCylinder, {0.068, 0.068, 0.10}, 0.25 * k + 0.1, -0.20 * k, 0.0);
  add("mustard", "mustard_bottle", ShapeType::kCylinder, {0.08, 0.08, 0.19}, 0.40 * k + 0.1, 0.10 * k, 0.0);
  add("crackers", "cracker_box", ShapeType::kBox, {0.16, 0.06, 0.21}, 0.55 * k + 0.1, -0.05 * k, 0.4);
  add("can_2", "soup_can", ShapeType::kCylinder, {0.068, 0.068, 0.10}, 0.30 * k + 0.1, 0.30 * k, 0.0);
  add("sugar", "sugar_box", ShapeType::kBox, {0.09, 0.04, 0.18}, 0.62 * k + 0.1, 0.28 * k, -0.3);
  s.objects.back().target = true;
  return s;
}

}  // namespace octomap_fusion_test
