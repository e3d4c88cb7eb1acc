#include "viewpoint_selection/ray_scorer.h"

#include <algorithm>
#include <stdexcept>
#include <thread>

namespace viewpoint_selection {

using retrieval_core::CabinetGrid;
using retrieval_core::CellState;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;

namespace {

// Per-cell code for the inner loop: one byte lookup decides pass / count / stop.
enum Code : uint8_t { kPass = 0, kCount = 1, kStop = 2 };

std::vector<uint8_t> codes(const WorldModel& map, const VoxelSet* region) {
  const size_t n = map.grid().size();
  std::vector<uint8_t> out(n, kPass);
  for (uint32_t c = 0; c < n; ++c) {
    const CellState s = map.state(c);
    if (s == CellState::kOccupied) out[c] = kStop;
    else if (s == CellState::kUnobserved && region == nullptr) out[c] = kCount;
  }
  if (region != nullptr)
    for (uint32_t c : region->cells())
      if (c < n && map.state(c) == CellState::kUnobserved) out[c] = kCount;
  return out;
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

RayScorer::RayScorer(const retrieval_core::CameraIntrinsics& in, int cols, int rows) : max_range_(in.max_range) {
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
}

std::vector<double> RayScorer::score(const WorldModel& map, const std::vector<Eigen::Isometry3d>& cameras,
                                     const VoxelSet* region, int threads) const {
  std::vector<double> gains(cameras.size(), 0.0);
  if (cameras.empty()) return gains;
  const std::vector<uint8_t> code = codes(map, region);
  const int workers = std::max(1, std::min<int>(threads, static_cast<int>(cameras.size())));
  auto work = [&](int w) {
    // Each worker marks counted cells with the pose's stamp, so no per-pose clearing is needed.
    std::vector<uint32_t> stamp(code.size(), 0);
    for (size_t i = w; i < cameras.size(); i += workers) {
      const uint32_t mark = static_cast<uint32_t>(i + 1);
      const Eigen::Vector3d o = cameras[i].translation();
      const Eigen::Matrix3d R = cameras[i].linear();
      size_t gain = 0;
      for (const Eigen::Vector3d& d : directions_)
        traverse(map, o, R * d, max_range_, [&](uint32_t c) {
          const uint8_t k = code[c];
          if (k == kCount && stamp[c] != mark) {
            stamp[c] = mark;
            ++gain;
          }
          return k != kStop;
        });
      gains[i] = static_cast<double>(gain);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  return gains;
}

VoxelSet RayScorer::reachedCells(const WorldModel& map, const Eigen::Isometry3d& camera, const VoxelSet* region) const {
  const std::vector<uint8_t> code = codes(map, region);
  std::vector<uint32_t> out;
  for (const Eigen::Vector3d& d : directions_)
    traverse(map, camera.translation(), camera.linear() * d, max_range_, [&](uint32_t c) {
      if (code[c] == kCount) out.push_back(c);
      return code[c] != kStop;
    });
  return VoxelSet(std::move(out));
}

}  // namespace viewpoint_selection
