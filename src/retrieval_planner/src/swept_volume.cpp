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
    const double ab2 = std::max(ab.squaredNorm(), 1e-18), r2 = (s.radius + grow) * (s.radius + grow);
    const Eigen::Matrix3d rt = s.kind == CabShape::kBox ? Eigen::Matrix3d(s.pose.linear().transpose()) : Eigen::Matrix3d::Identity();
    const double len = std::sqrt(ab2);
    const Eigen::Vector3d half = s.half + Eigen::Vector3d::Constant(grow);
    for (int k = c0.z(); k <= c1.z(); ++k)
      for (int j = c0.y(); j <= c1.y(); ++j)
        for (int i = c0.x(); i <= c1.x(); ++i) {
          const uint32_t idx = grid_.linear(i, j, k);
          if (marks[idx]) continue;
          const Eigen::Vector3d p = grid_.centre(i, j, k);
          bool in;
          if (s.kind == CabShape::kCapsule) {
            const double t = std::clamp((p - s.a).dot(ab) / ab2, 0.0, 1.0);
            in = (s.a + t * ab - p).squaredNorm() <= r2;
          } else if (s.kind == CabShape::kCylinder) {
            const double t = (p - s.a).dot(ab) / len;  // along the axis, metres
            in = t >= -grow && t <= len + grow && (p - s.a - (t / len) * ab).squaredNorm() <= r2;
          } else {
            const Eigen::Vector3d l = rt * (p - s.pose.translation());
            in = std::abs(l.x()) <= half.x() && std::abs(l.y()) <= half.y() && std::abs(l.z()) <= half.z();
          }
          if (in) {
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

VoxelSet SweptVolumeBuilder::sweep(const JointPath& path, const HeldObject* held) const {
  std::vector<uint8_t> marks(grid_.size(), 0);
  std::vector<uint32_t> cells;
  if (path.empty()) return VoxelSet();
  mark(path.front(), held, marks, cells);
  auto kprev = keyPoints(path.front(), held);
  for (size_t i = 1; i < path.size(); ++i) {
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
