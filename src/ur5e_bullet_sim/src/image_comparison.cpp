#include "ur5e_bullet_sim/image_comparison.h"

#include <algorithm>
#include <cmath>

namespace ur5e_bullet_sim {

namespace {

// Signed distance (negative inside).
double signedDistance(const Primitive& prim, const Eigen::Vector3d& p) {
  const Eigen::Vector3d l = prim.pose.inverse() * p;
  const Eigen::Vector3d& h = prim.half_extents;
  double sdf;
  if (prim.type == Primitive::Type::kBox) {
    const Eigen::Vector3d q = l.cwiseAbs() - h;
    sdf = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  } else {
    const double dr = std::hypot(l.x(), l.y()) - h.x(), dz = std::abs(l.z()) - h.z();
    sdf = std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
  }
  return sdf;
}

// Whether the ray through `dir` (optical z = 1) enters a solid with this label within `window` of
// depth `depth`: sampled at 10 µm, independently of the ray casting code.
bool rayEnters(const std::vector<Primitive>& primitives, uint32_t label, const Eigen::Isometry3d& camera,
               const Eigen::Vector3d& dir, double depth, double window) {
  for (const auto& prim : primitives) {
    if (prim.label != label) continue;
    for (double t = depth - window; t <= depth + window; t += 1e-5)
      if (signedDistance(prim, camera * (t * dir)) <= 0.0) return true;
  }
  return false;
}

}  // namespace

double surfaceDistance(const Primitive& prim, const Eigen::Vector3d& p) { return std::abs(signedDistance(prim, p)); }

double surfaceDistance(const std::vector<Primitive>& primitives, uint32_t label, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& prim : primitives)
    if (prim.label == label) best = std::min(best, surfaceDistance(prim, p));
  return best;
}

ImageComparison compareWithStock(const DepthImage& stock, const DepthImage& fast,
                                 const std::vector<Primitive>& primitives, const Eigen::Isometry3d& camera,
                                 const retrieval_core::CameraIntrinsics& k, double tol) {
  ImageComparison c;
  c.pixels = stock.depth.size();
  auto point = [&](size_t i, float depth) {
    const int u = static_cast<int>(i % k.width), v = static_cast<int>(i / k.width);
    return Eigen::Vector3d(camera * (double(depth) * k.ray(u, v)));
  };
  for (size_t i = 0; i < c.pixels; ++i) {
    const float ds = stock.depth[i], df = fast.depth[i];
    const bool hs = ds > 0, hf = df > 0;
    const double fast_err = hf ? surfaceDistance(primitives, fast.label[i], point(i, df)) : 0.0;
    c.fast_surface_err = std::max(c.fast_surface_err, fast_err);
    const bool same_label = hs == hf && stock.label[i] == fast.label[i];
    const double diff = hs && hf ? std::abs(double(ds) - double(df)) : std::numeric_limits<double>::infinity();
    if (same_label) {
      c.max_depth_diff = std::max(c.max_depth_diff, diff);
      if (diff <= tol) continue;
      ++c.depth_off;
    } else {
      ++c.label_mismatch;
      if (diff <= tol) {
        ++c.seam_ties;
        continue;
      }
    }
    // Who saw the nearer thing, and is it really there?
    const bool stock_nearer = hs && (!hf || ds < df);
    if (!stock_nearer) {
      if (fast_err <= tol)
        ++c.stock_missed;
      else
        ++c.unexplained;
    } else if (surfaceDistance(primitives, stock.label[i], point(i, ds)) > tol ||
               !rayEnters(primitives, stock.label[i], camera, k.ray(int(i % k.width), int(i / k.width)), ds, 3 * tol)) {
      ++c.stock_off_surface;
    } else {
      ++c.unexplained;  // a real surface the fast camera did not report
    }
  }
  return c;
}

}  // namespace ur5e_bullet_sim
