// A depth camera capture as the simulator produces it and fusion consumes it, ROS-free.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace retrieval_core {

struct LabelledCloud {
  // Points in the camera's optical frame (z forward, x right, y down), one per pixel that hit
  // something within range, row-major over the image; `labels[i]` is the object label of points[i]
  // (Scene::labelOf: index + 1; 0 = no object: floor, walls).
  std::vector<Eigen::Vector3f> points;
  std::vector<uint32_t> labels;
  // camera_depth_optical_frame in base_link at the moment of capture.
  Eigen::Isometry3d sensor_in_base = Eigen::Isometry3d::Identity();
};

}  // namespace retrieval_core
