// Detected objects between the world model (retrieval_core::ObjectEstimate, cabinet frame) and
// retrieval_msgs/DetectedObjectArray (fusion's /detected_objects).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "retrieval_core/world_model.h"
#include "retrieval_msgs/DetectedObjectArray.h"

namespace retrieval_ros {

// Each object's pose is its bottom-face centre in `header.frame_id` (the map's frame). `glimpses`
// (WorldModel::glimpses) go to the array's `glimpses`.
retrieval_msgs::DetectedObjectArray toDetectedObjectArray(const std::vector<retrieval_core::ObjectEstimate>& objects,
                                                          const std_msgs::Header& header,
                                                          const std::vector<retrieval_core::ObjectEstimate>& glimpses = {});

// The objects (and, given `glimpses`, the glimpses) in the cabinet frame, the message's frame being
// `msg_in_cabinet` there (identity when the array is in the cabinet frame); false with `error` on an
// unknown shape.
bool fromDetectedObjectArray(const retrieval_msgs::DetectedObjectArray& msg, const Eigen::Isometry3d& msg_in_cabinet,
                             std::vector<retrieval_core::ObjectEstimate>* objects, std::string* error,
                             std::vector<retrieval_core::ObjectEstimate>* glimpses = nullptr);

}  // namespace retrieval_ros
