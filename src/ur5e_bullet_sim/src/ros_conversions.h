// Message conversions of the driver (ROS side only).
#pragma once

#include <retrieval_msgs/LabelTable.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/PointCloud2.h>

#include "retrieval_core/camera_model.h"
#include "retrieval_core/labelled_cloud.h"
#include "retrieval_core/scene.h"

namespace ur5e_bullet_sim {

// Unorganised cloud (height 1) with fields x, y, z (float32) and label (uint32).
sensor_msgs::PointCloud2 toPointCloud2(const retrieval_core::LabelledCloud& cloud, const std_msgs::Header& header);
sensor_msgs::CameraInfo toCameraInfo(const retrieval_core::CameraIntrinsics& k, const std_msgs::Header& header);
// label -> name, class for every object; never poses or shapes.
retrieval_msgs::LabelTable toLabelTable(const retrieval_core::Scene& scene, const std_msgs::Header& header);

}  // namespace ur5e_bullet_sim
