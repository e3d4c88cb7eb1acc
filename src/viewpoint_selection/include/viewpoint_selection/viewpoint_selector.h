// Next-best-view selection: sample feasible candidates aimed at foci (frontier cluster centroids in
// coverage mode, the region's unobserved centroid in region mode), score them by ray casting, and
// return the best. ROS-free; deterministic for a seed (each call advances the selector's stream).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "retrieval_core/camera_model.h"
#include "retrieval_core/random.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_core/world_model.h"
#include "viewpoint_selection/candidate_sampler.h"
#include "viewpoint_selection/frontiers.h"
#include "viewpoint_selection/ray_scorer.h"
#include "viewpoint_selection/viewpoint_source.h"

namespace viewpoint_selection {

struct SelectorParams {
  SamplerParams sampler;
  int ray_cols = 64, ray_rows = 36;
  size_t min_frontier_cluster = 5;  // smaller frontier clusters are noise, not foci
  // Local refinement: the refine_best best-scoring candidates are each perturbed refine_samples
  // times (the camera moved by a Gaussian of refine_sigma per axis, aimed at the same focus) and the
  // best of all is chosen. A view's gain changes smoothly with its pose away from occluding edges,
  // so the neighbourhood of the best random candidates holds better views more often than the
  // sampling box at large. 0 turns it off.
  int refine_best = 8, refine_samples = 16;
  double refine_sigma = 0.04;  // m
  // Candidates whose camera lies within this distance of a refused view's camera are skipped
  // (ViewpointSource::refuse): about a wrist's length, within which the arm stands much as it did.
  double refused_radius = 0.10;  // m
  uint64_t seed = 1;

  std::string validate() const;
};

class ViewpointSelector : public ViewpointSource {
 public:
  // Throws std::invalid_argument on bad parameters.
  ViewpointSelector(const retrieval_core::UR5eModel& model, const retrieval_core::CameraIntrinsics& intrinsics,
                    const SelectorParams& params = {});

  // Coverage mode: gain = unobserved cells of the whole cabinet a view reaches.
  Selection selectCoverage(const retrieval_core::WorldModel& map, const retrieval_core::JointVector& current) override;
  // Region mode: gain = unobserved cells of `region` a view reaches; foci = the centroids of its
  // connected pieces, each drawn in proportion to its size.
  Selection selectRegion(const retrieval_core::WorldModel& map, const retrieval_core::VoxelSet& region,
                         const retrieval_core::JointVector& current) override;

  // Remembered for the selector's lifetime (one retrieval's, in process).
  void refuse(const Viewpoint& view) override;
  // Replaces the refused cameras (cabinet frame): the nodelet serves many clients, each request
  // naming its own.
  void setRefused(std::vector<Eigen::Vector3d> cameras);
  const std::vector<Eigen::Vector3d>& refused() const { return refused_; }

  // Restarts the random stream at `seed`: the selections that follow are those of a selector
  // constructed with that seed.
  void reseed(uint64_t seed);

  const RayScorer& scorer() const { return scorer_; }
  const CandidateSampler& sampler() const { return sampler_; }
  const SelectorParams& params() const { return params_; }

 private:
  Selection select(const retrieval_core::WorldModel& map, const std::vector<Focus>& foci,
                   const retrieval_core::VoxelSet* region, const retrieval_core::JointVector& current, Selection result);
  // Scores views[from..] for `region` (the whole cabinet when null).
  void score(const retrieval_core::WorldModel& map, const retrieval_core::VoxelSet* region,
             std::vector<Viewpoint>* views, size_t from) const;
  // Appends the scored neighbours of the best scored candidates (SelectorParams::refine_*).
  void refine(const retrieval_core::WorldModel& map, const retrieval_core::VoxelSet* region,
              const retrieval_core::JointVector& current, std::vector<Viewpoint>* candidates);
  // Removes views[from..] whose camera lies within refused_radius of a refused camera.
  void dropRefused(std::vector<Viewpoint>* views, size_t from) const;

  SelectorParams params_;
  CandidateSampler sampler_;
  RayScorer scorer_;
  retrieval_core::Random rng_;
  std::vector<Eigen::Vector3d> refused_;  // cameras of refused views, cabinet frame
};

}  // namespace viewpoint_selection
