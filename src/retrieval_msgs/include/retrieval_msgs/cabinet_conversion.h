// retrieval_msgs/Cabinet <-> retrieval_core::Cabinet, in one place for every node that publishes or
// reads the workspace box. Header-only: the cabinet stands level, so only yaw is carried.
#pragma once

#include <cmath>

#include <ros/time.h>

#include "retrieval_core/scene.h"
#include "retrieval_msgs/Cabinet.h"

namespace retrieval_msgs {

inline Cabinet toCabinetMsg(const retrieval_core::Cabinet& c, const ros::Time& stamp, const std::string& frame = "cabinet") {
  Cabinet msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = frame;
  msg.pose.position.x = c.x;
  msg.pose.position.y = c.y;
  msg.pose.position.z = c.z;
  msg.pose.orientation.z = std::sin(0.5 * c.yaw);
  msg.pose.orientation.w = std::cos(0.5 * c.yaw);
  msg.depth = c.depth;
  msg.width = c.width;
  msg.height = c.height;
  msg.wall_thickness = c.wall_thickness;
  return msg;
}

// The yaw of the message's orientation (any roll/pitch in it is ignored).
inline retrieval_core::Cabinet fromCabinetMsg(const Cabinet& msg) {
  retrieval_core::Cabinet c;
  c.x = msg.pose.position.x;
  c.y = msg.pose.position.y;
  c.z = msg.pose.position.z;
  const auto& q = msg.pose.orientation;
  c.yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  c.depth = msg.depth;
  c.width = msg.width;
  c.height = msg.height;
  c.wall_thickness = msg.wall_thickness;
  return c;
}

}  // namespace retrieval_msgs
