#include "retrieval_ros/pose_conversion.h"

#include <cmath>

namespace retrieval_ros {

geometry_msgs::Quaternion yawToQuaternion(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

double quaternionToYaw(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::Point toPointMsg(const Eigen::Vector3d& p) {
  geometry_msgs::Point m;
  m.x = p.x();
  m.y = p.y();
  m.z = p.z();
  return m;
}

Eigen::Vector3d fromPointMsg(const geometry_msgs::Point& p) { return {p.x, p.y, p.z}; }

geometry_msgs::Pose toPoseMsg(const Eigen::Isometry3d& pose) {
  geometry_msgs::Pose m;
  m.position = toPointMsg(pose.translation());
  const Eigen::Quaterniond q(pose.linear());
  m.orientation.x = q.x();
  m.orientation.y = q.y();
  m.orientation.z = q.z();
  m.orientation.w = q.w();
  return m;
}

bool fromPoseMsg(const geometry_msgs::Pose& msg, Eigen::Isometry3d* pose) {
  const Eigen::Vector3d p = fromPointMsg(msg.position);
  Eigen::Quaterniond q(msg.orientation.w, msg.orientation.x, msg.orientation.y, msg.orientation.z);
  if (!p.allFinite() || !q.coeffs().allFinite() || !(q.norm() > 1e-9)) return false;
  q.normalize();
  *pose = Eigen::Translation3d(p) * q;
  return true;
}

}  // namespace retrieval_ros
