#include "viewpoint_selection/viewpoint_selector.h"

#include <algorithm>
#include <cmath>
#include <numeric>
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
  if (refine_best < 0 || refine_samples < 0) return "refine_best and refine_samples must be >= 0";
  if (!(refine_sigma >= 0) || !std::isfinite(refine_sigma)) return "refine_sigma must be a distance >= 0";
  if (!(refused_radius >= 0) || !std::isfinite(refused_radius)) return "refused_radius must be a distance >= 0";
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

void ViewpointSelector::refuse(const Viewpoint& view) { refused_.push_back(view.camera_in_cabinet.translation()); }

void ViewpointSelector::setRefused(std::vector<Eigen::Vector3d> cameras) { refused_ = std::move(cameras); }

void ViewpointSelector::dropRefused(std::vector<Viewpoint>* views, size_t from) const {
  if (refused_.empty()) return;
  auto near_refused = [&](const Viewpoint& v) {
    for (const Eigen::Vector3d& r : refused_)
      if ((v.camera_in_cabinet.translation() - r).norm() < params_.refused_radius) return true;
    return false;
  };
  views->erase(std::remove_if(views->begin() + static_cast<std::ptrdiff_t>(from), views->end(), near_refused), views->end());
}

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
  const size_t sampled = result.candidates.size();
  dropRefused(&result.candidates, 0);
  if (result.candidates.empty()) {
    result.message = "no reachable, collision-free viewpoint found in " +
                     std::to_string(params_.sampler.max_attempts) + " sampled poses" +
                     (sampled > 0 ? " away from the " + std::to_string(refused_.size()) + " refused views" : "");
    return result;
  }
  score(map, region, &result.candidates, 0);
  refine(map, region, current, &result.candidates);
  size_t best = 0;
  for (size_t i = 0; i < result.candidates.size(); ++i)
    if (result.candidates[i].gain > result.candidates[best].gain) best = i;  // first of equals wins: deterministic
  const double best_gain = result.candidates[best].gain;
  if (!(best_gain > 0)) {
    result.message = "no reachable view gains anything (" + std::to_string(result.candidates.size()) + " candidates)";
    return result;
  }
  result.ok = true;
  result.best = result.candidates[best];
  result.message = "best of " + std::to_string(result.candidates.size()) + " candidates gains " +
                   std::to_string(static_cast<long>(best_gain)) + " cells";
  return result;
}

void ViewpointSelector::score(const WorldModel& map, const VoxelSet* region, std::vector<Viewpoint>* views,
                              size_t from) const {
  std::vector<Eigen::Isometry3d> cameras;
  for (size_t i = from; i < views->size(); ++i) cameras.push_back((*views)[i].camera_in_cabinet);
  const std::vector<double> gains = scorer_.score(map, cameras, region, params_.sampler.threads);
  for (size_t i = from; i < views->size(); ++i) (*views)[i].gain = gains[i - from];
}

void ViewpointSelector::refine(const WorldModel& map, const VoxelSet* region, const JointVector& current,
                               std::vector<Viewpoint>* candidates) {
  if (params_.refine_best == 0 || params_.refine_samples == 0) return;
  std::vector<size_t> order(candidates->size());
  std::iota(order.begin(), order.end(), 0);
  const size_t seeds = std::min(order.size(), static_cast<size_t>(params_.refine_best));
  std::partial_sort(order.begin(), order.begin() + seeds, order.end(), [&](size_t a, size_t b) {
    return (*candidates)[a].gain > (*candidates)[b].gain || ((*candidates)[a].gain == (*candidates)[b].gain && a < b);
  });
  std::vector<Viewpoint> best;
  for (size_t k = 0; k < seeds; ++k)
    if ((*candidates)[order[k]].gain > 0) best.push_back((*candidates)[order[k]]);
  if (best.empty()) return;  // nothing seen from any candidate: no neighbourhood to search
  const size_t from = candidates->size();
  for (Viewpoint& v : sampler_.around(map, best, params_.refine_samples, params_.refine_sigma, current, rng_))
    candidates->push_back(std::move(v));
  dropRefused(candidates, from);
  score(map, region, candidates, from);
}

}  // namespace viewpoint_selection
