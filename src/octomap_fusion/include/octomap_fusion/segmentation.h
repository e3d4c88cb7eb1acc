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

struct ClusterParams {
  double floor_margin = 0.008;  // m; returns lower than this are floor, not objects
  double tolerance = 0.012;     // m; neighbour distance within one cluster
  int min_points = 30;
  int max_points = 200000;
};

// What a return's label must agree with to count: a segmentation network's stray labels (pixels of
// another object, or of the floor, given this label) lie among that other surface's returns, whose
// label most of their neighbours carry; an object's own returns lie among their own. So each return
// takes the label most common among the returns in the 3 x 3 x 3 cells of `cell` round its own
// (ties keep its label); returns voted to label 0 (walls, floor) leave the objects.
struct LabelVoteParams {
  double cell = 0.01;  // m; 0 = no vote (every return keeps its label)
};

// Obstacle returns by their voted label, label 0 (walls, floor) left out. Ordered by label; within a
// label, in cloud order.
std::map<uint32_t, Points> segmentByLabel(const FilteredCloud& cloud, const LabelVoteParams& vote = {});

// Obstacle returns above the floor, clustered; clusters ordered by size, then by first point.
std::vector<Points> clusterEuclidean(const FilteredCloud& cloud, const ClusterParams& params);

}  // namespace octomap_fusion
