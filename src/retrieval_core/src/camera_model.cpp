#include "retrieval_core/camera_model.h"

#include <cmath>

namespace retrieval_core {

CameraIntrinsics CameraIntrinsics::wristCamera(double resolution_scale) {
  CameraIntrinsics k;
  k.width = static_cast<int>(std::lround(1280 * resolution_scale));
  k.height = static_cast<int>(std::lround(720 * resolution_scale));
  k.fx = k.fy = 910.0 * resolution_scale;
  k.cx = 0.5 * (k.width - 1);
  k.cy = 0.5 * (k.height - 1);
  return k;
}

}  // namespace retrieval_core
