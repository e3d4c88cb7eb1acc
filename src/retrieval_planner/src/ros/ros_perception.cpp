#include "ros_perception.h"

#include <ros/ros.h>

namespace retrieval_planner {

bool RosPerception::capture(std::string* error) {
  ros::WallDuration(options_.settle_time).sleep();
  return link_.captureAndFuse(error) && refresh(error);
}

bool RosPerception::reset(std::string* error) {
  const uint64_t generation = link_.mapGeneration();
  if (!link_.fusionReset(error)) return false;
  if (!link_.waitForMapAfter(generation, link_.params().fusion_timeout)) {
    *error = "octomap_fusion published no map after ~reset";
    return false;
  }
  return refresh(error);
}

bool RosPerception::setTarget(const std::string& name_or_class, std::string* error) {
  // Fusion flags the target on /detected_objects; wait for the map it republishes.
  const uint64_t generation = link_.mapGeneration();
  if (!link_.fusionSetTarget(name_or_class, error)) return false;
  if (!link_.waitForMapAfter(generation, link_.params().fusion_timeout)) {
    *error = "octomap_fusion published no map after ~set_target";
    return false;
  }
  return refresh(error);
}

bool RosPerception::objectPlaced(int label, const retrieval_core::Pose2D& pose, std::string* error) {
  geometry_msgs::Pose2D m;
  m.x = pose.x;
  m.y = pose.y;
  m.theta = pose.yaw;
  return link_.fusionPlaced(label, m, error);
}

}  // namespace retrieval_planner
