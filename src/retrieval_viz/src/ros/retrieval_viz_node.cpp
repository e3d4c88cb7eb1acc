// Node `retrieval_viz`: the off-screen renderer (VizServer) on one spinner thread.
#include <ros/ros.h>

#include <memory>
#include <stdexcept>

#include "viz_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "retrieval_viz");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<retrieval_viz::VizServer> server;
  try {
    server = std::make_unique<retrieval_viz::VizServer>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("retrieval_viz: refusing to start: %s", e.what());
    return 1;
  }
  ros::spin();
  return 0;
}
