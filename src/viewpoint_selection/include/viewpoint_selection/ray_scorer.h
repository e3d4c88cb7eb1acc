// Predicted information gain of a camera pose: pin-hole rays (a subsampled grid of the camera's real
// intrinsics) cast through the three-state map by 3-D DDA. ROS-free.
//
// Prediction rule (our choice, the paper leaves it open): a ray passes through free AND unobserved
// cells (an unobserved cell may well be free) and stops at the first occupied cell, at a cabinet wall
// (leaving the inner box anywhere but through the opening) or at the camera's maximum range. Every
// unobserved cell of the region of interest a ray reaches counts once per pose. This is the
// optimistic "unknown is see-through" utility of classical frontier next-best-view methods; the
// pessimistic alternative (stop at the first unobserved cell) would rate every view of a fresh map
// as one cell deep and make all views alike.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "retrieval_core/camera_model.h"
#include "retrieval_core/world_model.h"

namespace viewpoint_selection {

class RayScorer {
 public:
  // cols x rows rays spread evenly over the full image of `intrinsics` (pixel centres of a coarse
  // grid); cols, rows >= 1, throws std::invalid_argument otherwise.
  RayScorer(const retrieval_core::CameraIntrinsics& intrinsics, int cols, int rows);

  // Unit ray directions in the optical frame (z forward, x right, y down).
  const std::vector<Eigen::Vector3d>& directions() const { return directions_; }
  double maxRange() const { return max_range_; }

  // Gains of many camera poses (cabinet frame) at once, in parallel over `threads` workers; the
  // result does not depend on the thread count. `region` == nullptr: every unobserved cell counts
  // (coverage mode); otherwise only unobserved cells of the region (cells outside the grid ignored).
  std::vector<double> score(const retrieval_core::WorldModel& map, const std::vector<Eigen::Isometry3d>& cameras,
                            const retrieval_core::VoxelSet* region = nullptr, int threads = 2) const;

  // score() walks four rays at once with AVX2 where the CPU has it (the default), else one at a
  // time; the gains are the same. false forces the one-at-a-time walk (tests compare the two).
  void setVectorWalk(bool on);
  bool vectorWalk() const { return vector_walk_; }

  // The unobserved region cells one pose would reach (tests, markers).
  retrieval_core::VoxelSet reachedCells(const retrieval_core::WorldModel& map, const Eigen::Isometry3d& camera,
                                        const retrieval_core::VoxelSet* region = nullptr) const;

  // Grid cells a ray crosses, in order (3-D DDA): calls visit(cell) for each until visit returns
  // false, the ray leaves the grid (a wall, or out through the opening) or passes max_range.
  // `origin`, `dir` (unit) in the cabinet frame. Returns false when the ray never enters the inner
  // box (a wall in the way).
  template <class Visit>
  static bool traverse(const retrieval_core::WorldModel& map, const Eigen::Vector3d& origin,
                       const Eigen::Vector3d& dir, double max_range, Visit&& visit);

 private:
  std::vector<Eigen::Vector3d> directions_;
  double max_range_;
  // directions_ in small tiles of the image, the order score() walks them: neighbouring rays run
  // one after the other and find the cells they share still in cache.
  std::vector<Eigen::Vector3d> walk_order_;
  bool vector_walk_;
};

// Entry of a ray into the grid box: t >= 0 where it first lies inside, or < 0 when it misses the box
// or would pass through a wall first (only the open front face x = 0 admits rays from outside).
double gridEntry(const retrieval_core::CabinetGrid& grid, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir);

template <class Visit>
bool RayScorer::traverse(const retrieval_core::WorldModel& map, const Eigen::Vector3d& origin,
                         const Eigen::Vector3d& dir, double max_range, Visit&& visit) {
  const retrieval_core::CabinetGrid& g = map.grid();
  const double t0 = gridEntry(g, origin, dir);
  if (t0 < 0.0 || t0 > max_range) return false;
  const Eigen::Vector3d u = (origin + t0 * dir - g.origin) / g.resolution;  // grid units at entry
  const int n[3] = {g.nx, g.ny, g.nz};
  int cell[3], step[3];
  double t_max[3], t_delta[3];
  for (int a = 0; a < 3; ++a) {
    cell[a] = std::min(std::max(static_cast<int>(std::floor(u[a])), 0), n[a] - 1);
    step[a] = dir[a] > 0 ? 1 : -1;
    const double inv = dir[a] != 0.0 ? std::abs(g.resolution / dir[a]) : 1e300;
    t_delta[a] = inv;
    const double boundary = dir[a] > 0 ? cell[a] + 1 - u[a] : u[a] - cell[a];
    t_max[a] = dir[a] != 0.0 ? t0 + boundary * inv : 1e300;
  }
  const long stride[3] = {step[0], static_cast<long>(step[1]) * g.nx, static_cast<long>(step[2]) * g.nx * g.ny};
  // Axis of the nearest boundary from three comparisons through a table: branch-free, since the
  // choice is close to random along a ray and mispredicted branches would dominate the loop.
  static constexpr int kAxis[8] = {2, 1, 2, 1, 2, 2, 0, 0};  // index b01 << 2 | b02 << 1 | b12
  long index = g.linear(cell[0], cell[1], cell[2]);
  while (true) {
    if (!visit(static_cast<uint32_t>(index))) return true;
    const int a = kAxis[(t_max[0] < t_max[1]) << 2 | (t_max[0] < t_max[2]) << 1 | (t_max[1] < t_max[2])];
    if (t_max[a] > max_range) return true;
    cell[a] += step[a];
    if (static_cast<unsigned>(cell[a]) >= static_cast<unsigned>(n[a])) return true;  // a wall, or out of the opening
    index += stride[a];
    t_max[a] += t_delta[a];
  }
}

}  // namespace viewpoint_selection
