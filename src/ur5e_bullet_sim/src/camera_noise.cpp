#include "ur5e_bullet_sim/camera_noise.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ur5e_bullet_sim {

namespace {

bool fraction(double v) { return v >= 0.0 && v <= 1.0; }

// Every label that some pixel with a return carries, sorted.
std::vector<uint32_t> labelsInImage(const DepthImage& image) {
  std::vector<uint32_t> labels;
  for (size_t i = 0; i < image.depth.size(); ++i)
    if (image.depth[i] > 0.0f) labels.push_back(image.label[i]);
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  return labels;
}

}  // namespace

std::string validate(const CameraNoise& n) {
  if (!(n.depth_sigma >= 0.0 && n.depth_sigma <= 0.1))
    return "depth_sigma must be in [0, 0.1] m (got " + std::to_string(n.depth_sigma) + ")";
  if (!fraction(n.dropout)) return "dropout must be in [0, 1] (got " + std::to_string(n.dropout) + ")";
  if (!fraction(n.label_error)) return "label_error must be in [0, 1] (got " + std::to_string(n.label_error) + ")";
  return "";
}

void applyNoise(const CameraNoise& noise, const retrieval_core::CameraIntrinsics& k, retrieval_core::Random* random,
                DepthImage* image) {
  if (noise.label_error > 0.0) {
    const std::vector<uint32_t> labels = labelsInImage(*image);
    for (size_t i = 0; i < image->depth.size(); ++i) {
      if (image->depth[i] <= 0.0f || image->label[i] == 0 || labels.size() < 2) continue;
      if (random->uniform() >= noise.label_error) continue;
      // Another label of the image, uniformly: index among the labels with this pixel's own skipped.
      const auto own = std::lower_bound(labels.begin(), labels.end(), image->label[i]) - labels.begin();
      auto pick = random->uniformInt(0, static_cast<int>(labels.size()) - 2);
      if (pick >= own) ++pick;
      image->label[i] = labels[pick];
    }
  }
  if (noise.depth_sigma > 0.0) {
    for (float& z : image->depth) {
      if (z <= 0.0f) continue;
      const double noisy = z + random->normal(0.0, noise.depth_sigma);
      z = noisy >= k.min_range && noisy <= k.max_range ? static_cast<float>(noisy) : 0.0f;
    }
  }
  if (noise.dropout > 0.0) {
    for (float& z : image->depth)
      if (z > 0.0f && random->uniform() < noise.dropout) z = 0.0f;
  }
}

}  // namespace ur5e_bullet_sim
