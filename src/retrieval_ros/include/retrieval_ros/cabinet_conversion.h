// retrieval_msgs/Cabinet <-> retrieval_core::Cabinet, and the one check every reader of /cabinet
// makes. The cabinet stands level: only its yaw is carried.
#pragma once

#include <ros/time.h>

#include <string>

#include "retrieval_core/scene.h"
#include "retrieval_msgs/Cabinet.h"

namespace retrieval_ros {

retrieval_msgs::Cabinet toCabinetMsg(const retrieval_core::Cabinet& cabinet, const ros::Time& stamp,
                                     const std::string& frame = "cabinet");
// The yaw of the message's orientation (any roll/pitch in it is ignored).
retrieval_core::Cabinet fromCabinetMsg(const retrieval_msgs::Cabinet& msg);
// "" when the box is usable (finite pose, depth, width and height > 0, wall thickness >= 0), else why not.
std::string checkCabinetMsg(const retrieval_msgs::Cabinet& msg);
// The cabinet frame the message names ("cabinet" when it names none).
std::string cabinetFrame(const retrieval_msgs::Cabinet& msg);

}  // namespace retrieval_ros
