// ur5e_bullet_sim_node (run as `sim`): the simulated UR5e, camera and cabinet. See sim_driver.h.
#include <ros/ros.h>

#include "sim_driver.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<ur5e_bullet_sim::SimDriver> driver;
  try {
    driver = std::make_unique<ur5e_bullet_sim::SimDriver>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("sim: " << e.what());
    return 1;
  }
  driver->start();
  // Joint states, trajectory control, and services each get a thread: a capture or a scene load
  // never stalls /joint_states.
  ros::AsyncSpinner spinner(3);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
