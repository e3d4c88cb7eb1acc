// Cloud preparation before insertion (PCL in cloud_filter.cpp only): drop non-finite points and
// points nearer than the minimum range, shorten rays beyond the maximum range (free space only, as
// octomap does), move everything into the cabinet frame, crop to the cabinet box plus a margin,
// optionally downsample with a voxel grid (majority label per voxel).
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "retrieval_core/labelled_cloud.h"
#include "retrieval_core/scene.h"

namespace octomap_fusion {

struct FilterParams {
  double min_range = 0.05;     // m; nearer returns are dropped
  double max_range = -1.0;     // m; <= 0: unlimited. Longer rays only clear space (octomap semantics)
  double crop_margin = 0.05;   // m around the cabinet's inner box; rays that never reach the box are dropped
  double voxel_leaf = 0.0;     // m; 0 = no downsampling
  // Returns within this distance of (or beyond) the inner walls, floor and top are the cabinet's own
  // surfaces: their rays clear space but they mark no cell occupied (the walls are not cells).
  double surface_tolerance = 0.004;
};

// A ray set in the cabinet frame: rays from `origin` to each end; `hit[i]` says whether end i is an
// obstacle return inside the cabinet (else the ray only clears space).
struct FilteredCloud {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> ends;
  std::vector<uint32_t> labels;  // parallel to ends
  std::vector<uint8_t> hit;      // parallel to ends
  bool has_labels = false;
};

struct FilterStats {
  size_t input = 0, non_finite = 0, too_near = 0, beyond_max_range = 0, cropped = 0, surface = 0,
         downsampled_away = 0, kept = 0;
};

// `cloud.points` are in the sensor frame; `sensor_in_cabinet` maps them into the cabinet frame.
// When `cloud.labels` is empty the cloud has no labels (all treated as 0, has_labels false).
FilteredCloud filterCloud(const retrieval_core::LabelledCloud& cloud, const Eigen::Isometry3d& sensor_in_cabinet,
                          const retrieval_core::Cabinet& cabinet, const FilterParams& params,
                          FilterStats* stats = nullptr);

// True when the segment a->b (cabinet frame) meets the axis-aligned box [lo, hi].
bool segmentMeetsBox(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& lo,
                     const Eigen::Vector3f& hi);

}  // namespace octomap_fusion
