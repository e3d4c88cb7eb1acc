// RViz markers of the world model (cabinet frame): occupied cells, unobserved space inside the
// cabinet (in blocks of `unobserved_stride` cells, drawn where most of a block is unobserved),
// object primitives and their labels. Part of the ROS shell.
#pragma once

#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "retrieval_core/world_model.h"

namespace octomap_fusion {

visualization_msgs::MarkerArray buildMarkers(const retrieval_core::WorldModel& map, const std::string& frame,
                                             const ros::Time& stamp, int unobserved_stride);

}  // namespace octomap_fusion
