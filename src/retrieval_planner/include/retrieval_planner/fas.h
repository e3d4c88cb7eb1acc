// OR-MCTS feedback-based active sensing (paper §III-B.2): from the most promising node of a failed
// tree, cluster the unobserved cells by region growing and score each cluster by the feasible,
// reachable relocation area it would open for the objects still in V_target if it were free
// (footprint and place motion both re-checked on the map with the cluster observed free).
#pragma once

#include "retrieval_planner/search_problem.h"

namespace retrieval_planner {

struct FasOptions {
  size_t min_cluster_cells = 20;   // smaller clusters are dropped
  size_t max_slots_per_object = 60;  // place motions checked per (cluster, object)
  double object_height_margin = 0.02;  // only cells up to the tallest object (+ this) matter
};

struct UnobservedCluster {
  VoxelSet cells;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // cabinet frame
  double score = 0.0;            // m^2 of feasible, reachable relocation area it opens
  size_t opened_places = 0;      // lattice places it opens (summed over objects)
};

// Region growing (6-connected) over the map's unknown space (WorldModel::unknownSpaceMask: no
// cell inside a known object, no pocket too small to hide one) below the tallest object.
std::vector<VoxelSet> clusterUnobserved(const retrieval_core::WorldModel& map, double max_height, size_t min_cells);

// Clusters ranked best first for pi_rs, for the node state `state` of a failed search.
std::vector<UnobservedCluster> rankClusters(const retrieval_core::UR5eModel& robot, const SearchProblem& problem,
                                            const SearchState& state, const GraspGenerator& grasps,
                                            const FasOptions& options, const Budget& budget);

}  // namespace retrieval_planner
