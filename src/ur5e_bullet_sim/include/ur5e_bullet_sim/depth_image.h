// A rendered depth + label image and its conversion to the labelled cloud the rest of the system uses.
#pragma once

#include <cstdint>
#include <vector>

#include "retrieval_core/camera_model.h"
#include "retrieval_core/labelled_cloud.h"

namespace ur5e_bullet_sim {

struct DepthImage {
  int width = 0, height = 0;
  // Row-major. depth = z in the optical frame (metres), 0 where nothing was hit within
  // [min_range, max_range] of the intrinsics (both measured along the optical axis, as depth cameras do).
  std::vector<float> depth;
  std::vector<uint32_t> label;
};

// One point per pixel with depth > 0, row-major, in the optical frame.
retrieval_core::LabelledCloud toCloud(const DepthImage& image, const retrieval_core::CameraIntrinsics& k,
                                      const Eigen::Isometry3d& sensor_in_base);

}  // namespace ur5e_bullet_sim
