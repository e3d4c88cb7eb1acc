#include "viewpoint_selection/frontiers.h"

#include <algorithm>

namespace viewpoint_selection {

using retrieval_core::CabinetGrid;
using retrieval_core::CellState;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;

VoxelSet frontierCells(const WorldModel& map) {
  const CabinetGrid& g = map.grid();
  static const int kN[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<uint32_t> out;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const uint32_t c = g.linear(i, j, k);
        if (map.state(c) != CellState::kFree) continue;
        for (const auto& n : kN) {
          const int a = i + n[0], b = j + n[1], d = k + n[2];
          if (g.inside(a, b, d) && map.state(g.linear(a, b, d)) == CellState::kUnobserved) {
            out.push_back(c);
            break;
          }
        }
      }
  return VoxelSet(std::move(out));
}

Eigen::Vector3d centroid(const CabinetGrid& grid, const VoxelSet& cells) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (uint32_t c : cells.cells()) sum += grid.centre(c);
  return cells.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(cells.size()));
}

std::vector<CellCluster> clusterCells(const CabinetGrid& grid, const VoxelSet& cells, size_t min_size) {
  const std::vector<uint32_t>& all = cells.cells();
  std::vector<char> done(all.size(), 0);
  // Index lookup within the sorted cell list (binary search keeps memory proportional to the set).
  auto position = [&](uint32_t c) -> long {
    auto it = std::lower_bound(all.begin(), all.end(), c);
    return it != all.end() && *it == c ? static_cast<long>(it - all.begin()) : -1;
  };
  std::vector<CellCluster> clusters;
  std::vector<uint32_t> stack, members;
  for (size_t s = 0; s < all.size(); ++s) {
    if (done[s]) continue;
    done[s] = 1;
    stack.assign(1, all[s]);
    members.clear();
    while (!stack.empty()) {
      const uint32_t c = stack.back();
      stack.pop_back();
      members.push_back(c);
      const Eigen::Vector3i p = grid.cell(c);
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const Eigen::Vector3i q = p + Eigen::Vector3i(di, dj, dk);
            if ((di | dj | dk) == 0 || !grid.inside(q)) continue;
            const long at = position(grid.linear(q));
            if (at >= 0 && !done[at]) {
              done[at] = 1;
              stack.push_back(all[at]);
            }
          }
    }
    if (members.size() < min_size) continue;
    CellCluster cluster;
    cluster.cells = VoxelSet(members);
    cluster.centroid = centroid(grid, cluster.cells);
    clusters.push_back(std::move(cluster));
  }
  // Discovery order is by first cell already; a stable sort by size keeps ties in that order.
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const CellCluster& a, const CellCluster& b) { return a.cells.size() > b.cells.size(); });
  return clusters;
}

std::vector<CellCluster> frontierClusters(const WorldModel& map, size_t min_size) {
  return clusterCells(map.grid(), frontierCells(map), min_size);
}

}  // namespace viewpoint_selection
