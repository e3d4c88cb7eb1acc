// The fixed world the cloud and map targets (and the seed writer) share: the paper's small cabinet
// at the default placement with three objects, and a camera 0.3 m in front of its opening looking in.
#pragma once

#include <Eigen/Geometry>

#include "retrieval_core/scene.h"
#include "retrieval_core/scene_file.h"

namespace retrieval_fuzz {

inline const retrieval_core::Scene& fuzzScene() {
  static const retrieval_core::Scene scene = retrieval_core::parseScene(R"(
name: fuzz_world
cabinet: {depth: 0.5, width: 0.8, height: 0.4}
objects:
  - {name: can_0, class: soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.15, y: 0.10}
  - {name: box_1, class: sugar_box, shape: box, size: [0.09, 0.04, 0.17], x: 0.30, y: -0.12, yaw: 0.4}
  - {name: mug_2, class: mug, shape: cylinder, radius: 0.04, height: 0.08, x: 0.35, y: 0.15, target: true}
)",
                                                                        "fuzz_world");
  return scene;
}

// camera_depth_optical_frame (z forward, x right, y down) in the cabinet frame.
inline Eigen::Isometry3d cameraInCabinet() {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  pose.translation() = Eigen::Vector3d(-0.3, 0.0, 0.2);
  return pose;
}

}  // namespace retrieval_fuzz
