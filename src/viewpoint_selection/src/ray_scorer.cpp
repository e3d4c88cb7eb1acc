#include "viewpoint_selection/ray_scorer.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

#include "ray_walk.h"

namespace viewpoint_selection {

using retrieval_core::CabinetGrid;
using retrieval_core::CellState;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;

namespace {

using namespace ray_walk;  // Code values

// The codes on a grid padded by one cell of kStop all round: a ray leaving the inner box (a wall,
// or back out of the opening) stops on the border, so the inner loop needs no bounds checks.
struct PaddedCodes {
  int px = 0, py = 0;  // padded sizes along x, y
  std::vector<uint8_t> code;
  long index(int i, int j, int k) const { return (static_cast<long>(k + 1) * py + (j + 1)) * px + (i + 1); }
};

PaddedCodes codes(const WorldModel& map, const VoxelSet* region) {
  const CabinetGrid& g = map.grid();
  PaddedCodes out;
  out.px = g.nx + 2;
  out.py = g.ny + 2;
  out.code.assign(static_cast<size_t>(out.px) * out.py * (g.nz + 2), kStop);
  std::vector<char> in_region;
  if (region != nullptr) {
    in_region.assign(g.size(), 0);
    for (uint32_t c : region->cells())
      if (c < g.size()) in_region[c] = 1;
  }
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const uint32_t c = g.linear(i, j, k);
        const CellState s = map.state(c);
        out.code[out.index(i, j, k)] = s == CellState::kOccupied ? kStop
                                       : s == CellState::kUnobserved && (region == nullptr || in_region[c]) ? kCount
                                                                                                            : kPass;
      }
  return out;
}

// Sets up one ray's DDA at its entry into the grid. A ray that leaves the box a cell short of
// max range or nearer ends on the stop border first: it joins `unbounded`, whose loop skips the
// range test. Any other ray is walked here with the range test; returns what it counted.
size_t startRay(const CabinetGrid& g, const PaddedCodes& pad, uint8_t* code, const Eigen::Vector3d& o,
                const Eigen::Vector3d& d, double max_range, uint8_t stamp, std::vector<Ray>& unbounded) {
  const double t0 = gridEntry(g, o, d);
  if (t0 < 0.0 || t0 > max_range) return 0;
  const Eigen::Vector3d u = (o + t0 * d - g.origin) / g.resolution;
  const int n[3] = {g.nx, g.ny, g.nz};
  const long stride[3] = {1, pad.px, static_cast<long>(pad.px) * pad.py};
  int cell[3];
  long step[3];
  double t_next[3], t_delta[3];
  double t_exit = 1e300;  // where the ray leaves the grid box
  for (int a = 0; a < 3; ++a) {
    // Truncation instead of floor: they differ only below 0, where the clamp gives 0 either way.
    cell[a] = std::min(std::max(static_cast<int>(u[a]), 0), n[a] - 1);
    step[a] = d[a] > 0 ? stride[a] : -stride[a];
    t_delta[a] = d[a] != 0.0 ? std::abs(g.resolution / d[a]) : 1e300;
    t_next[a] = d[a] != 0.0 ? t0 + (d[a] > 0 ? cell[a] + 1 - u[a] : u[a] - cell[a]) * t_delta[a] : 1e300;
    t_exit = std::min(t_exit, t_next[a] + (d[a] > 0 ? n[a] - 1 - cell[a] : cell[a]) * t_delta[a]);
  }
  constexpr double kScale = 4294967296.0;  // fixed point, 2^-32 m
  constexpr int64_t kFar = int64_t(1) << 62;
  auto fixed = [&](double t) { return t * kScale < static_cast<double>(kFar) ? static_cast<int64_t>(t * kScale) : kFar; };
  const Ray r{code + pad.index(cell[0], cell[1], cell[2]),
              fixed(t_next[0]), fixed(t_next[1]), fixed(t_next[2]),
              fixed(t_delta[0]), fixed(t_delta[1]), fixed(t_delta[2]),
              step[0], step[1], step[2]};
  if (t_exit + g.resolution < max_range) {
    unbounded.push_back(r);
    return 0;
  }
  return walk<true>(r, stamp, fixed(max_range));
}

}  // namespace

double gridEntry(const CabinetGrid& g, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) {
  const Eigen::Vector3d lo = g.origin;
  const Eigen::Vector3d hi = g.origin + g.resolution * Eigen::Vector3d(g.nx, g.ny, g.nz);
  if ((origin.array() >= lo.array()).all() && (origin.array() < hi.array()).all()) return 0.0;
  double t_near = -1e300, t_far = 1e300;
  int near_axis = -1;
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0.0) {
      if (origin[a] < lo[a] || origin[a] >= hi[a]) return -1.0;
      continue;
    }
    double t1 = (lo[a] - origin[a]) / dir[a], t2 = (hi[a] - origin[a]) / dir[a];
    if (t1 > t2) std::swap(t1, t2);
    if (t1 > t_near) {
      t_near = t1;
      near_axis = a;
    }
    t_far = std::min(t_far, t2);
  }
  if (t_near > t_far || t_near < 0.0) return -1.0;
  // From outside only the open front (x = 0 face, entered in +x) lets a ray in.
  if (near_axis != 0 || dir.x() <= 0.0) return -1.0;
  return t_near;
}

RayScorer::RayScorer(const retrieval_core::CameraIntrinsics& in, int cols, int rows)
    : max_range_(in.max_range), vector_walk_(ray_walk::cpuHasAvx2()) {
  if (cols < 1 || rows < 1 || in.width < 1 || in.height < 1 || !(in.fx > 0) || !(in.fy > 0))
    throw std::invalid_argument("RayScorer: ray grid and intrinsics must be positive (cols " + std::to_string(cols) +
                                ", rows " + std::to_string(rows) + ")");
  directions_.reserve(static_cast<size_t>(cols) * rows);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      // Centre of coarse pixel (c, r) in real pixel coordinates (pixel centres at integer + 0.5 - 0.5).
      const double u = (c + 0.5) * in.width / cols - 0.5;
      const double v = (r + 0.5) * in.height / rows - 0.5;
      directions_.push_back(in.ray(u, v).normalized());
    }
  constexpr int tile = 4;
  walk_order_.reserve(directions_.size());
  for (int r0 = 0; r0 < rows; r0 += tile)
    for (int c0 = 0; c0 < cols; c0 += tile)
      for (int r = r0; r < std::min(rows, r0 + tile); ++r)
        for (int c = c0; c < std::min(cols, c0 + tile); ++c) walk_order_.push_back(directions_[r * cols + c]);
}

std::vector<double> RayScorer::score(const WorldModel& map, const std::vector<Eigen::Isometry3d>& cameras,
                                     const VoxelSet* region, int threads) const {
  std::vector<double> gains(cameras.size(), 0.0);
  if (cameras.empty()) return gains;
  const PaddedCodes pad = codes(map, region);
  const int workers = std::max(1, std::min<int>(threads, static_cast<int>(cameras.size())));
  // Workers take the next pose as they become free (on a shared machine one may get fewer turns);
  // a pose's gain does not depend on which worker scores it, or after which poses.
  std::atomic<size_t> next_pose{0};
  auto work = [&]() {
    // Each worker stamps counted cells in its own copy of the codes, one stamp value per pose; when
    // the stamps run out the copy is refreshed.
    std::vector<uint8_t> local = pad.code;
    std::vector<Ray> unbounded;
    unsigned stamp = kFirstStamp;
    for (size_t i; (i = next_pose++) < cameras.size(); ++stamp) {
      if (stamp > kLastStamp) {
        local = pad.code;
        stamp = kFirstStamp;
      }
      const Eigen::Vector3d o = cameras[i].translation();
      const Eigen::Matrix3d R = cameras[i].linear();
      size_t n = 0;
      unbounded.clear();
      for (const Eigen::Vector3d& d : walk_order_)
        n += startRay(map.grid(), pad, local.data(), o, R * d, max_range_, static_cast<uint8_t>(stamp), unbounded);
      n += walkAll(unbounded, static_cast<uint8_t>(stamp), vector_walk_);
      gains[i] = static_cast<double>(n);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  return gains;
}

void RayScorer::setVectorWalk(bool on) { vector_walk_ = on && ray_walk::cpuHasAvx2(); }

VoxelSet RayScorer::reachedCells(const WorldModel& map, const Eigen::Isometry3d& camera, const VoxelSet* region) const {
  // The plain visitor walk (not the scoring loop above), so tests can hold one against the other.
  std::vector<uint32_t> out;
  for (const Eigen::Vector3d& d : directions_)
    traverse(map, camera.translation(), camera.linear() * d, max_range_, [&](uint32_t c) {
      const CellState s = map.state(c);
      if (s == CellState::kUnobserved && (region == nullptr || region->contains(c))) out.push_back(c);
      return s != CellState::kOccupied;
    });
  return VoxelSet(std::move(out));
}

}  // namespace viewpoint_selection
