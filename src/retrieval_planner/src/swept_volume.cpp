#include "retrieval_planner/swept_volume.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace retrieval_planner {

using retrieval_core::LinkShape;
using retrieval_core::ShapeType;

bool SweepCache::find(const std::string& key, VoxelSet* cells) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = sweeps_.find(key);
  if (it == sweeps_.end()) return false;
  *cells = it->second;
  return true;
}

void SweepCache::insert(const std::string& key, const VoxelSet& cells) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (cells.size() > max_cells_) return;
  if (cells_ + cells.size() > max_cells_) {
    sweeps_.clear();
    cells_ = 0;
  }
  if (sweeps_.emplace(key, cells).second) cells_ += cells.size();
}

size_t SweepCache::entries() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return sweeps_.size();
}

size_t SweepCache::cells() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return cells_;
}

SweptVolumeBuilder::SweptVolumeBuilder(const retrieval_core::UR5eModel& robot, const retrieval_core::Cabinet& cabinet,
                                       const CabinetGrid& grid, std::shared_ptr<SweepCache> cache)
    : robot_(robot), base_to_cabinet_(cabinet.pose().inverse()), grid_(grid), cache_(std::move(cache)) {}

namespace {

// A shape in the cabinet frame as a capsule (segment + radius) or an oriented box.
struct CabShape {
  enum Kind { kCapsule, kCylinder, kBox } kind = kCapsule;
  Eigen::Vector3d a, b;              // capsule segment / cylinder axis (bottom, top)
  double radius = 0.0;
  Eigen::Vector3d rim = Eigen::Vector3d::UnitX();  // unit, across the axis, turning with the shape
  Eigen::Isometry3d pose;            // box centre
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};

std::vector<CabShape> cabinetShapes(const retrieval_core::UR5eModel& robot, const Eigen::Isometry3d& base_to_cab,
                                    const JointVector& q, const HeldObject* held) {
  std::vector<CabShape> out;
  const auto poses = robot.shapePoses(q);
  const auto& shapes = robot.collisionShapes();
  for (size_t i = 0; i < poses.size() && i < shapes.size(); ++i) {
    const Eigen::Isometry3d p = base_to_cab * poses[i];
    CabShape s;
    if (shapes[i].type == LinkShape::Type::kCapsule) {
      const Eigen::Vector3d axis = p.linear().col(2) * (0.5 * shapes[i].length);
      s.a = p.translation() - axis;
      s.b = p.translation() + axis;
      s.radius = shapes[i].radius;
      s.rim = p.linear().col(0);
    } else {
      s.kind = CabShape::kBox;
      s.pose = p;
      s.half = 0.5 * shapes[i].box_size;
    }
    out.push_back(s);
  }
  if (held != nullptr) {
    const Eigen::Isometry3d grasp = base_to_cab * robot.forward(q) * robot.tool0ToGrasp();
    Eigen::Isometry3d base = grasp * held->object_in_grasp;
    const double h = held->model.height();
    CabShape s;
    if (held->model.shape == ShapeType::kCylinder) {
      s.kind = CabShape::kCylinder;
      s.a = base.translation();
      s.b = base * Eigen::Vector3d(0, 0, h);
      s.radius = held->model.radius();
      s.rim = base.linear().col(0);
    } else {
      s.kind = CabShape::kBox;
      s.pose = base * Eigen::Translation3d(0, 0, 0.5 * h);
      s.half = 0.5 * held->model.size;
    }
    out.push_back(s);
  }
  return out;
}


// The x-interval where the row {(x, y, z)} lies within `radius` of the axis segment a + t (b - a),
// t in [t0, t1], as a round-ended capsule (with_caps) or a flat-ended cylinder. Everything that
// does not depend on the row is computed once per shape (the sweep asks this for every row of
// every shape at every sample).
class RowIntervals {
 public:
  RowIntervals(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, bool with_caps, double t0, double t1)
      : a_(a), b_(b), r2_(radius * radius), caps_(with_caps), t0_(t0), t1_(t1) {
    const Eigen::Vector3d ab = b - a;
    len_ = ab.norm();
    if (len_ <= 1e-9) return;
    u_ = ab / len_;
    q_ = Eigen::Vector3d::UnitX().cross(u_);  // d/dx of (p(x) - a) x u
    qa_ = q_.squaredNorm();
    slope_ = u_.x() / len_;
  }

  bool operator()(double y, double z, double* x1, double* x2) const {
    double lo = 1e18, hi = -1e18;
    if (caps_) {
      sphere(a_, y, z, &lo, &hi);
      sphere(b_, y, z, &lo, &hi);
    }
    if (len_ > 1e-9) axisPart(y, z, &lo, &hi);
    else if (!caps_) return false;
    if (lo > hi) return false;
    *x1 = lo;
    *x2 = hi;
    return true;
  }

 private:
  void sphere(const Eigen::Vector3d& c, double y, double z, double* lo, double* hi) const {
    const double d2 = (y - c.y()) * (y - c.y()) + (z - c.z()) * (z - c.z());
    if (d2 > r2_) return;
    const double h = std::sqrt(r2_ - d2);
    *lo = std::min(*lo, c.x() - h);
    *hi = std::max(*hi, c.x() + h);
  }

  // The part within the radius of the axis segment: |p + x q|^2 <= r^2 with p = (p(0) - a) x u,
  // intersected with t(x) = (w0 . u + x u.x) / len in [t0, t1].
  void axisPart(double y, double z, double* lo, double* hi) const {
    const Eigen::Vector3d w0(-a_.x(), y - a_.y(), z - a_.z());
    const Eigen::Vector3d p = w0.cross(u_);
    const double qc = p.squaredNorm() - r2_;
    double c1, c2;
    if (qa_ < 1e-12) {
      if (qc > 0) return;
      c1 = -1e18;
      c2 = 1e18;
    } else {
      const double qb = 2.0 * p.dot(q_);
      const double disc = qb * qb - 4 * qa_ * qc;
      if (disc < 0) return;
      const double sq = std::sqrt(disc);
      c1 = (-qb - sq) / (2 * qa_);
      c2 = (-qb + sq) / (2 * qa_);
    }
    double l1 = -1e18, l2 = 1e18;
    const double base = w0.dot(u_) / len_;
    if (std::abs(slope_) < 1e-12) {
      if (base < t0_ || base > t1_) return;
    } else {
      l1 = (t0_ - base) / slope_;
      l2 = (t1_ - base) / slope_;
      if (l1 > l2) std::swap(l1, l2);
    }
    const double m1 = std::max(c1, l1), m2 = std::min(c2, l2);
    if (m1 <= m2) {
      *lo = std::min(*lo, m1);
      *hi = std::max(*hi, m2);
    }
  }

  Eigen::Vector3d a_, b_, u_ = Eigen::Vector3d::Zero(), q_ = Eigen::Vector3d::Zero();
  double r2_, len_ = 0.0, qa_ = 0.0, slope_ = 0.0;
  bool caps_;
  double t0_, t1_;
};

// static_cast<int>(std::ceil(v)) and static_cast<int>(std::floor(v)), the same for every v: where
// |v| is small, a truncation and one compare replace the SSE2 emulation of ceil and floor.
inline int ceilToInt(double v) {
  if (!(std::abs(v) < 1e9)) return static_cast<int>(std::ceil(v));
  const int n = static_cast<int>(v);
  return n < v ? n + 1 : n;
}
inline int floorToInt(double v) {
  if (!(std::abs(v) < 1e9)) return static_cast<int>(std::floor(v));
  const int n = static_cast<int>(v);
  return n > v ? n - 1 : n;
}

// Rounding in the row tests can accept a row only within ~1e-15 m of the exact shape; the bounds
// that decide which layers and rows are visited (by the part of a shape's axis near the grid, by
// the slice of a layer) are widened by far more than that, so they never drop a row the row test
// would mark.
constexpr double kSlack = 1e-6;

// Narrows [u0, u1] to the part of the segment p0-p1 (at p0 + u (p1 - p0)) whose coordinate `axis`
// lies within r + kSlack of [lo, hi]; false when no part does. Capsule and cylinder rows lie within
// their radius of their axis segment (the cylinder's extended by its clamp of t).
bool clipSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, int axis, double lo, double hi, double r,
                 double* u0, double* u1) {
  r += kSlack;
  const double d = p1[axis] - p0[axis];
  if (std::abs(d) < 1e-12) return p0[axis] >= lo - r && p0[axis] <= hi + r && *u0 <= *u1;
  const double e0 = (lo - r - p0[axis]) / d, e1 = (hi + r - p0[axis]) / d;
  *u0 = std::max(*u0, std::min(e0, e1));
  *u1 = std::min(*u1, std::max(e0, e1));
  return *u0 <= *u1;
}

// The y-range of the layer z of a box (corners in the cabinet frame, bit a of the index = sign
// along box axis a), widened by kSlack: the slice of a convex polytope is the hull of the points
// where its edges cross the layer.
bool boxSliceY(const Eigen::Vector3d (&corner)[8], double z, double* y0, double* y1) {
  double lo = 1e18, hi = -1e18;
  for (int c = 0; c < 8; ++c)
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (c & bit) continue;
      const Eigen::Vector3d &p = corner[c], &q = corner[c | bit];
      if (z < std::min(p.z(), q.z()) - kSlack || z > std::max(p.z(), q.z()) + kSlack) continue;
      const double dz = q.z() - p.z();
      if (std::abs(dz) < 1e-12) {
        lo = std::min({lo, p.y(), q.y()});
        hi = std::max({hi, p.y(), q.y()});
        continue;
      }
      const double u = std::clamp((z - p.z()) / dz, 0.0, 1.0), y = p.y() + u * (q.y() - p.y());
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  if (lo > hi) return false;
  *y0 = lo - kSlack;
  *y1 = hi + kSlack;
  return true;
}

}  // namespace

// Computed once per configuration: the subdivision needs its key points, the marking its shapes.
struct SweptVolumeBuilder::Sample {
  std::vector<CabShape> shapes;
  std::vector<Eigen::Vector3d> keys;
};

// Whole row intervals are marked (a byte per cell) and only the span they cover is remembered:
// the cells come out in index order by a scan of that span.
struct SweptVolumeBuilder::Marks {
  explicit Marks(size_t cells) : flags(cells, 0) {}
  void markRun(uint32_t first, uint32_t count) {
    std::memset(&flags[first], 1, count);
    lo = std::min(lo, first);
    hi = std::max(hi, first + count - 1);
  }
  // The marked cells in index order, skipping eight at a time where none is marked.
  VoxelSet cells() const {
    if (lo > hi) return VoxelSet();
    std::vector<uint32_t> sorted;
    uint32_t c = lo;
    const uint32_t end = hi + 1;
    while (c < end) {
      if (c + 8 <= end) {
        uint64_t word;
        std::memcpy(&word, &flags[c], sizeof word);
        if (word == 0) {
          c += 8;
          continue;
        }
      }
      if (flags[c]) sorted.push_back(c);
      ++c;
    }
    return VoxelSet(std::move(sorted));
  }

  std::vector<uint8_t> flags;
  uint32_t lo = UINT32_MAX, hi = 0;
};

SweptVolumeBuilder::Sample SweptVolumeBuilder::sample(const JointVector& q, const HeldObject* held) const {
  Sample out;
  out.shapes = cabinetShapes(robot_, base_to_cabinet_, q, held);
  // Key points of every shape, for the sampling density.
  for (const CabShape& s : out.shapes) {
    if (s.kind != CabShape::kBox) {
      out.keys.push_back(s.a);
      out.keys.push_back(s.b);
      // The rim moves with rotation too; a point off the axis by the radius, fixed in the shape's
      // own frame, tracks it. (It must move continuously with the shape: a direction derived from
      // the axis alone, like unitOrthogonal(), flips between samples and forces the subdivision
      // to its depth limit.)
      const Eigen::Vector3d side = s.rim * s.radius;
      out.keys.push_back(s.a + side);
      out.keys.push_back(s.b + side);
    } else {
      for (int c = 0; c < 8; ++c)
        out.keys.push_back(s.pose * Eigen::Vector3d((c & 1 ? 1 : -1) * s.half.x(), (c & 2 ? 1 : -1) * s.half.y(),
                                                    (c & 4 ? 1 : -1) * s.half.z()));
    }
  }
  return out;
}

void SweptVolumeBuilder::mark(const Sample& sample, Marks& marks, double slack) const {
  const double res = grid_.resolution, grow = 0.5 * res + slack;
  const Eigen::Vector3d gmin = grid_.origin;
  const Eigen::Vector3d gmax = grid_.origin + res * Eigen::Vector3d(grid_.nx, grid_.ny, grid_.nz);
  for (const CabShape& s : sample.shapes) {
    Eigen::Vector3d lo, hi;
    if (s.kind != CabShape::kBox) {
      lo = s.a.cwiseMin(s.b).array() - (s.radius + grow);
      hi = s.a.cwiseMax(s.b).array() + (s.radius + grow);
    } else {
      const Eigen::Vector3d ext = s.pose.linear().cwiseAbs() * s.half;
      lo = s.pose.translation() - ext - Eigen::Vector3d::Constant(grow);
      hi = s.pose.translation() + ext + Eigen::Vector3d::Constant(grow);
    }
    if ((hi.array() < gmin.array()).any() || (lo.array() > gmax.array()).any()) continue;
    const Eigen::Vector3i c0 = grid_.cellOf(lo.cwiseMax(gmin)).cwiseMax(Eigen::Vector3i::Zero());
    const Eigen::Vector3i c1 = grid_.cellOf(hi.cwiseMin(gmax)).cwiseMin(Eigen::Vector3i(grid_.nx - 1, grid_.ny - 1, grid_.nz - 1));
    const double len = std::max((s.b - s.a).norm(), 1e-9);
    const bool caps = s.kind == CabShape::kCapsule;
    const double t0 = caps ? 0.0 : -grow / len, t1 = caps ? 1.0 : 1.0 + grow / len;
    const RowIntervals rows(s.a, s.b, s.radius + grow, caps, t0, t1);
    // A box meets a row in the intersection of three slabs, each linear in x (box frame: l0 + x dl).
    const Eigen::Matrix3d rt = s.kind == CabShape::kBox ? Eigen::Matrix3d(s.pose.linear().transpose()) : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d half = s.half + Eigen::Vector3d::Constant(grow), dl = rt.col(0);
    // Each layer visits only the rows its slice of the shape spans: for capsules and cylinders the
    // rows within the radius of the part of the axis segment (the cylinder's extended by its clamp
    // of t) that comes near both the grid and the layer; for boxes the rows the grown box's edges
    // span in the layer.
    const Eigen::Vector3d p0 = s.a + t0 * (s.b - s.a), p1 = s.a + t1 * (s.b - s.a);
    double u0 = 0.0, u1 = 1.0;
    if (s.kind != CabShape::kBox &&
        !(clipSegment(p0, p1, 0, gmin.x(), gmax.x(), s.radius + grow, &u0, &u1) &&
          clipSegment(p0, p1, 1, gmin.y(), gmax.y(), s.radius + grow, &u0, &u1) &&
          clipSegment(p0, p1, 2, gmin.z(), gmax.z(), s.radius + grow, &u0, &u1)))
      continue;
    Eigen::Vector3d corner[8];
    if (s.kind == CabShape::kBox)
      for (int c = 0; c < 8; ++c)
        corner[c] = s.pose * Eigen::Vector3d((c & 1 ? 1 : -1) * half.x(), (c & 2 ? 1 : -1) * half.y(),
                                             (c & 4 ? 1 : -1) * half.z());
    const double x_origin = grid_.origin.x();
    for (int k = c0.z(); k <= c1.z(); ++k) {
      const double zk = grid_.origin.z() + (k + 0.5) * res;
      double ylo, yhi;
      if (s.kind != CabShape::kBox) {
        double v0 = u0, v1 = u1;
        if (!clipSegment(p0, p1, 2, zk, zk, s.radius + grow, &v0, &v1)) continue;
        const double ya = p0.y() + v0 * (p1.y() - p0.y()), yb = p0.y() + v1 * (p1.y() - p0.y());
        ylo = std::min(ya, yb) - (s.radius + grow + kSlack);
        yhi = std::max(ya, yb) + (s.radius + grow + kSlack);
      } else if (!boxSliceY(corner, zk, &ylo, &yhi)) {
        continue;
      }
      const int j0 = std::max(c0.y(), static_cast<int>(std::ceil((ylo - grid_.origin.y()) / res - 0.5)));
      const int j1 = std::min(c1.y(), static_cast<int>(std::floor((yhi - grid_.origin.y()) / res - 0.5)));
      for (int j = j0; j <= j1; ++j) {
        const double yj = grid_.origin.y() + (j + 0.5) * res;
        double x1, x2;
        if (s.kind != CabShape::kBox) {
          // Capsules and cylinders meet a row of cells in one interval: mark it directly.
          if (!rows(yj, zk, &x1, &x2)) continue;
        } else {
          const Eigen::Vector3d l0 = rt * (Eigen::Vector3d(0.0, yj, zk) - s.pose.translation());
          x1 = -1e18;
          x2 = 1e18;
          for (int a = 0; a < 3 && x1 <= x2; ++a) {
            if (std::abs(dl[a]) < 1e-12) {
              if (std::abs(l0[a]) > half[a]) x1 = 1e18;
              continue;
            }
            double e1 = (-half[a] - l0[a]) / dl[a], e2 = (half[a] - l0[a]) / dl[a];
            if (e1 > e2) std::swap(e1, e2);
            x1 = std::max(x1, e1);
            x2 = std::min(x2, e2);
          }
          if (x1 > x2) continue;
        }
        // (Divisions, not a reciprocal: cell centres often lie exactly on a face of a grid-aligned
        // shape, and the rounding must stay that of the brute-force definition.)
        const int i0 = std::max(c0.x(), ceilToInt((x1 - x_origin) / res - 0.5));
        const int i1 = std::min(c1.x(), floorToInt((x2 - x_origin) / res - 0.5));
        if (i0 <= i1) marks.markRun(grid_.linear(i0, j, k), static_cast<uint32_t>(i1 - i0 + 1));
      }
    }
  }
}

void SweptVolumeBuilder::sweepSegment(const JointVector& a, const JointVector& b, const Sample& sa, const Sample& sb,
                                      const HeldObject* held, int depth, Marks& marks) const {
  double move = 0.0;
  for (size_t i = 0; i < sa.keys.size() && i < sb.keys.size(); ++i) move = std::max(move, (sa.keys[i] - sb.keys[i]).norm());
  if (move <= 0.5 * grid_.resolution || depth > 14) {
    // Between the two samples the shapes pass at most `move` away from where they end: marking that
    // much wider keeps every cell the robot comes within half a cell of along the segment.
    mark(sb, marks, move);
    return;
  }
  const JointVector m = 0.5 * (a + b);
  const Sample sm = sample(m, held);
  sweepSegment(a, m, sa, sm, held, depth + 1, marks);
  sweepSegment(m, b, sm, sb, held, depth + 1, marks);
}

std::string SweptVolumeBuilder::cacheKey(const JointPath& path, const HeldObject* held) const {
  std::string key;
  auto add = [&key](const void* data, size_t bytes) { key.append(static_cast<const char*>(data), bytes); };
  const void* robot = &robot_;
  add(&robot, sizeof robot);
  add(base_to_cabinet_.data(), 16 * sizeof(double));
  add(grid_.origin.data(), 3 * sizeof(double));
  add(&grid_.resolution, sizeof grid_.resolution);
  const int dims[3] = {grid_.nx, grid_.ny, grid_.nz};
  add(dims, sizeof dims);
  const uint8_t carrying = held != nullptr;
  add(&carrying, 1);
  if (held != nullptr) {  // what cabinetShapes uses of it
    const auto shape = static_cast<int>(held->model.shape);
    add(&shape, sizeof shape);
    add(held->model.size.data(), 3 * sizeof(double));
    add(held->object_in_grasp.data(), 16 * sizeof(double));
  }
  for (const JointVector& q : path) add(q.data(), sizeof(double) * static_cast<size_t>(q.size()));
  return key;
}

VoxelSet SweptVolumeBuilder::sweep(const JointPath& path, const HeldObject* held, const Budget* budget,
                                   bool* complete) const {
  if (complete) *complete = true;
  if (!cache_) return computeSweep(path, held, budget, complete);
  const std::string key = cacheKey(path, held);
  VoxelSet cells;
  if (cache_->find(key, &cells)) return cells;
  bool done = true;
  cells = computeSweep(path, held, budget, &done);
  if (done) cache_->insert(key, cells);  // an interrupted sweep is no sweep of the path
  if (complete) *complete = done;
  return cells;
}

VoxelSet SweptVolumeBuilder::computeSweep(const JointPath& path, const HeldObject* held, const Budget* budget,
                                          bool* complete) const {
  if (complete) *complete = true;
  if (path.empty()) return VoxelSet();
  Marks marks(grid_.size());
  Sample prev = sample(path.front(), held);
  mark(prev, marks);
  for (size_t i = 1; i < path.size(); ++i) {
    if (budget != nullptr && budget->stopRequested()) {
      if (complete) *complete = false;
      break;
    }
    Sample next = sample(path[i], held);
    sweepSegment(path[i - 1], path[i], prev, next, held, 0, marks);
    prev = std::move(next);
  }
  return marks.cells();
}

VoxelSet SweptVolumeBuilder::at(const JointVector& q, const HeldObject* held) const {
  return sweep(JointPath{q}, held);
}

ColumnMap::ColumnMap(const VoxelSet& cells, const CabinetGrid& grid) {
  minz_.assign(static_cast<size_t>(grid.nx) * grid.ny, kNone);
  const uint32_t layer = static_cast<uint32_t>(grid.nx * grid.ny);
  for (uint32_t c : cells.cells()) {
    const uint32_t col = c % layer;
    const int16_t k = static_cast<int16_t>(c / layer);
    if (k < minz_[col]) minz_[col] = k;
  }
}

bool ColumnMap::blocks(const std::vector<uint32_t>& columns, int height_cells) const {
  if (minz_.empty()) return false;
  for (uint32_t c : columns)
    if (minz_[c] < height_cells) return true;
  return false;
}

}  // namespace retrieval_planner
