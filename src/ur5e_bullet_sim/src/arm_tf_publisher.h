// The driver's own tf of the arm (its robot_state_publisher): every moving joint's transform at each
// joint state the driver publishes, the cloud's stamp among them, so tf at a capture's stamp is the
// pose it was taken from; the URDF's fixed joints once on /tf_static.
//
// ~publish_tf: true, false, or "auto" (default): publish unless another node publishes the arm's
// moving links on /tf. In auto mode the driver first listens for kYieldTime, then publishes while no
// other publisher of those links has been heard for kYieldTime, and stops (and says so) when one
// appears: a robot_state_publisher started beside the driver takes over instead of doubling the tf.
#pragma once

#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "ur5e_bullet_sim/robot_tf_tree.h"

namespace ur5e_bullet_sim {

class ArmTfPublisher {
 public:
  enum class Mode { kOn, kOff, kAuto };
  static constexpr double kYieldTime = 1.0;  // s

  // Reads ~publish_tf; throws std::runtime_error on a value other than true/false/"auto", or when
  // tf is to be published and `urdf_xml` is no URDF whose moving joints are all among `driven`
  // (the joints the driver reports). `static_tf` is the driver's one static broadcaster (a second
  // one in the node would replace its latched message).
  ArmTfPublisher(ros::NodeHandle nh, ros::NodeHandle pnh, const std::string& urdf_xml,
                 const std::vector<std::string>& driven, tf2_ros::StaticTransformBroadcaster& static_tf);

  // The arm's transforms at `stamp`, when publishing (see the mode).
  void publish(const std::vector<std::string>& names, const std::vector<double>& positions, const ros::Time& stamp);

  // In auto mode, blocks until the first kYieldTime after start is over, so that the tf of a
  // capture taken at start-up is published (by the driver or the other publisher), not skipped.
  void awaitStartup() const;

  Mode mode() const { return mode_; }

 private:
  void onTf(const ros::MessageEvent<tf2_msgs::TFMessage const>& event);
  bool active();  // under mutex_

  Mode mode_ = Mode::kAuto;
  std::unique_ptr<RobotTfTree> tree_;
  tf2_ros::StaticTransformBroadcaster& static_tf_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Subscriber tf_sub_;

  std::mutex mutex_;
  ros::WallTime started_;
  ros::WallTime last_foreign_;  // when another node last published one of the arm's moving links
  std::string foreign_;         // that node
  bool publishing_ = false;
  bool fixed_sent_ = false;
};

}  // namespace ur5e_bullet_sim
