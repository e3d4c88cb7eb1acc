#include "retrieval_ros/cabinet_conversion.h"

#include <cmath>
#include <cstdio>

#include "retrieval_ros/pose_conversion.h"

namespace retrieval_ros {

retrieval_msgs::Cabinet toCabinetMsg(const retrieval_core::Cabinet& c, const ros::Time& stamp,
                                     const std::string& frame) {
  retrieval_msgs::Cabinet msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.pose.position.x = c.x;
  msg.pose.position.y = c.y;
  msg.pose.position.z = c.z;
  msg.pose.orientation = yawToQuaternion(c.yaw);
  msg.depth = c.depth;
  msg.width = c.width;
  msg.height = c.height;
  msg.wall_thickness = c.wall_thickness;
  return msg;
}

retrieval_core::Cabinet fromCabinetMsg(const retrieval_msgs::Cabinet& msg) {
  retrieval_core::Cabinet c;
  c.x = msg.pose.position.x;
  c.y = msg.pose.position.y;
  c.z = msg.pose.position.z;
  c.yaw = quaternionToYaw(msg.pose.orientation);
  c.depth = msg.depth;
  c.width = msg.width;
  c.height = msg.height;
  c.wall_thickness = msg.wall_thickness;
  return c;
}

std::string checkCabinetMsg(const retrieval_msgs::Cabinet& msg) {
  const auto& p = msg.pose;
  if (!(std::isfinite(p.position.x) && std::isfinite(p.position.y) && std::isfinite(p.position.z) &&
        std::isfinite(p.orientation.x) && std::isfinite(p.orientation.y) && std::isfinite(p.orientation.z) &&
        std::isfinite(p.orientation.w)))
    return "the pose is not finite";
  if (!(msg.depth > 0 && msg.width > 0 && msg.height > 0 && msg.wall_thickness >= 0 && std::isfinite(msg.depth) &&
        std::isfinite(msg.width) && std::isfinite(msg.height) && std::isfinite(msg.wall_thickness))) {
    char why[160];
    std::snprintf(why, sizeof(why), "sizes must be > 0 (depth %.3f width %.3f height %.3f, wall thickness %.3f >= 0)",
                  msg.depth, msg.width, msg.height, msg.wall_thickness);
    return why;
  }
  return "";
}

std::string cabinetFrame(const retrieval_msgs::Cabinet& msg) {
  return msg.header.frame_id.empty() ? "cabinet" : msg.header.frame_id;
}

}  // namespace retrieval_ros
