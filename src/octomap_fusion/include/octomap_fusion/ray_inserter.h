// Fast ray-cast insertion into the dense cabinet grid: a 3-D DDA (Amanatides & Woo) per ray, with a
// per-scan stamp per cell instead of octomap's hashed key sets. Semantics follow
// octomap::OcTree::insertPointCloud: the cells a ray passes are misses, its end cell a hit, and a
// cell both hit and passed in one scan is updated as a hit only. Rays from outside the cabinet enter
// through the opening (the x = 0 face); a ray that would enter through a wall is blocked by it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "octomap_fusion/cloud_filter.h"
#include "retrieval_core/world_model.h"

namespace octomap_fusion {

struct InsertParams {
  // Cast one ray per distinct end sub-cell (the first return in cloud order; the cell split
  // `dedupe_subdivision` times per axis; 0 = cast every ray). Like octomap's `discretize` at 1: the
  // rays into one small cell from one origin form a thin cone that passes nearly the same cells, so
  // this changes few cells and saves most of the traversal.
  int dedupe_subdivision = 1;
  // Rays are traversed by this many threads, each with its own stamps and miss list, merged in
  // thread order: the result is the same set of cells for any thread count.
  int threads = 1;
};

struct InsertStats {
  size_t rays = 0, cast = 0, blocked_by_wall = 0, missed_box = 0, hit_cells = 0, miss_cells = 0;
};

class RayInserter {
 public:
  // Integrates one scan into `map` (log-odds hit/miss with clamping, from map.params()).
  InsertStats insert(const FilteredCloud& cloud, retrieval_core::WorldModel& map, const InsertParams& params = {});

  size_t memoryBytes() const {
    size_t bytes = end_keys_.capacity() * sizeof(uint64_t);
    for (const auto& w : workers_) bytes += w.stamp.capacity() * sizeof(uint32_t);
    return bytes;
  }

 private:
  // A ray in grid units (o + t d, t in [0, 1]) clipped to the grid box.
  struct Clip {
    enum Status { kMissed, kBlocked, kInside } status = kMissed;
    double o[3], d[3];
    double t_in = 0.0;
    int entry_dim = -1;  // face through which it enters from outside, -1 when it starts inside
  };
  static Clip clip(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, const retrieval_core::CabinetGrid& grid);
  struct Worker {
    std::vector<uint32_t> stamp;  // per cell: 2*scan = passed this scan, 2*scan+1 = hit this scan
    std::vector<uint32_t> misses;
  };
  void traverse(const Clip& clip, int end_cell, const retrieval_core::CabinetGrid& grid, Worker& worker) const;

  std::vector<Worker> workers_;  // workers_[0] also holds the merged result
  // Open-addressing set of the end sub-cells cast this scan (0 = empty slot).
  bool firstEndIn(uint64_t key);
  std::vector<uint64_t> end_keys_;
  uint32_t scan_ = 0;
  std::vector<uint32_t> hits_;
  std::vector<size_t> cast_;  // rays to traverse this scan
  std::vector<Clip> clips_;
};

}  // namespace octomap_fusion
