// Poses between the cores' types and geometry_msgs: yaw <-> quaternion for things standing level
// (the cabinet, objects), points and full poses for markers and camera poses.
#pragma once

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>

#include <Eigen/Geometry>

namespace retrieval_ros {

geometry_msgs::Quaternion yawToQuaternion(double yaw);
// The rotation's yaw (ZYX convention); any roll or pitch in it is ignored.
double quaternionToYaw(const geometry_msgs::Quaternion& q);

geometry_msgs::Point toPointMsg(const Eigen::Vector3d& p);
Eigen::Vector3d fromPointMsg(const geometry_msgs::Point& p);
geometry_msgs::Pose toPoseMsg(const Eigen::Isometry3d& pose);
// False when the position or the quaternion is not finite or the quaternion is zero; a quaternion
// of another length is normalised (as RViz does).
bool fromPoseMsg(const geometry_msgs::Pose& msg, Eigen::Isometry3d* pose);

}  // namespace retrieval_ros
