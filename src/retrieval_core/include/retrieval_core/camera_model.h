// The wrist depth camera's pin-hole model. The native sensor is 1280x720 with fx = fy = 910 px;
// a resolution scale shrinks both (0.25 gives 320x180, fx = 227.5), as the simulator renders.
#pragma once

#include <Eigen/Core>

namespace retrieval_core {

struct CameraIntrinsics {
  int width = 320;
  int height = 180;
  double fx = 227.5, fy = 227.5;
  double cx = 159.5, cy = 89.5;
  double min_range = 0.05;  // metres; nearer returns are dropped
  double max_range = 2.0;   // metres; farther returns are dropped

  static CameraIntrinsics wristCamera(double resolution_scale = 0.25);
  // Unit-free ray through pixel (u, v) in the optical frame (z forward, x right, y down), z = 1.
  Eigen::Vector3d ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
};

}  // namespace retrieval_core
