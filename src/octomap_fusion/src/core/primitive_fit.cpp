#include "octomap_fusion/primitive_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>

namespace octomap_fusion {

using retrieval_core::SceneObject;
using retrieval_core::ShapeType;

namespace {

constexpr double kTopBand = 0.008;  // m below the highest point that still counts as the top face
constexpr double kMaxRadius = 0.25;  // m; no object in a cabinet is wider: a larger circle is a straight face

double topOf(const std::vector<Eigen::Vector3f>& pts) {
  double z = 0.0;
  for (const auto& p : pts) z = std::max(z, static_cast<double>(p.z()));
  return z;
}

std::vector<Eigen::Vector2d> sidePoints(const std::vector<Eigen::Vector3f>& pts, double top) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : pts)
    if (p.z() < top - kTopBand) out.emplace_back(p.x(), p.y());
  return out;
}

// Circle through 2-D points: algebraic (Kasa) start, then Gauss-Newton on the geometric distance,
// which stays unbiased on the short arcs a single view gives.
bool fitCircle(const std::vector<Eigen::Vector2d>& pts, Eigen::Vector2d& c, double& r) {
  if (pts.size() < 3) return false;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const auto& p0 : pts) {
    const Eigen::Vector2d p = p0 - mean;
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    ata += row * row.transpose();
    atb += row * p.squaredNorm();
  }
  const Eigen::Vector3d s = ata.ldlt().solve(atb);
  c = mean + 0.5 * s.head<2>();
  r = std::sqrt(std::max(s.z() + 0.25 * s.head<2>().squaredNorm(), 1e-12));
  if (!c.allFinite() || !std::isfinite(r)) return false;
  for (int it = 0; it < 20; ++it) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const auto& p : pts) {
      const Eigen::Vector2d d = p - c;
      const double n = std::max(d.norm(), 1e-12);
      const Eigen::Vector3d j(-d.x() / n, -d.y() / n, -1.0);
      jtj += j * j.transpose();
      jtr += j * (n - r);
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite()) break;
    c += step.head<2>();
    r += step.z();
    if (step.norm() < 1e-9) break;
  }
  return c.allFinite() && std::isfinite(r) && r > 0.0;
}

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Distance from a local 2-D point to the boundary of the rectangle [-a, a] x [-b, b].
double rectBoundaryDistance(double x, double y, double a, double b) {
  const double dx = std::abs(x) - a, dy = std::abs(y) - b;
  if (dx > 0.0 || dy > 0.0) return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
  return std::min(-dx, -dy);
}

double wrapQuarter(double yaw) {  // a box's yaw is defined up to quarter turns (with sizes swapped)
  while (yaw > M_PI / 4) yaw -= M_PI / 2;
  while (yaw <= -M_PI / 4) yaw += M_PI / 2;
  return yaw;
}

}  // namespace

PrimitiveFit fitCylinder(const std::vector<Eigen::Vector3f>& pts) {
  PrimitiveFit f;
  if (pts.size() < 5) return f;
  const double top = topOf(pts);
  const std::vector<Eigen::Vector2d> side = sidePoints(pts, top);
  Eigen::Vector2d c;
  double r = 0.0;
  if (side.size() >= 10 && fitCircle(side, c, r)) {
    double ss = 0.0;
    for (const auto& p : side) ss += std::pow((p - c).norm() - r, 2);
    f.residual = std::sqrt(ss / side.size());
  } else {
    // Only the top is seen: its centroid and farthest point.
    c.setZero();
    for (const auto& p : pts) c += Eigen::Vector2d(p.x(), p.y());
    c /= static_cast<double>(pts.size());
    for (const auto& p : pts) r = std::max(r, (Eigen::Vector2d(p.x(), p.y()) - c).norm());
    f.residual = 0.5 * r;  // weak evidence for either shape
  }
  f.model.shape = ShapeType::kCylinder;
  f.model.size = Eigen::Vector3d(2 * r, 2 * r, top);
  f.model.pose = {c.x(), c.y(), 0.0};
  // A flat face fits a huge circle with a tiny residual: a cylinder is no wider than the points
  // spread (a quarter arc spreads r * sqrt(2)), and holds them all.
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  size_t outside = 0;
  for (const auto& p : pts) {
    const Eigen::Vector2d q(p.x(), p.y());
    lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    outside += (q - c).norm() > r + 0.005;
  }
  f.valid = r > 0.0 && r <= kMaxRadius && r <= (hi - lo).norm() && outside <= pts.size() / 50 && top > 0.0;
  return f;
}

PrimitiveFit fitBox(const std::vector<Eigen::Vector3f>& pts) {
  PrimitiveFit f;
  if (pts.size() < 5) return f;
  const double top = topOf(pts);
  std::vector<Eigen::Vector2d> all;
  all.reserve(pts.size());
  for (const auto& p : pts) all.emplace_back(p.x(), p.y());
  const std::vector<Eigen::Vector2d> hull = convexHull(all);
  if (hull.size() < 3) return f;
  // Smallest-area rectangle: one of its sides lies along a hull edge (rotating calipers).
  double best_area = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d e = (hull[(i + 1) % hull.size()] - hull[i]);
    if (e.norm() < 1e-9) continue;
    const Eigen::Vector2d u = e.normalized(), v(-u.y(), u.x());
    double lo_u = 1e9, hi_u = -1e9, lo_v = 1e9, hi_v = -1e9;
    for (const auto& p : hull) {
      lo_u = std::min(lo_u, p.dot(u)), hi_u = std::max(hi_u, p.dot(u));
      lo_v = std::min(lo_v, p.dot(v)), hi_v = std::max(hi_v, p.dot(v));
    }
    const double area = (hi_u - lo_u) * (hi_v - lo_v);
    if (area < best_area) {
      best_area = area;
      const Eigen::Vector2d centre = 0.5 * (lo_u + hi_u) * u + 0.5 * (lo_v + hi_v) * v;
      double yaw = std::atan2(u.y(), u.x());
      double sx = hi_u - lo_u, sy = hi_v - lo_v;
      const double wrapped = wrapQuarter(yaw);
      if (std::abs(std::remainder(wrapped - yaw, M_PI)) > 1e-9) std::swap(sx, sy);  // turned by a quarter
      f.model.pose = {centre.x(), centre.y(), wrapped};
      f.model.size = Eigen::Vector3d(sx, sy, top);
    }
  }
  f.model.shape = ShapeType::kBox;
  const std::vector<Eigen::Vector2d> side = sidePoints(pts, top);
  const double c = std::cos(f.model.pose.yaw), s = std::sin(f.model.pose.yaw);
  double ss = 0.0;
  for (const auto& p : side) {
    const double dx = p.x() - f.model.pose.x, dy = p.y() - f.model.pose.y;
    ss += std::pow(rectBoundaryDistance(c * dx + s * dy, -s * dx + c * dy, 0.5 * f.model.size.x(), 0.5 * f.model.size.y()), 2);
  }
  f.residual = side.empty() ? 0.0 : std::sqrt(ss / side.size());
  f.valid = f.model.size.x() > 0.0 && f.model.size.y() > 0.0 && top > 0.0;
  return f;
}

PrimitiveFit fitPrimitive(const std::vector<Eigen::Vector3f>& pts, std::optional<ShapeType> shape) {
  if (shape) return *shape == ShapeType::kBox ? fitBox(pts) : fitCylinder(pts);
  PrimitiveFit cyl = fitCylinder(pts), box = fitBox(pts);
  if (!cyl.valid) return box;
  if (!box.valid) return cyl;
  return box.residual <= cyl.residual ? box : cyl;
}

double seenFraction(const SceneObject& m, const std::vector<Eigen::Vector3f>& pts, double patch) {
  const double h = std::max(m.height(), 1e-3);
  const int bands = std::max(1, static_cast<int>(std::lround(h / patch)));
  std::set<long> seen;
  long total = 0;
  const double c = std::cos(m.pose.yaw), s = std::sin(m.pose.yaw);
  if (m.shape == ShapeType::kCylinder) {
    const double r = std::max(m.radius(), 1e-3);
    const int sectors = std::max(8, static_cast<int>(std::lround(2 * M_PI * r / patch)));
    const int rings = std::max(1, static_cast<int>(std::lround(r / patch)));
    total = static_cast<long>(sectors) * (bands + rings);
    for (const auto& p : pts) {
      const double dx = p.x() - m.pose.x, dy = p.y() - m.pose.y, rho = std::hypot(dx, dy);
      const int a = std::clamp(static_cast<int>((std::atan2(dy, dx) + M_PI) / (2 * M_PI) * sectors), 0, sectors - 1);
      const bool on_top = p.z() > h - kTopBand && rho < r - 0.5 * kTopBand;
      const int b = on_top ? bands + std::clamp(static_cast<int>(rho / r * rings), 0, rings - 1)
                           : std::clamp(static_cast<int>(p.z() / h * bands), 0, bands - 1);
      seen.insert(static_cast<long>(b) * sectors + a);
    }
  } else {
    // Four sides and the top, each in a grid of patches.
    const double sx = std::max(m.size.x(), 1e-3), sy = std::max(m.size.y(), 1e-3);
    const int nx = std::max(1, static_cast<int>(std::lround(sx / patch)));
    const int ny = std::max(1, static_cast<int>(std::lround(sy / patch)));
    const long face_x = static_cast<long>(ny) * bands, face_y = static_cast<long>(nx) * bands;
    total = 2 * face_x + 2 * face_y + static_cast<long>(nx) * ny;
    for (const auto& p : pts) {
      const double dx = p.x() - m.pose.x, dy = p.y() - m.pose.y;
      const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
      const int ix = std::clamp(static_cast<int>((lx / sx + 0.5) * nx), 0, nx - 1);
      const int iy = std::clamp(static_cast<int>((ly / sy + 0.5) * ny), 0, ny - 1);
      const int b = std::clamp(static_cast<int>(p.z() / h * bands), 0, bands - 1);
      const double gx = 0.5 * sx - std::abs(lx), gy = 0.5 * sy - std::abs(ly), gz = h - p.z();
      long id;
      if (gz <= std::min(gx, gy) || gz < kTopBand) id = 2 * face_x + 2 * face_y + static_cast<long>(iy) * nx + ix;
      else if (gx <= gy) id = (lx > 0 ? 0 : face_x) + static_cast<long>(b) * ny + iy;
      else id = 2 * face_x + (ly > 0 ? 0 : face_y) + static_cast<long>(b) * nx + ix;
      seen.insert(id);
    }
  }
  return total > 0 ? std::min(1.0, static_cast<double>(seen.size()) / total) : 0.0;
}

}  // namespace octomap_fusion
