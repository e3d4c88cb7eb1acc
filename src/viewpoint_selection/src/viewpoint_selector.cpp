#include "viewpoint_selection/viewpoint_selector.h"

#include <stdexcept>

namespace viewpoint_selection {

using retrieval_core::CellState;
using retrieval_core::JointVector;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;

namespace {
SelectorParams checked(const SelectorParams& p) {
  const std::string error = p.validate();
  if (!error.empty()) throw std::invalid_argument("SelectorParams: " + error);
  return p;
}
}  // namespace

std::string SelectorParams::validate() const {
  if (ray_cols < 1 || ray_rows < 1)
    return "ray grid must be at least 1x1 (got " + std::to_string(ray_cols) + "x" + std::to_string(ray_rows) + ")";
  const std::string s = sampler.validate();
  return s.empty() ? "" : "sampler: " + s;
}

ViewpointSelector::ViewpointSelector(const retrieval_core::UR5eModel& model,
                                     const retrieval_core::CameraIntrinsics& intrinsics, const SelectorParams& params)
    : params_(checked(params)),
      sampler_(model, params.sampler),
      scorer_(intrinsics, params.ray_cols, params.ray_rows),
      rng_(params.seed) {}

void ViewpointSelector::reseed(uint64_t seed) {
  params_.seed = seed;
  rng_ = retrieval_core::Random(seed);
}

Selection ViewpointSelector::selectCoverage(const WorldModel& map, const JointVector& current) {
  Selection result;
  if (map.count(CellState::kUnobserved) == 0) {
    result.message = "the map is fully observed: no view gains anything";
    return result;
  }
  result.frontiers = frontierClusters(map, params_.min_frontier_cluster);
  std::vector<Focus> foci;
  for (const CellCluster& c : result.frontiers) foci.push_back({c.centroid, static_cast<double>(c.cells.size())});
  // No frontier yet (nothing observed free, e.g. the very first view): aim at the unknown's centroid.
  if (foci.empty()) foci.push_back({centroid(map.grid(), map.cellsInState(CellState::kUnobserved)), 1.0});
  return select(map, foci, nullptr, current, std::move(result));
}

Selection ViewpointSelector::selectRegion(const WorldModel& map, const VoxelSet& region, const JointVector& current) {
  Selection result;
  if (!region.empty() && region.cells().back() >= map.grid().size()) {
    result.message = "region cell index " + std::to_string(region.cells().back()) + " outside the map grid (" +
                     std::to_string(map.grid().size()) + " cells)";
    return result;
  }
  const VoxelSet unobserved = map.cellsInState(CellState::kUnobserved, region);
  if (unobserved.empty()) {
    result.message = region.empty() ? "empty region" : "the region is already observed: no view gains anything";
    return result;
  }
  // A region may be several volumes apart (V_target and the pick volumes): candidates look at each
  // of its pieces, in proportion to its size, and are scored on the whole region, so that a view
  // seeing two pieces at once wins over one seeing either alone.
  std::vector<Focus> foci;
  for (const CellCluster& c : clusterCells(map.grid(), unobserved))
    foci.push_back({c.centroid, static_cast<double>(c.cells.size())});
  return select(map, foci, &unobserved, current, std::move(result));
}

Selection ViewpointSelector::select(const WorldModel& map, const std::vector<Focus>& foci, const VoxelSet* region,
                                    const JointVector& current, Selection result) {
  result.candidates = sampler_.sample(map, foci, current, rng_);
  if (result.candidates.empty()) {
    result.message = "no reachable, collision-free viewpoint found in " +
                     std::to_string(params_.sampler.max_attempts) + " sampled poses";
    return result;
  }
  std::vector<Eigen::Isometry3d> cameras;
  for (const Viewpoint& v : result.candidates) cameras.push_back(v.camera_in_cabinet);
  const std::vector<double> gains = scorer_.score(map, cameras, region, params_.sampler.threads);
  size_t best = 0;
  for (size_t i = 0; i < gains.size(); ++i) {
    result.candidates[i].gain = gains[i];
    if (gains[i] > gains[best]) best = i;  // first of equals wins: deterministic
  }
  if (!(gains[best] > 0)) {
    result.message = "no reachable view gains anything (" + std::to_string(result.candidates.size()) + " candidates)";
    return result;
  }
  result.ok = true;
  result.best = result.candidates[best];
  result.message = "best of " + std::to_string(result.candidates.size()) + " candidates gains " +
                   std::to_string(static_cast<long>(gains[best])) + " cells";
  return result;
}

}  // namespace viewpoint_selection
