// Node shim around OctomapFusionServer (the nodelet is the other one).
#include <ros/ros.h>

#include <stdexcept>

#include "octomap_fusion_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "octomap_fusion");
  try {
    octomap_fusion::OctomapFusionServer server(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::invalid_argument&) {
    return 1;  // the reason was logged
  }
  return 0;
}
