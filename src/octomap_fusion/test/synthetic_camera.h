// A small exact ray caster for tests and the benchmark (used when the simulator is not built): the
// cabinet's walls as boxes, upright cylinders and yawed boxes, rendered through the wrist camera's
// pin-hole model into a LabelledCloud (optical frame, label = object index + 1, walls 0).
#pragma once

#include <Eigen/Geometry>

#include "retrieval_core/camera_model.h"
#include "retrieval_core/labelled_cloud.h"
#include "retrieval_core/scene.h"

namespace octomap_fusion_test {

// Optical frame (z forward, x right, y down) at `eye` looking at `target`, both in the cabinet frame.
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);

// Renders `scene` seen from `sensor_in_cabinet`; sensor_in_base is set from the cabinet pose.
retrieval_core::LabelledCloud render(const retrieval_core::Scene& scene, const Eigen::Isometry3d& sensor_in_cabinet,
                                     const retrieval_core::CameraIntrinsics& camera = {}, bool walls = true);

// Distance along a unit ray to the first surface (cabinet frame), or +inf; label of what was hit.
double castRay(const retrieval_core::Scene& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
               uint32_t* label, bool walls = true);

// A cabinet with a few objects, for tests and the benchmark (large: 0.9 x 1.2 x 0.55).
retrieval_core::Scene benchScene(bool large);

}  // namespace octomap_fusion_test
