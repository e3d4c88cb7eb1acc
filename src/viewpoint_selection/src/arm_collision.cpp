#include "viewpoint_selection/arm_collision.h"

#include <algorithm>
#include <cmath>

namespace viewpoint_selection {

using retrieval_core::CabinetGrid;
using retrieval_core::CellState;
using retrieval_core::LinkShape;
using retrieval_core::WorldModel;

std::vector<AlignedBox> cabinetWalls(const retrieval_core::Cabinet& c) {
  const double t = c.wall_thickness, w = 0.5 * c.width;
  return {
      {{0.0, -w - t, -t}, {c.depth + t, w + t, 0.0}},              // floor
      {{0.0, -w - t, c.height}, {c.depth + t, w + t, c.height + t}},  // top
      {{0.0, w, -t}, {c.depth + t, w + t, c.height + t}},           // left side
      {{0.0, -w - t, -t}, {c.depth + t, -w, c.height + t}},         // right side
      {{c.depth, -w - t, -t}, {c.depth + t, w + t, c.height + t}},  // back
  };
}

double pointBoxDistance(const Eigen::Vector3d& p, const AlignedBox& b) {
  const Eigen::Vector3d d = (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0);
  return d.norm();
}

ArmCollisionChecker::ArmCollisionChecker(const retrieval_core::UR5eModel& model, double margin)
    : model_(model), margin_(margin) {
  const std::vector<LinkShape>& shapes = model.collisionShapes();
  for (size_t s = 0; s < shapes.size(); ++s) {
    const LinkShape& shape = shapes[s];
    if (shape.type == LinkShape::Type::kCapsule) {
      // Spheres of radius r spaced by at most r/2 along the axis leave a gap of depth
      // r - sqrt(r^2 - r^2/16) ~ 0.03 r between them: inflate by that.
      const int n = std::max(1, static_cast<int>(std::ceil(shape.length / (0.5 * shape.radius)))) + 1;
      for (int i = 0; i < n; ++i) {
        const double z = n == 1 ? 0.0 : -0.5 * shape.length + shape.length * i / (n - 1);
        spheres_.push_back({s, Eigen::Vector3d(0, 0, z), 1.04 * shape.radius});
      }
    } else {
      int n[3];
      for (int a = 0; a < 3; ++a) n[a] = std::max(1, static_cast<int>(std::ceil(shape.box_size[a] / 0.03)));
      const Eigen::Vector3d cell = shape.box_size.cwiseQuotient(Eigen::Vector3d(n[0], n[1], n[2]));
      for (int i = 0; i < n[0]; ++i)
        for (int j = 0; j < n[1]; ++j)
          for (int k = 0; k < n[2]; ++k) {
            const Eigen::Vector3d c = -0.5 * shape.box_size + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
            spheres_.push_back({s, c, 0.5 * cell.norm()});
          }
    }
  }
}

bool ArmCollisionChecker::isFree(const WorldModel& map, const retrieval_core::JointVector& q) const {
  const std::vector<Eigen::Isometry3d> poses = model_.shapePoses(q);
  const Eigen::Isometry3d base_to_cabinet = map.cabinet().pose().inverse();
  const std::vector<AlignedBox> walls = cabinetWalls(map.cabinet());
  const CabinetGrid& g = map.grid();
  const Eigen::Vector3d grid_hi = g.origin + g.resolution * Eigen::Vector3d(g.nx, g.ny, g.nz);
  const AlignedBox grid_box{g.origin, grid_hi};
  for (const Sphere& s : spheres_) {
    const Eigen::Vector3d p = base_to_cabinet * (poses[s.shape] * s.centre);
    const double r = s.radius + margin_;
    for (const AlignedBox& w : walls)
      if (pointBoxDistance(p, w) < r) return false;
    if (pointBoxDistance(p, grid_box) >= r) continue;
    const Eigen::Vector3i lo = g.cellOf(p.array() - r).cwiseMax(Eigen::Vector3i::Zero());
    const Eigen::Vector3i hi = g.cellOf(p.array() + r).cwiseMin(Eigen::Vector3i(g.nx - 1, g.ny - 1, g.nz - 1));
    for (int k = lo.z(); k <= hi.z(); ++k)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int i = lo.x(); i <= hi.x(); ++i) {
          if (map.state(g.linear(i, j, k)) == CellState::kFree) continue;
          const Eigen::Vector3d c0 = g.origin + g.resolution * Eigen::Vector3d(i, j, k);
          if (pointBoxDistance(p, {c0, c0.array() + g.resolution}) < r) return false;
        }
  }
  return true;
}

}  // namespace viewpoint_selection
