#include "ur5e_bullet_sim/ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace ur5e_bullet_sim {

double intersectBox(const Eigen::Vector3d& half, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t_in = -std::numeric_limits<double>::infinity(), t_out = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > half[i]) return -1.0;
      continue;
    }
    const double inv = 1.0 / d[i];
    double t0 = (-half[i] - o[i]) * inv, t1 = (half[i] - o[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
    if (t_in > t_out) return -1.0;
  }
  return t_in > 0.0 ? t_in : -1.0;  // a camera inside a solid sees nothing of it
}

double intersectCylinder(double r, double hh, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double best = -1.0;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-18) {
    const double b = o.x() * d.x() + o.y() * d.y();  // half of the usual b
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / a;
      if (t > 0.0 && std::abs(o.z() + t * d.z()) <= hh) best = t;
    }
  }
  if (std::abs(d.z()) > 1e-12) {
    for (double cap : {-hh, hh}) {
      const double t = (cap - o.z()) / d.z();
      if (t <= 0.0 || (best > 0.0 && t >= best)) continue;
      const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
      if (x * x + y * y <= r * r) best = t;
    }
  }
  return best;
}

namespace {

// A primitive prepared for one capture: in its own frame the ray through pixel (u, v) is
// origin + t * (dir0 + u * du + v * dv), with t the depth along the optical axis.
struct Prepared {
  const Primitive* primitive;
  Eigen::Vector3d origin, dir0, du, dv;
  double min_depth;    // no point of the primitive is nearer (along the optical axis)
  int u0, u1, v0, v1;  // pixel rectangle its bounding box covers (inclusive)
};

Prepared prepare(const Primitive& p, const Eigen::Isometry3d& camera_in_base,
                 const retrieval_core::CameraIntrinsics& k) {
  Prepared out;
  out.primitive = &p;
  const Eigen::Isometry3d camera_in_prim = p.pose.inverse() * camera_in_base;
  const Eigen::Matrix3d& r = camera_in_prim.linear();
  out.origin = camera_in_prim.translation();
  out.du = r.col(0) / k.fx;
  out.dv = r.col(1) / k.fy;
  out.dir0 = r.col(2) - k.cx * out.du - k.cy * out.dv;

  const Eigen::Isometry3d prim_in_camera = camera_in_base.inverse() * p.pose;
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300, zmin = 1e300;
  bool behind = false;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner(i & 1 ? p.half_extents.x() : -p.half_extents.x(),
                                 i & 2 ? p.half_extents.y() : -p.half_extents.y(),
                                 i & 4 ? p.half_extents.z() : -p.half_extents.z());
    const Eigen::Vector3d c = prim_in_camera * corner;
    zmin = std::min(zmin, c.z());
    if (c.z() < 1e-6) {
      behind = true;
      continue;
    }
    const double u = k.fx * c.x() / c.z() + k.cx, v = k.fy * c.y() / c.z() + k.cy;
    umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  }
  out.min_depth = zmin;
  if (behind) {  // the box reaches behind the image plane: its projection is unbounded
    out.u0 = 0, out.v0 = 0, out.u1 = k.width - 1, out.v1 = k.height - 1;
  } else {
    out.u0 = std::max(0, static_cast<int>(std::floor(umin)) - 1);
    out.v0 = std::max(0, static_cast<int>(std::floor(vmin)) - 1);
    out.u1 = std::min(k.width - 1, static_cast<int>(std::ceil(umax)) + 1);
    out.v1 = std::min(k.height - 1, static_cast<int>(std::ceil(vmax)) + 1);
  }
  return out;
}

void castRows(const std::vector<Prepared>& prims, const retrieval_core::CameraIntrinsics& k, int first_row, int step,
              DepthImage& image) {
  std::vector<const Prepared*> row_prims;
  for (int v = first_row; v < k.height; v += step) {
    row_prims.clear();
    for (const auto& p : prims)
      if (v >= p.v0 && v <= p.v1) row_prims.push_back(&p);
    for (int u = 0; u < k.width; ++u) {
      double best = std::numeric_limits<double>::infinity();
      uint32_t label = 0;
      for (const Prepared* p : row_prims) {
        if (p->min_depth >= best) break;  // sorted by min_depth: nothing further can be nearer
        if (u < p->u0 || u > p->u1) continue;
        const Eigen::Vector3d d = p->dir0 + u * p->du + v * p->dv;
        const Primitive& prim = *p->primitive;
        const double t = prim.type == Primitive::Type::kBox
                             ? intersectBox(prim.half_extents, p->origin, d)
                             : intersectCylinder(prim.half_extents.x(), prim.half_extents.z(), p->origin, d);
        if (t > 0.0 && t < best) best = t, label = prim.label;
      }
      const size_t i = static_cast<size_t>(v) * k.width + u;
      if (best >= k.min_range && best <= k.max_range) {
        image.depth[i] = static_cast<float>(best);
        image.label[i] = label;
      }
    }
  }
}

}  // namespace

DepthImage castPrimitives(const std::vector<Primitive>& primitives, const Eigen::Isometry3d& camera_in_base,
                          const retrieval_core::CameraIntrinsics& k, int threads) {
  DepthImage image;
  image.width = k.width;
  image.height = k.height;
  image.depth.assign(static_cast<size_t>(k.width) * k.height, 0.0f);
  image.label.assign(image.depth.size(), 0);

  std::vector<Prepared> prims;
  prims.reserve(primitives.size());
  for (const auto& p : primitives) {
    Prepared q = prepare(p, camera_in_base, k);
    if (q.min_depth <= k.max_range && q.u0 <= q.u1 && q.v0 <= q.v1) prims.push_back(q);
  }
  std::sort(prims.begin(), prims.end(), [](const Prepared& a, const Prepared& b) { return a.min_depth < b.min_depth; });

  threads = std::max(1, std::min(threads, k.height));
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t)
    workers.emplace_back(castRows, std::cref(prims), std::cref(k), t, threads, std::ref(image));
  castRows(prims, k, 0, threads, image);
  for (auto& w : workers) w.join();
  return image;
}

}  // namespace ur5e_bullet_sim
