#include "retrieval_planner/swept_volume.h"

#include <algorithm>
#include <cmath>

namespace retrieval_planner {

using retrieval_core::LinkShape;
using retrieval_core::ShapeType;

SweptVolumeBuilder::SweptVolumeBuilder(const retrieval_core::UR5eModel& robot, const retrieval_core::Cabinet& cabinet,
                                       const CabinetGrid& grid)
    : robot_(robot), base_to_cabinet_(cabinet.pose().inverse()), grid_(grid) {}

namespace {

// A shape in the cabinet frame as a capsule (segment + radius) or an oriented box.
struct CabShape {
  enum Kind { kCapsule, kCylinder, kBox } kind = kCapsule;
  Eigen::Vector3d a, b;              // capsule segment / cylinder axis (bottom, top)
  double radius = 0.0;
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
// t in [t0, t1], as a round-ended capsule (with_caps) or a flat-ended cylinder. False when empty.
bool rowInterval(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, bool with_caps, double t0,
                 double t1, double y, double z, double* x1, double* x2) {
  double lo = 1e18, hi = -1e18;
  const Eigen::Vector3d ab = b - a;
  const double len = ab.norm();
  auto sphere = [&](const Eigen::Vector3d& c) {
    const double d2 = (y - c.y()) * (y - c.y()) + (z - c.z()) * (z - c.z());
    if (d2 > radius * radius) return;
    const double h = std::sqrt(radius * radius - d2);
    lo = std::min(lo, c.x() - h);
    hi = std::max(hi, c.x() + h);
  };
  if (with_caps) {
    sphere(a);
    sphere(b);
  }
  if (len > 1e-9) {
    const Eigen::Vector3d u = ab / len;
    const Eigen::Vector3d w0(-a.x(), y - a.y(), z - a.z());  // p(x) - a at x = 0
    const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d p = w0.cross(u), q = ex.cross(u);
    // |p + x q|^2 <= r^2
    const double qa = q.squaredNorm(), qb = 2.0 * p.dot(q), qc = p.squaredNorm() - radius * radius;
    double c1, c2;
    if (qa < 1e-12) {
      if (qc > 0) return lo <= hi ? (*x1 = lo, *x2 = hi, true) : false;
      c1 = -1e18;
      c2 = 1e18;
    } else {
      const double disc = qb * qb - 4 * qa * qc;
      if (disc < 0) return lo <= hi ? (*x1 = lo, *x2 = hi, true) : false;
      const double sq = std::sqrt(disc);
      c1 = (-qb - sq) / (2 * qa);
      c2 = (-qb + sq) / (2 * qa);
    }
    // t(x) = (w0 . u + x u.x) / len within [t0, t1]
    double l1 = -1e18, l2 = 1e18;
    const double base = w0.dot(u) / len, slope = u.x() / len;
    if (std::abs(slope) < 1e-12) {
      if (base < t0 || base > t1) return lo <= hi ? (*x1 = lo, *x2 = hi, true) : false;
    } else {
      l1 = (t0 - base) / slope;
      l2 = (t1 - base) / slope;
      if (l1 > l2) std::swap(l1, l2);
    }
    const double m1 = std::max(c1, l1), m2 = std::min(c2, l2);
    if (m1 <= m2) {
      lo = std::min(lo, m1);
      hi = std::max(hi, m2);
    }
  } else if (!with_caps) {
    return false;
  }
  if (lo > hi) return false;
  *x1 = lo;
  *x2 = hi;
  return true;
}

}  // namespace

std::vector<Eigen::Vector3d> SweptVolumeBuilder::keyPoints(const JointVector& q, const HeldObject* held) const {
  std::vector<Eigen::Vector3d> pts;
  for (const CabShape& s : cabinetShapes(robot_, base_to_cabinet_, q, held)) {
    if (s.kind != CabShape::kBox) {
      pts.push_back(s.a);
      pts.push_back(s.b);
      // The rim moves with rotation too; a point off the axis by the radius tracks it.
      const Eigen::Vector3d axis = (s.b - s.a).norm() > 1e-9 ? (s.b - s.a).normalized() : Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d side = axis.unitOrthogonal() * s.radius;
      pts.push_back(s.a + side);
      pts.push_back(s.b + side);
    } else {
      for (int c = 0; c < 8; ++c)
        pts.push_back(s.pose * Eigen::Vector3d((c & 1 ? 1 : -1) * s.half.x(), (c & 2 ? 1 : -1) * s.half.y(),
                                               (c & 4 ? 1 : -1) * s.half.z()));
    }
  }
  return pts;
}

void SweptVolumeBuilder::mark(const JointVector& q, const HeldObject* held, std::vector<uint8_t>& marks,
                              std::vector<uint32_t>& cells) const {
  const double res = grid_.resolution, grow = 0.5 * res;
  const Eigen::Vector3d gmin = grid_.origin;
  const Eigen::Vector3d gmax = grid_.origin + res * Eigen::Vector3d(grid_.nx, grid_.ny, grid_.nz);
  for (const CabShape& s : cabinetShapes(robot_, base_to_cabinet_, q, held)) {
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
    const Eigen::Vector3d ab = s.b - s.a;
    const double len = std::max(ab.norm(), 1e-9);
    const Eigen::Matrix3d rt = s.kind == CabShape::kBox ? Eigen::Matrix3d(s.pose.linear().transpose()) : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d half = s.half + Eigen::Vector3d::Constant(grow);
    for (int k = c0.z(); k <= c1.z(); ++k)
      for (int j = c0.y(); j <= c1.y(); ++j) {
        int i0 = c0.x(), i1 = c1.x();
        if (s.kind != CabShape::kBox) {
          // Capsules and cylinders meet a row of cells in one interval: mark it directly.
          const double yj = grid_.origin.y() + (j + 0.5) * res, zk = grid_.origin.z() + (k + 0.5) * res;
          const bool caps = s.kind == CabShape::kCapsule;
          const double t0 = caps ? 0.0 : -grow / len, t1 = caps ? 1.0 : 1.0 + grow / len;
          double x1, x2;
          if (!rowInterval(s.a, s.b, s.radius + grow, caps, t0, t1, yj, zk, &x1, &x2)) continue;
          i0 = std::max(i0, static_cast<int>(std::ceil((x1 - grid_.origin.x()) / res - 0.5)));
          i1 = std::min(i1, static_cast<int>(std::floor((x2 - grid_.origin.x()) / res - 0.5)));
        } else {
          // A box meets a row in the intersection of three slabs, each linear in x.
          const Eigen::Vector3d p0(0.0, grid_.origin.y() + (j + 0.5) * res, grid_.origin.z() + (k + 0.5) * res);
          const Eigen::Vector3d l0 = rt * (p0 - s.pose.translation()), dl = rt.col(0);
          double x1 = -1e18, x2 = 1e18;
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
          i0 = std::max(i0, static_cast<int>(std::ceil((x1 - grid_.origin.x()) / res - 0.5)));
          i1 = std::min(i1, static_cast<int>(std::floor((x2 - grid_.origin.x()) / res - 0.5)));
        }
        for (int i = i0; i <= i1; ++i) {
          const uint32_t idx = grid_.linear(i, j, k);
          if (marks[idx]) continue;
          marks[idx] = 1;
          cells.push_back(idx);
        }
      }
  }
}

void SweptVolumeBuilder::sweepSegment(const JointVector& a, const JointVector& b, const std::vector<Eigen::Vector3d>& ka,
                                      const std::vector<Eigen::Vector3d>& kb, const HeldObject* held, int depth,
                                      std::vector<uint8_t>& marks, std::vector<uint32_t>& cells) const {
  double move = 0.0;
  for (size_t i = 0; i < ka.size() && i < kb.size(); ++i) move = std::max(move, (ka[i] - kb[i]).norm());
  if (move <= 0.5 * grid_.resolution || depth > 14) {
    mark(b, held, marks, cells);
    return;
  }
  const JointVector m = 0.5 * (a + b);
  const auto km = keyPoints(m, held);
  sweepSegment(a, m, ka, km, held, depth + 1, marks, cells);
  sweepSegment(m, b, km, kb, held, depth + 1, marks, cells);
}

VoxelSet SweptVolumeBuilder::sweep(const JointPath& path, const HeldObject* held, const Budget* budget,
                                   bool* complete) const {
  std::vector<uint8_t> marks(grid_.size(), 0);
  std::vector<uint32_t> cells;
  if (complete) *complete = true;
  if (path.empty()) return VoxelSet();
  mark(path.front(), held, marks, cells);
  auto kprev = keyPoints(path.front(), held);
  for (size_t i = 1; i < path.size(); ++i) {
    if (budget != nullptr && budget->stopRequested()) {
      if (complete) *complete = false;
      break;
    }
    auto k = keyPoints(path[i], held);
    sweepSegment(path[i - 1], path[i], kprev, k, held, 0, marks, cells);
    kprev = std::move(k);
  }
  return VoxelSet(std::move(cells));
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
