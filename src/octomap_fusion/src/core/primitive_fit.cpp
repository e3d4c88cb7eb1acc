#include "octomap_fusion/primitive_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace octomap_fusion {

using retrieval_core::SceneObject;
using retrieval_core::ShapeType;

namespace {

constexpr double kTopBand = 0.008;  // m below the highest point that still counts as the top face
constexpr double kResidualTie = 0.0005;  // m; box outlines fitting the side points this alike are equals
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

// A footprint rectangle: orthonormal axes u, v and the extents along them.
struct Rect {
  Eigen::Vector2d u = Eigen::Vector2d::UnitX(), v = Eigen::Vector2d::UnitY();
  double lo_u = 0.0, hi_u = 0.0, lo_v = 0.0, hi_v = 0.0;
};

// RMS distance of every stride-th point to the rectangle's outline (0 without points).
double outlineResidual(const Rect& r, const std::vector<Eigen::Vector2d>& pts, size_t stride) {
  const Eigen::Vector2d centre = 0.5 * (r.lo_u + r.hi_u) * r.u + 0.5 * (r.lo_v + r.hi_v) * r.v;
  const double a = 0.5 * (r.hi_u - r.lo_u), b = 0.5 * (r.hi_v - r.lo_v);
  double ss = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < pts.size(); i += stride, ++n) {
    const Eigen::Vector2d d = pts[i] - centre;
    ss += std::pow(rectBoundaryDistance(d.dot(r.u), d.dot(r.v), a, b), 2);
  }
  return n ? std::sqrt(ss / n) : 0.0;
}

// BoxPrior (primitive_fit.h): grows the thinner extent of `r` behind its visible face; returns the
// metres added.
double growBehindFace(Rect& r, double top, const BoxPrior& prior) {
  if (!(prior.min_extent > 0.0) || prior.sensors.empty()) return 0.0;
  // n: the thin (depth) axis; t: along the visible face.
  const bool u_thin = r.hi_u - r.lo_u < r.hi_v - r.lo_v;
  double& lo_n = u_thin ? r.lo_u : r.lo_v;
  double& hi_n = u_thin ? r.hi_u : r.hi_v;
  const Eigen::Vector2d n = u_thin ? r.u : r.v, t = u_thin ? r.v : r.u;
  const double lo_t = u_thin ? r.lo_v : r.lo_u, hi_t = u_thin ? r.hi_v : r.hi_u;
  const double thick = hi_n - lo_n;
  if (thick >= prior.min_extent) return 0.0;
  int side = 0;  // +1: every sensor on the +n side of the face, -1: every one on the -n side
  for (const auto& s : prior.sensors) {
    const double d = Eigen::Vector2d(s.x(), s.y()).dot(n) - 0.5 * (lo_n + hi_n);
    if (std::abs(d) < 1e-6) continue;  // edge-on: says nothing about the side
    const int sd = d > 0.0 ? 1 : -1;
    if (side != 0 && sd != side) return 0.0;  // seen from both sides: it is thin
    side = sd;
  }
  if (side == 0) return 0.0;
  const double want = std::clamp(hi_t - lo_t, prior.min_extent, std::max(prior.min_extent, prior.max_depth));
  const double face = side > 0 ? hi_n : lo_n;  // the visible face, on the sensors' side
  double depth = want;
  if (prior.excluded) {
    const double margin = prior.cell * std::sqrt(2.0), step = 0.5 * prior.cell;
    const auto samples = [step, margin](double lo, double hi) {
      std::vector<double> out;
      if (hi - lo <= 2 * margin) return std::vector<double>{0.5 * (lo + hi)};
      for (double x = lo + margin; x <= hi - margin + 1e-9; x += step) out.push_back(x);
      return out;
    };
    const std::vector<double> ts = samples(lo_t, hi_t), zs = samples(0.0, top);
    const int steps = static_cast<int>(std::ceil(std::max(0.0, want - margin) / step));
    depth = thick;
    for (int k = 0; k <= steps; ++k) {
      const double d = std::min(margin + k * step, want);
      const Eigen::Vector2d base = (face - side * d) * n;
      bool blocked = false;
      for (double tt : ts)
        for (double z : zs) {
          const Eigen::Vector2d q = base + tt * t;
          blocked = blocked || prior.excluded(Eigen::Vector3d(q.x(), q.y(), z));
        }
      if (blocked) break;
      depth = std::max(depth, d);
    }
  }
  if (side > 0) lo_n = face - depth;
  else hi_n = face + depth;
  return depth - thick;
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

PrimitiveFit fitBox(const std::vector<Eigen::Vector3f>& pts, const BoxPrior* prior) {
  PrimitiveFit f;
  if (pts.size() < 5) return f;
  const double top = topOf(pts);
  std::vector<Eigen::Vector2d> all;
  all.reserve(pts.size());
  for (const auto& p : pts) all.emplace_back(p.x(), p.y());
  const std::vector<Eigen::Vector2d> side = sidePoints(pts, top);
  // A single face seen straight on may be a line from above: a two-point hull, a zero-area rectangle.
  const std::vector<Eigen::Vector2d> hull = convexHull(all);
  // One side of the rectangle lies along a hull edge (rotating calipers). Of those, the one whose
  // outline the side points lie on; the smallest area among equals (and when only the top is seen).
  // By area alone, two faces without the top (an L, whose hull is a triangle) tie with a rectangle
  // along the triangle's long side.
  const size_t stride = std::max<size_t>(1, side.size() / 2000);
  double best_area = std::numeric_limits<double>::infinity(), best_res = best_area;
  Rect r;
  for (size_t i = 0; hull.size() >= 2 && i < hull.size(); ++i) {
    const Eigen::Vector2d e = (hull[(i + 1) % hull.size()] - hull[i]);
    if (e.norm() < 1e-9) continue;
    Rect cand;
    cand.u = e.normalized(), cand.v = Eigen::Vector2d(-cand.u.y(), cand.u.x());
    cand.lo_u = cand.lo_v = 1e9, cand.hi_u = cand.hi_v = -1e9;
    for (const auto& p : hull) {
      cand.lo_u = std::min(cand.lo_u, p.dot(cand.u)), cand.hi_u = std::max(cand.hi_u, p.dot(cand.u));
      cand.lo_v = std::min(cand.lo_v, p.dot(cand.v)), cand.hi_v = std::max(cand.hi_v, p.dot(cand.v));
    }
    const double area = (cand.hi_u - cand.lo_u) * (cand.hi_v - cand.lo_v);
    const double res = outlineResidual(cand, side, stride);
    if (res < best_res - kResidualTie || (res <= best_res + kResidualTie && area < best_area)) {
      best_area = area, best_res = std::min(res, best_res);
      r = cand;
    }
  }
  if (!std::isfinite(best_area)) return f;
  if (prior) f.prior_depth = growBehindFace(r, top, *prior);
  const Eigen::Vector2d centre = 0.5 * (r.lo_u + r.hi_u) * r.u + 0.5 * (r.lo_v + r.hi_v) * r.v;
  const double yaw = std::atan2(r.u.y(), r.u.x());
  double sx = r.hi_u - r.lo_u, sy = r.hi_v - r.lo_v;
  const double wrapped = wrapQuarter(yaw);
  if (std::abs(std::remainder(wrapped - yaw, M_PI)) > 1e-9) std::swap(sx, sy);  // turned by a quarter
  f.model.pose = {centre.x(), centre.y(), wrapped};
  f.model.size = Eigen::Vector3d(sx, sy, top);
  f.model.shape = ShapeType::kBox;
  f.residual = outlineResidual(r, side, 1);
  f.valid = f.model.size.x() > 0.0 && f.model.size.y() > 0.0 && top > 0.0;
  return f;
}

PrimitiveFit fitPrimitive(const std::vector<Eigen::Vector3f>& pts, std::optional<ShapeType> shape,
                          const BoxPrior* prior) {
  if (shape) return *shape == ShapeType::kBox ? fitBox(pts, prior) : fitCylinder(pts);
  PrimitiveFit cyl = fitCylinder(pts), box = fitBox(pts, prior);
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
