#include "retrieval_planner/fas.h"

#include <algorithm>

namespace retrieval_planner {

using retrieval_core::CellState;
using retrieval_core::WorldModel;

std::vector<VoxelSet> clusterUnobserved(const WorldModel& map, double max_height, size_t min_cells) {
  const auto& g = map.grid();
  const int kmax = std::min(g.nz, static_cast<int>(std::ceil(max_height / g.resolution)));
  // Only unknown space (WorldModel::unknownSpaceMask) is clustered: the rest starts as seen.
  std::vector<uint8_t> seen = map.unknownSpaceMask();
  for (uint8_t& v : seen) v = !v;
  std::vector<VoxelSet> out;
  for (int k = 0; k < kmax; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const uint32_t start = g.linear(i, j, k);
        if (seen[start]) continue;
        std::vector<uint32_t> cells{start}, stack{start};
        seen[start] = 1;
        while (!stack.empty()) {
          const Eigen::Vector3i c = g.cell(stack.back());
          stack.pop_back();
          static const int nb[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
          for (const auto& d : nb) {
            const Eigen::Vector3i n(c.x() + d[0], c.y() + d[1], c.z() + d[2]);
            if (!g.inside(n) || n.z() >= kmax) continue;
            const uint32_t idx = g.linear(n);
            if (seen[idx]) continue;
            seen[idx] = 1;
            cells.push_back(idx);
            stack.push_back(idx);
          }
        }
        if (cells.size() >= min_cells) out.emplace_back(std::move(cells));
      }
  return out;
}

std::vector<UnobservedCluster> rankClusters(const retrieval_core::UR5eModel& robot, const SearchProblem& problem,
                                            const SearchState& state, const GraspGenerator& grasps,
                                            const FasOptions& options, const Budget& budget) {
  const WorldModel& map = problem.map();
  double tallest = 0.0;
  for (size_t i = 0; i < problem.numObjects(); ++i) tallest = std::max(tallest, problem.model(static_cast<int>(i)).height());
  const double slot_area = problem.options().lattice_step * problem.options().lattice_step;
  std::vector<int> keep_clear;
  problem.candidates(state, &keep_clear);
  const std::vector<int> movers = problem.inTarget(state);

  std::vector<UnobservedCluster> out;
  for (VoxelSet& cells : clusterUnobserved(map, tallest + options.object_height_margin, options.min_cluster_cells)) {
    if (budget.stopRequested()) break;
    UnobservedCluster cl;
    for (uint32_t c : cells.cells()) cl.centroid += map.grid().centre(c);
    cl.centroid /= static_cast<double>(cells.size());
    // The map as it would be if the cluster were observed free, and the problem on it (its
    // motions re-planned with the cluster no longer an obstacle).
    WorldModel opened = map;
    for (uint32_t c : cells.cells()) opened.setState(c, CellState::kFree);
    SearchProblem what_if(robot, opened, problem.reachability(), grasps, problem.options());
    for (int o : movers) {
      size_t checked = 0;
      for (int slot : problem.slotsByDistance(o, state[o])) {
        if (checked >= options.max_slots_per_object || budget.stopRequested()) break;
        // Cheap footprint tests first; the place motion only where the footprint would fit.
        if (!what_if.placementFeasible(state, o, slot, SearchProblem::Region::kOutsideTarget, keep_clear, false)) continue;
        if (problem.placementFeasible(state, o, slot, SearchProblem::Region::kOutsideTarget, keep_clear, false) &&
            problem.placementFeasible(state, o, slot, SearchProblem::Region::kOutsideTarget, keep_clear))
          continue;  // already open without the cluster
        ++checked;
        if (what_if.placementFeasible(state, o, slot, SearchProblem::Region::kOutsideTarget, keep_clear)) ++cl.opened_places;
      }
    }
    cl.score = slot_area * static_cast<double>(cl.opened_places);
    cl.cells = std::move(cells);
    out.push_back(std::move(cl));
  }
  std::stable_sort(out.begin(), out.end(), [](const UnobservedCluster& a, const UnobservedCluster& b) { return a.score > b.score; });
  return out;
}

}  // namespace retrieval_planner
