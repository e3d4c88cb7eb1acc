// The retrieval server's connection to the running robot system: the driver (`sim`: joint states,
// trajectory action, capture / grasp / release services, /cabinet, /label_table) and map fusion
// (/octomap_binary + /detected_objects, ~stats, ~set_target, ~reset, ~object_picked,
// ~object_placed). Thread-safe: subscription callbacks run on the node's AsyncSpinner threads while
// the action callback waits here. Never calls the driver's ~ground_truth.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <geometry_msgs/Pose2D.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "retrieval_core/types.h"
#include "retrieval_core/world_model.h"
#include "retrieval_msgs/Cabinet.h"
#include "retrieval_msgs/DetectedObjectArray.h"
#include "retrieval_msgs/FollowJointTrajectoryAction.h"
#include "retrieval_msgs/FusionStats.h"
#include "retrieval_msgs/LabelTable.h"
#include "retrieval_msgs/Octomap.h"
#include "retrieval_planner/cancel.h"

namespace retrieval_planner {

using retrieval_core::JointPath;
using retrieval_core::JointVector;

struct SystemLinkParams {
  std::string sim_ns = "/sim";                  // driver services: <sim_ns>/capture, grasp, release
  std::string fusion_ns = "/octomap_fusion";    // fusion services and ~stats
  std::string arm_action = "/arm/follow_joint_trajectory";
  std::string viewpoint_service = "/viewpoint_selection/select_viewpoint";  // the viewpoint nodelet
  double resolution = 0.01;                     // m, grid the /octomap_binary tree is sampled into
  double fusion_timeout = 10.0;                 // s to wait for fusion's verdict on a capture
  int capture_attempts = 3;                     // captures tried until fusion inserts one
  double trajectory_margin = 30.0;              // s on top of a trajectory's duration before giving up
  double speed_scale = 0.5;                     // of the velocity limits, for every trajectory sent
};

class SystemLink {
 public:
  SystemLink(ros::NodeHandle nh, const SystemLinkParams& params);

  // Waits (wall clock) for the latched topics, a joint state, a map, the action server and the
  // services, logging (throttled) what is still missing; on timeout `error` names each missing
  // part, its node and how to start it.
  bool waitForSystem(double timeout, std::string* error);
  // What waitForSystem still waits for, by node ("" when the system is complete).
  std::string missing() const;

  // Asks the driver which scene is loaded now (~cabinet: its load's stamp) and waits until every
  // part of the system this node reads has it: /cabinet and /label_table here, and fusion's map
  // (its ~stats name that cabinet, and a map pair published since). A goal sent right after
  // ~load_scene or ~generate_scene thus never runs on the previous scene's map. `scene` (optional)
  // receives the stamp.
  bool waitForCurrentScene(double timeout, std::string* error, ros::Time* scene = nullptr);

  bool joints(JointVector* q) const;
  bool cabinet(retrieval_core::Cabinet* cabinet, std::string* frame) const;
  retrieval_msgs::LabelTable::ConstPtr labelTable() const;
  retrieval_msgs::DetectedObjectArray::ConstPtr objects() const;

  // The latest map fusion published (tree and objects of one update) as a WorldModel with its
  // objects; false with a reason when there is none or it cannot be read.
  bool latestMap(retrieval_core::WorldModel* map, std::string* error) const;
  // The /octomap_binary stamp of the map latestMap last returned: the map the server decides on
  // (the viewpoint nodelet is asked to select on it).
  ros::Time lastMapStamp() const;
  // Blocks until fusion has published a map pair newer than the one current at `after` (a value
  // of mapGeneration()), or timeout.
  uint64_t mapGeneration() const;
  bool waitForMapAfter(uint64_t after, double timeout);

  // Capture with the wrist camera and wait until fusion inserted that cloud and published the map
  // made from it; up to capture_attempts when fusion refuses a cloud (its reason in `error`).
  bool captureAndFuse(std::string* error);

  // Time-parameterises `path` (first waypoint = where the arm is) and runs it through the driver's
  // action; false with the driver's error_string when refused or aborted. Cancels the goal when
  // `cancel` is set. `sent` (optional) receives the trajectory sent.
  bool runPath(const JointPath& path, const CancelToken* cancel, trajectory_msgs::JointTrajectory* sent,
               std::string* error);

  // Services; each false with the callee's message on failure.
  bool simGrasp(int label, std::string* error);
  bool simRelease(geometry_msgs::Pose2D* placed, std::string* error);
  bool fusionPicked(int label, std::string* error);
  bool fusionPlaced(int label, const geometry_msgs::Pose2D& pose, std::string* error);
  bool fusionSetTarget(const std::string& target, std::string* error);
  bool fusionReset(std::string* error);

  const SystemLinkParams& params() const { return params_; }
  // The path as the driver's trajectory message (joint names, positions, times).
  trajectory_msgs::JointTrajectory toTrajectory(const JointPath& path) const;

 private:
  using ArmClient = actionlib::SimpleActionClient<retrieval_msgs::FollowJointTrajectoryAction>;

  void onJoints(const sensor_msgs::JointState::ConstPtr& msg);
  void onOctomap(const retrieval_msgs::Octomap::ConstPtr& msg);
  void onObjects(const retrieval_msgs::DetectedObjectArray::ConstPtr& msg);
  void onStats(const retrieval_msgs::FusionStats::ConstPtr& msg);
  void onCabinet(const retrieval_msgs::Cabinet::ConstPtr& msg);
  void onLabels(const retrieval_msgs::LabelTable::ConstPtr& msg);
  // Waits on cv_ for `done` (checked under mutex_), wall-clock timeout.
  bool waitUntil(const std::function<bool()>& done, double timeout);
  bool pairReady() const;  // octomap_ and objects_ come from the same fusion update

  ros::NodeHandle nh_;
  SystemLinkParams params_;
  ros::Subscriber joint_sub_, octomap_sub_, objects_sub_, stats_sub_, cabinet_sub_, labels_sub_;
  std::unique_ptr<ArmClient> arm_;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool have_joints_ = false;
  JointVector joints_ = JointVector::Zero();
  retrieval_msgs::Octomap::ConstPtr octomap_;
  retrieval_msgs::DetectedObjectArray::ConstPtr objects_;
  uint64_t octomaps_ = 0, object_msgs_ = 0;  // messages received (generations)
  retrieval_msgs::FusionStats::ConstPtr stats_;
  retrieval_msgs::Cabinet::ConstPtr cabinet_;
  retrieval_msgs::LabelTable::ConstPtr labels_;
  mutable ros::Time last_map_stamp_;  // of the map latestMap last returned
};

}  // namespace retrieval_planner
