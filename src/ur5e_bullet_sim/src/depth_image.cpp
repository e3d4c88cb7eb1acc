#include "ur5e_bullet_sim/depth_image.h"

namespace ur5e_bullet_sim {

retrieval_core::LabelledCloud toCloud(const DepthImage& image, const retrieval_core::CameraIntrinsics& k,
                                      const Eigen::Isometry3d& sensor_in_base) {
  retrieval_core::LabelledCloud cloud;
  cloud.sensor_in_base = sensor_in_base;
  for (int v = 0; v < image.height; ++v)
    for (int u = 0; u < image.width; ++u) {
      const size_t i = static_cast<size_t>(v) * image.width + u;
      const float z = image.depth[i];
      if (z <= 0.0f) continue;
      cloud.points.emplace_back(static_cast<float>((u - k.cx) / k.fx) * z, static_cast<float>((v - k.cy) / k.fy) * z,
                                z);
      cloud.labels.push_back(image.label[i]);
    }
  return cloud;
}

}  // namespace ur5e_bullet_sim
