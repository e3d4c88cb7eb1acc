#include "ros_arm.h"

#include <limits>

namespace retrieval_planner {

JointVector RosArm::joints() const {
  JointVector q = JointVector::Constant(std::numeric_limits<double>::quiet_NaN());
  link_.joints(&q);
  return q;
}

bool RosArm::executePath(const JointPath& path, std::string* error) {
  trajectory_msgs::JointTrajectory sent;
  if (!link_.runPath(path, cancel_, &sent, error)) return false;
  executed_.push_back(sent);
  return true;
}

bool RosArm::grasp(int label, std::string* error) { return link_.simGrasp(label, error); }

bool RosArm::release(retrieval_core::Pose2D* placed, std::string* error) {
  geometry_msgs::Pose2D pose;
  if (!link_.simRelease(&pose, error)) return false;
  if (placed != nullptr) *placed = {pose.x, pose.y, pose.theta};
  return true;
}

}  // namespace retrieval_planner
