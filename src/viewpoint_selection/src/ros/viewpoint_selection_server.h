// ROS shell of the viewpoint selector: map, joint states and cabinet in, ~select_viewpoint out, one
// class for the nodelet and the node (octomap_server's pattern).
#pragma once

#include <condition_variable>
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
  // Logs (every few seconds) which inputs have not arrived yet, until all have.
  void waitTimer(const ros::WallTimerEvent&);
  // Waits (lock held on mutex_) until the map stamped `stamp` is the latest; false with why.
  bool waitForMap(std::unique_lock<std::mutex>& lock, const ros::Time& stamp, std::string* error);

  // Converts the latest octomap into the grid when it (or the cabinet) changed; false with a reason.
  bool refreshMap(std::string* error);
  std::unique_ptr<retrieval_core::WorldModel> convertMap(const retrieval_msgs::Octomap& msg,
                                                         const retrieval_core::Cabinet& cabinet,
                                                         const std::string& cabinet_frame, std::string* error) const;
  bool buildRegion(const retrieval_msgs::SelectViewpoint::Request& req, retrieval_core::VoxelSet* region,
                   std::string* error) const;
  void publishMarkers(const Selection& selection, const std::string& mode);

  ros::NodeHandle nh_, pnh_;
  ros::Subscriber cabinet_sub_, octomap_sub_, joint_sub_;
  ros::Publisher marker_pub_;
  ros::ServiceServer select_srv_;
  ros::WallTimer wait_timer_;

  std::mutex mutex_;  // callbacks and requests may run on different threads (MT nodelet handle)
  std::condition_variable map_cv_;  // a new /octomap_binary arrived
  retrieval_core::UR5eModel model_;
  std::unique_ptr<ViewpointSelector> selector_;
  double resolution_ = 0.01;
  double map_wait_ = 5.0;  // s a request naming a map waits for it
  std::string world_frame_ = "world";
  bool have_cabinet_ = false;
  retrieval_core::Cabinet cabinet_;
  std::string cabinet_frame_;
  retrieval_msgs::Octomap::ConstPtr octomap_;
  bool map_dirty_ = false;   // map_ is not made from octomap_ and the cabinet
  bool converting_ = false;  // octomapCallback converts octomap_ now
  uint64_t cabinets_ = 0;    // cabinets received (one changing mid-conversion makes the result stale)
  std::unique_ptr<retrieval_core::WorldModel> map_;
  bool have_joints_ = false;
  retrieval_core::JointVector joints_;
};

}  // namespace viewpoint_selection
