// Frontiers of the three-state map and region growing over cell sets. ROS-free.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "retrieval_core/world_model.h"

namespace viewpoint_selection {

struct CellCluster {
  retrieval_core::VoxelSet cells;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // mean of the cell centres, cabinet frame
};

// Free cells with at least one 6-neighbour that is unobserved (inside the grid: cells beyond the
// grid are walls or the open front, never unknown).
retrieval_core::VoxelSet frontierCells(const retrieval_core::WorldModel& map);

// Region growing: connected components of `cells` under 26-connectivity, largest first (ties by
// smallest first cell, so the order is deterministic); components smaller than `min_size` dropped.
std::vector<CellCluster> clusterCells(const retrieval_core::CabinetGrid& grid, const retrieval_core::VoxelSet& cells,
                                      size_t min_size = 1);

// Frontier clusters of the map: clusterCells(frontierCells(map)).
std::vector<CellCluster> frontierClusters(const retrieval_core::WorldModel& map, size_t min_size = 1);

Eigen::Vector3d centroid(const retrieval_core::CabinetGrid& grid, const retrieval_core::VoxelSet& cells);

}  // namespace viewpoint_selection
