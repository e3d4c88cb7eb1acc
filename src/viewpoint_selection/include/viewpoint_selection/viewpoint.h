// A candidate camera pose for the wrist camera, as the selector returns it. ROS-free.
#pragma once

#include <Eigen/Geometry>

#include "retrieval_core/types.h"

namespace viewpoint_selection {

struct Viewpoint {
  // camera_depth_optical_frame (z forward, x right, y down) in the cabinet frame and in base_link.
  Eigen::Isometry3d camera_in_cabinet = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d camera_in_base = Eigen::Isometry3d::Identity();
  retrieval_core::JointVector joints = retrieval_core::JointVector::Zero();  // collision-free IK solution
  Eigen::Vector3d focus = Eigen::Vector3d::Zero();  // the point it was aimed at (cabinet frame)
  double gain = 0.0;                                // predicted newly observed cells of the region of interest
};

}  // namespace viewpoint_selection
