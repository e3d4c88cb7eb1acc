#include "octomap_fusion/ray_inserter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace octomap_fusion {

using retrieval_core::CabinetGrid;
using retrieval_core::WorldModel;

namespace {
constexpr float kKeyHalfRange = 1 << 20;  // end keys hold 21 bits per axis
}  // namespace

InsertStats RayInserter::insert(const FilteredCloud& cloud, WorldModel& map, const InsertParams& params) {
  const CabinetGrid& grid = map.grid();
  InsertStats stats;
  const size_t threads = static_cast<size_t>(std::max(1, params.threads));
  if (workers_.size() != threads || workers_[0].stamp.size() != grid.size() ||
      scan_ >= std::numeric_limits<uint32_t>::max() / 2 - 1) {
    workers_.assign(threads, Worker());
    for (auto& w : workers_) w.stamp.assign(grid.size(), 0u);
    scan_ = 0;
  }
  ++scan_;
  const uint32_t hit_stamp = 2 * scan_ + 1, miss_stamp = 2 * scan_;
  hits_.clear();
  cast_.clear();
  std::vector<uint32_t>& stamp = workers_[0].stamp;

  // Hits first, so that the traversal below never records a cell that is also an end cell. A ray
  // that crosses a wall counts for nothing, its end included.
  clips_.resize(cloud.ends.size());
  std::vector<int> end_cell(cloud.ends.size(), -1);
  for (size_t r = 0; r < cloud.ends.size(); ++r) {
    clips_[r] = clip(cloud.origin, cloud.ends[r], grid);
    if (clips_[r].status == Clip::kMissed) ++stats.missed_box;
    if (clips_[r].status == Clip::kBlocked) ++stats.blocked_by_wall;
    if (!cloud.hit[r] || clips_[r].status != Clip::kInside) continue;
    const Eigen::Vector3i c = grid.cellOf(cloud.ends[r].cast<double>());
    if (!grid.inside(c)) continue;
    const uint32_t idx = grid.linear(c);
    end_cell[r] = static_cast<int>(idx);
    if (stamp[idx] != hit_stamp) {
      stamp[idx] = hit_stamp;
      hits_.push_back(idx);
    }
  }
  if (params.dedupe_subdivision > 0) {
    size_t slots = 1024;
    while (slots < 2 * cloud.ends.size()) slots *= 2;
    end_keys_.assign(slots, 0u);
  }
  const float sub = static_cast<float>(params.dedupe_subdivision / grid.resolution);
  const Eigen::Vector3f grid_origin = grid.origin.cast<float>();
  for (size_t r = 0; r < cloud.ends.size(); ++r) {
    if (clips_[r].status != Clip::kInside) continue;
    // 21 bits per axis, offset so that keys are positive; +1 keeps 0 free for "empty". An end
    // beyond the key range (a free-space ray kilometres long) is always cast: its key would alias.
    const Eigen::Vector3f u = (cloud.ends[r] - grid_origin) * sub;
    const auto in_range = [](float v) { return v >= -kKeyHalfRange && v < kKeyHalfRange; };
    if (params.dedupe_subdivision > 0 && in_range(u.x()) && in_range(u.y()) && in_range(u.z())) {
      const auto axis = [](float v) { return static_cast<uint64_t>(static_cast<int64_t>(std::floor(v)) + (1 << 20)); };
      const uint64_t key = ((axis(u.z()) << 42) | (axis(u.y()) << 21) | axis(u.x())) + 1;
      if (!firstEndIn(key)) continue;
    }
    cast_.push_back(r);
  }

  // Every worker knows the hits, so that no worker records a hit cell as passed.
  for (size_t t = 1; t < threads; ++t)
    for (uint32_t idx : hits_) workers_[t].stamp[idx] = hit_stamp;
  const auto run = [&](size_t t) {
    Worker& w = workers_[t];
    w.misses.clear();
    const size_t lo = cast_.size() * t / threads, hi = cast_.size() * (t + 1) / threads;
    for (size_t i = lo; i < hi; ++i) traverse(clips_[cast_[i]], end_cell[cast_[i]], grid, w);
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(run, t);
  run(0);
  for (auto& th : pool) th.join();
  std::vector<uint32_t>& misses = workers_[0].misses;
  for (size_t t = 1; t < threads; ++t)
    for (uint32_t idx : workers_[t].misses)
      if (stamp[idx] < miss_stamp) {
        stamp[idx] = miss_stamp;
        misses.push_back(idx);
      }

  for (uint32_t idx : misses) map.integrateMiss(idx);
  for (uint32_t idx : hits_) map.integrateHit(idx);
  stats.rays = cloud.ends.size();
  stats.cast = cast_.size();
  stats.hit_cells = hits_.size();
  stats.miss_cells = misses.size();
  return stats;
}

bool RayInserter::firstEndIn(uint64_t key) {
  const size_t mask = end_keys_.size() - 1;
  for (size_t i = (key * 0x9E3779B97F4A7C15ULL) >> 20 & mask;; i = (i + 1) & mask) {
    if (end_keys_[i] == key) return false;
    if (end_keys_[i] == 0) {
      end_keys_[i] = key;
      return true;
    }
  }
}

RayInserter::Clip RayInserter::clip(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, const CabinetGrid& grid) {
  // Grid units: cell (i, j, k) spans [i, i+1) x [j, j+1) x [k, k+1); the segment is o + t d, t in [0, 1].
  Clip k;
  const double inv = 1.0 / grid.resolution;
  for (int i = 0; i < 3; ++i) {
    k.o[i] = (origin[i] - grid.origin[i]) * inv;
    k.d[i] = (end[i] - origin[i]) * inv;
  }
  const int n[3] = {grid.nx, grid.ny, grid.nz};
  // Clip to the box (slabs), remembering through which face the ray enters.
  double t_out = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(k.d[i]) < 1e-12) {
      if (k.o[i] < 0.0 || k.o[i] >= n[i]) return k;  // misses the box
      continue;
    }
    double ta = (0.0 - k.o[i]) / k.d[i], tb = (n[i] - k.o[i]) / k.d[i];
    if (ta > tb) std::swap(ta, tb);
    if (ta > k.t_in) { k.t_in = ta; k.entry_dim = i; }
    t_out = std::min(t_out, tb);
  }
  if (k.t_in >= t_out) return k;
  // Entering from outside anywhere but the opening means crossing a wall: the wall stops the ray.
  k.status = k.entry_dim >= 0 && !(k.entry_dim == 0 && k.d[0] > 0.0) ? Clip::kBlocked : Clip::kInside;
  return k;
}

void RayInserter::traverse(const Clip& k, int end_cell, const CabinetGrid& grid, Worker& worker) const {
  const double* o = k.o;
  const double* d = k.d;
  const double t_in = k.t_in;
  const int entry_dim = k.entry_dim;
  const int n[3] = {grid.nx, grid.ny, grid.nz};
  int c[3], step[3];
  double t_max[3], t_delta[3];
  const int64_t stride[3] = {1, grid.nx, static_cast<int64_t>(grid.nx) * grid.ny};
  int64_t idx = 0;
  for (int i = 0; i < 3; ++i) {
    c[i] = std::clamp(static_cast<int>(std::floor(o[i] + t_in * d[i])), 0, n[i] - 1);
    if (i == entry_dim) c[i] = 0;
    idx += c[i] * stride[i];
    if (d[i] > 0.0) {
      step[i] = 1;
      t_max[i] = (c[i] + 1 - o[i]) / d[i];
      t_delta[i] = 1.0 / d[i];
    } else if (d[i] < 0.0) {
      step[i] = -1;
      t_max[i] = (c[i] - o[i]) / d[i];
      t_delta[i] = -1.0 / d[i];
    } else {
      step[i] = 0;
      t_max[i] = t_delta[i] = std::numeric_limits<double>::infinity();
    }
  }

  const uint32_t miss_stamp = 2 * scan_;
  uint32_t* stamp = worker.stamp.data();
  for (;;) {
    if (idx == end_cell) break;
    if (stamp[idx] < miss_stamp) {
      stamp[idx] = miss_stamp;
      worker.misses.push_back(static_cast<uint32_t>(idx));
    }
    const int dim = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    if (t_max[dim] > 1.0) break;  // the segment ends in this cell
    c[dim] += step[dim];
    if (c[dim] < 0 || c[dim] >= n[dim]) break;  // leaves the box
    idx += step[dim] * stride[dim];
    t_max[dim] += t_delta[dim];
  }
}

}  // namespace octomap_fusion
