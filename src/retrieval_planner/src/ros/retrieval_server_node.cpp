// Node `retrieval_server`: the /retrieve_object action server (RetrievalServer).
#include <ompl/util/RandomNumbers.h>
#include <ros/ros.h>

#include <stdexcept>

#include "retrieval_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "retrieval_server");
  ros::NodeHandle nh, pnh("~");
  // OMPL's RRTConnect (f_orp, transits, routes to views) draws from OMPL's process-global RNG; a
  // fixed seed, set before any planner exists, makes a node's sequence of runs repeatable as far
  // as wall-clock budgets allow.
  int ompl_seed = 1;
  pnh.param("ompl_seed", ompl_seed, ompl_seed);
  if (ompl_seed > 0) ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(ompl_seed));
  std::unique_ptr<retrieval_planner::RetrievalServer> server;
  try {
    server = std::make_unique<retrieval_planner::RetrievalServer>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("retrieval_server: %s", e.what());
    return 1;
  }
  // The goal callback blocks for a whole retrieval; the other threads keep maps, joint states,
  // action feedback and preemption flowing meanwhile.
  ros::AsyncSpinner spinner(3);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
