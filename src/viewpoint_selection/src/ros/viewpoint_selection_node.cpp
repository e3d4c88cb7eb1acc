// Node shim around ViewpointSelectionServer.
#include <ros/ros.h>

#include <stdexcept>

#include "viewpoint_selection_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "viewpoint_selection");
  try {
    viewpoint_selection::ViewpointSelectionServer server(ros::NodeHandle(), ros::NodeHandle("~"));
    // Selection runs on two threads of its own; a second spinner thread keeps map and joint
    // callbacks flowing while a request is being served.
    ros::MultiThreadedSpinner spinner(2);
    spinner.spin();
  } catch (const std::invalid_argument& e) {
    ROS_FATAL("viewpoint_selection: refusing to start: %s", e.what());
    return 1;
  }
  return 0;
}
