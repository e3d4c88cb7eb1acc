// Perception noise for the simulated depth + label camera: what a real depth sensor and a
// segmentation network add to the exact image. Applied to a rendered image from a seeded source,
// so a seed and a sequence of captures give the same noisy images on every machine.
#pragma once

#include <string>

#include "retrieval_core/camera_model.h"
#include "retrieval_core/random.h"
#include "ur5e_bullet_sim/depth_image.h"

namespace ur5e_bullet_sim {

struct CameraNoise {
  double depth_sigma = 0.0;  // m; Gaussian noise added to each return's depth (z), along its pixel ray
  double dropout = 0.0;      // fraction of returns lost (depth 0: no point)
  // Fraction of each object's pixels given another label: one of the other labels in the same image
  // (another object's or 0, the walls and floor), as a segmentation network confuses neighbours.
  double label_error = 0.0;
  uint64_t seed = 0;

  bool any() const { return depth_sigma > 0.0 || dropout > 0.0 || label_error > 0.0; }
};

// Empty when the values make sense (sigma in [0, 0.1] m, fractions in [0, 1]), else what is wrong.
std::string validate(const CameraNoise& noise);

// Labels first, then depth noise (a return pushed outside [min_range, max_range] is lost), then
// dropout; pixels in row-major order, one draw sequence from `random`.
void applyNoise(const CameraNoise& noise, const retrieval_core::CameraIntrinsics& k, retrieval_core::Random* random,
                DepthImage* image);

}  // namespace ur5e_bullet_sim
