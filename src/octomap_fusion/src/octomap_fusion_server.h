// The ROS shell around the fusion core (octomap_server's OctomapServer is the model): one class,
// used by octomap_fusion_node and by the OctomapFusionNodelet. Reads parameters, converts
// messages, calls octomap_fusion::Fusion, publishes.
#pragma once

#include <message_filters/subscriber.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/message_filter.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>

#include "octomap_fusion/fusion.h"
#include "retrieval_msgs/Cabinet.h"
#include "retrieval_msgs/FusionStats.h"
#include "retrieval_msgs/LabelTable.h"
#include "retrieval_msgs/ObjectPicked.h"
#include "retrieval_msgs/ObjectPlaced.h"
#include "retrieval_msgs/RegionCoverage.h"
#include "retrieval_msgs/SetFusionTarget.h"

namespace octomap_fusion {

class OctomapFusionServer {
 public:
  // Throws std::invalid_argument (after a ROS_FATAL) when the parameters make no sense.
  OctomapFusionServer(ros::NodeHandle nh, ros::NodeHandle private_nh);

 private:
  void readParameters();
  void cloudCallback(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void cloudDropped(const sensor_msgs::PointCloud2::ConstPtr& msg, tf2_ros::FilterFailureReason reason);
  // Every cloud as it arrives, before tf2's filter decides on it: held clouds are tracked so that
  // what they wait for can be logged and reported (stats waiting_for).
  void cloudArrived(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void decided(const sensor_msgs::PointCloud2& msg);  // the filter passed or dropped it; mutex_ held
  // Logs (throttled) what fusion waits for: /cabinet, or the transform of a cloud held > 0.5 s.
  void waitTimer(const ros::WallTimerEvent& event);
  void cabinetCallback(const retrieval_msgs::Cabinet::ConstPtr& msg);
  void labelTableCallback(const retrieval_msgs::LabelTable::ConstPtr& msg);
  bool resetService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool coverageService(retrieval_msgs::RegionCoverage::Request& req, retrieval_msgs::RegionCoverage::Response& res);
  bool pickedService(retrieval_msgs::ObjectPicked::Request& req, retrieval_msgs::ObjectPicked::Response& res);
  bool placedService(retrieval_msgs::ObjectPlaced::Request& req, retrieval_msgs::ObjectPlaced::Response& res);
  bool targetService(retrieval_msgs::SetFusionTarget::Request& req, retrieval_msgs::SetFusionTarget::Response& res);
  void markerTimer(const ros::TimerEvent& event);

  // Counts a refused cloud under `counter`, keeps `why` as the last refusal and warns (throttled);
  // the map is not touched.
  void refuse(uint64_t& counter, const std::string& why, const ros::Time& stamp);
  void publishAll(const ros::Time& stamp);  // map, objects and stats
  void publishStats();

  ros::NodeHandle nh_, pnh_;
  std::mutex mutex_;  // callbacks, services and the timer may run on several threads in a nodelet

  FusionParams params_;
  std::map<std::string, retrieval_core::ShapeType> class_shapes_;
  std::string target_;
  std::string cabinet_frame_ = "cabinet";
  double max_cloud_age_ = 10.0, marker_rate_ = 1.0, warn_period_ = 5.0;
  int max_cloud_points_ = 2000000;  // bigger clouds are refused before conversion
  int tf_queue_size_ = 5, unobserved_stride_ = 4;

  std::unique_ptr<Fusion> fusion_;  // created when /cabinet arrives
  retrieval_msgs::Cabinet::ConstPtr cabinet_msg_;
  std::map<uint32_t, LabelInfo> label_table_;
  retrieval_msgs::FusionStats stats_;
  std::map<const uint64_t*, ros::WallTime> last_warn_;  // one warning throttle per refusal counter
  // Clouds the tf filter may hold, by (stamp, frame): arrivals minus verdicts (a verdict may be
  // handled before its arrival on another thread), and when the first of them arrived.
  struct Held {
    int count = 0;
    ros::WallTime since;
  };
  std::map<std::pair<ros::Time, std::string>, Held> held_;
  ros::WallTimer wait_timer_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  message_filters::Subscriber<sensor_msgs::PointCloud2> cloud_sub_;
  std::unique_ptr<tf2_ros::MessageFilter<sensor_msgs::PointCloud2>> tf_filter_;
  ros::Subscriber cabinet_sub_, label_sub_;
  ros::Publisher octomap_pub_, objects_pub_, markers_pub_, stats_pub_;
  ros::ServiceServer reset_srv_, coverage_srv_, picked_srv_, placed_srv_, target_srv_;
  ros::Timer marker_timer_;
};

}  // namespace octomap_fusion
