#include "ros_arm_backend.h"

#include <ros/console.h>

namespace retrieval_planner {

JointVector RosArmBackend::joints() const {
  JointVector q = JointVector::Constant(std::numeric_limits<double>::quiet_NaN());
  link_.joints(&q);
  return q;
}

bool RosArmBackend::executePath(const JointPath& path, std::string* error) {
  trajectory_msgs::JointTrajectory sent;
  if (!link_.runPath(path, cancel_, &sent, error)) return false;
  executed_.push_back(sent);
  return true;
}

bool RosArmBackend::grasp(int label, std::string* error) {
  if (held_ != 0) {
    *error = "the gripper already holds label " + std::to_string(held_);
    return false;
  }
  if (!link_.simGrasp(label, error)) return false;
  std::string why;
  if (!link_.fusionPicked(label, &why)) {
    // Undo, so that the gripper and the map agree: the object is put down where it stands.
    geometry_msgs::Pose2D ignored;
    std::string undo;
    if (!link_.simRelease(&ignored, &undo)) ROS_ERROR("retrieval_server: releasing label %d again failed: %s", label, undo.c_str());
    *error = "map update refused (" + why + "); the object was released again";
    return false;
  }
  held_ = label;
  return true;
}

bool RosArmBackend::release(std::string* error) {
  if (held_ == 0) {
    *error = "the gripper holds nothing";
    return false;
  }
  geometry_msgs::Pose2D placed;
  if (!link_.simRelease(&placed, error)) return false;
  const int label = held_;
  held_ = 0;
  if (!link_.fusionPlaced(label, placed, error)) {
    *error = "released, but the map update failed: " + *error;
    return false;
  }
  return true;
}

}  // namespace retrieval_planner
