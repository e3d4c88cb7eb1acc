#include "ros_perception.h"

#include <ros/ros.h>

namespace retrieval_planner {

bool RosPerception::capture(std::string* error) {
  ros::WallDuration(options_.settle_time).sleep();
  return link_.captureAndFuse(error) && refresh(error);
}

template <class Call>
bool RosPerception::republished(const std::string& what, Call call, std::string* error) {
  const uint64_t generation = link_.mapGeneration();
  if (!call()) return false;
  if (!link_.waitForMapAfter(generation, link_.params().fusion_timeout)) {
    *error = "octomap_fusion published no map after " + what;
    return false;
  }
  return refresh(error);
}

bool RosPerception::reset(std::string* error) {
  return republished("~reset", [&] { return link_.fusionReset(error); }, error);
}

bool RosPerception::setTarget(const std::string& name_or_class, std::string* error) {
  // Fusion flags the target on /detected_objects.
  return republished("~set_target", [&] { return link_.fusionSetTarget(name_or_class, error); }, error);
}

bool RosPerception::objectPicked(int label, std::string* error) {
  return republished("~object_picked", [&] { return link_.fusionPicked(label, error); }, error);
}

bool RosPerception::objectPlaced(int label, const retrieval_core::Pose2D& pose, std::string* error) {
  geometry_msgs::Pose2D m;
  m.x = pose.x;
  m.y = pose.y;
  m.theta = pose.yaw;
  return republished("~object_placed", [&] { return link_.fusionPlaced(label, m, error); }, error);
}

}  // namespace retrieval_planner
