// ROS shell of the viewpoint selector: map, joint states and cabinet in, ~select_viewpoint out, one
// class for the nodelet and the node (octomap_server's pattern).
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include "retrieval_core/ur5e_model.h"
#include "retrieval_core/world_model.h"
#include "retrieval_msgs/Cabinet.h"
#include "retrieval_msgs/Octomap.h"
#include "retrieval_msgs/SelectViewpoint.h"
#include "viewpoint_selection/viewpoint_selector.h"

namespace viewpoint_selection {

class ViewpointSelectionServer {
 public:
  // Reads and validates the parameters (throws std::invalid_argument naming the bad one), then
  // subscribes and advertises; never blocks.
  ViewpointSelectionServer(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void cabinetCallback(const retrieval_msgs::Cabinet::ConstPtr& msg);
  void octomapCallback(const retrieval_msgs::Octomap::ConstPtr& msg);
  void jointStateCallback(const sensor_msgs::JointState::ConstPtr& msg);
  bool selectService(retrieval_msgs::SelectViewpoint::Request& req, retrieval_msgs::SelectViewpoint::Response& res);

  // Converts the latest octomap into the grid when it (or the cabinet) changed; false with a reason.
  bool refreshMap(std::string* error);
  bool buildRegion(const retrieval_msgs::SelectViewpoint::Request& req, retrieval_core::VoxelSet* region,
                   std::string* error) const;
  void publishMarkers(const Selection& selection, const std::string& mode);

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber cabinet_sub_, octomap_sub_, joint_sub_;
  ros::Publisher marker_pub_;
  ros::ServiceServer select_srv_;

  std::mutex mutex_;  // callbacks and requests may run on different threads (MT nodelet handle)
  retrieval_core::UR5eModel model_;
  std::unique_ptr<ViewpointSelector> selector_;
  double resolution_ = 0.01;
  std::string world_frame_ = "world";
  bool have_cabinet_ = false;
  retrieval_core::Cabinet cabinet_;
  std::string cabinet_frame_;
  retrieval_msgs::Octomap::ConstPtr octomap_;
  bool map_dirty_ = false;
  std::unique_ptr<retrieval_core::WorldModel> map_;
  bool have_joints_ = false;
  retrieval_core::JointVector joints_;
};

}  // namespace viewpoint_selection
