// Object segments of one scan (cabinet frame), from the label field that stands in for a
// segmentation network, or, for clouds without labels, by Euclidean clustering above the floor
// (PCL in segmentation.cpp only).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <vector>

#include "octomap_fusion/cloud_filter.h"

namespace octomap_fusion {

using Points = std::vector<Eigen::Vector3f>;

// Obstacle returns by label, label 0 (walls, floor) left out. Ordered by label.
std::map<uint32_t, Points> segmentByLabel(const FilteredCloud& cloud);

struct ClusterParams {
  double floor_margin = 0.008;  // m; returns lower than this are floor, not objects
  double tolerance = 0.012;     // m; neighbour distance within one cluster
  int min_points = 30;
  int max_points = 200000;
};

// Obstacle returns above the floor, clustered; clusters ordered by size, then by first point.
std::vector<Points> clusterEuclidean(const FilteredCloud& cloud, const ClusterParams& params);

}  // namespace octomap_fusion
