// The driver node's ROS shell around SimWorld: joint states (and the arm's tf with them, see
// arm_tf_publisher.h), clouds on capture, the latched label table and cabinet, the world->cabinet
// static tf, /robot_description when unset, the trajectory action and the scene services.
// Everything it knows comes from the core; it only converts messages and keeps time.
#pragma once

#include <actionlib/server/action_server.h>
#include <retrieval_msgs/Capture.h>
#include <retrieval_msgs/FollowJointTrajectoryAction.h>
#include <retrieval_msgs/GenerateScene.h>
#include <retrieval_msgs/GetCabinet.h>
#include <retrieval_msgs/Grasp.h>
#include <retrieval_msgs/GroundTruth.h>
#include <retrieval_msgs/LoadScene.h>
#include <retrieval_msgs/Release.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "retrieval_core/camera_model.h"
#include "ur5e_bullet_sim/sim_world.h"
#include "ur5e_bullet_sim/trajectory_check.h"
#include "ur5e_bullet_sim/ur5e_arm.h"

namespace ur5e_bullet_sim {

class ArmTfPublisher;

class SimDriver {
 public:
  // Reads and validates the parameters and loads the first scene; throws std::runtime_error with a
  // clear message when either is wrong (the node then exits).
  SimDriver(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~SimDriver();
  void start();  // advertise the action server (auto-start is off until setup is complete)

 private:
  using ActionServer = actionlib::ActionServer<retrieval_msgs::FollowJointTrajectoryAction>;
  using GoalHandle = ActionServer::GoalHandle;

  // /robot_description: set from ~urdf_file when unset; returns the description in use.
  std::string robotDescription();
  // Swap in a new world (old one kept on error) and republish what depends on the scene.
  bool setScene(const retrieval_core::Scene& scene, std::string& message);
  void publishSceneTopics();
  ros::Time nextStamp();  // strictly increasing across every publisher of this node
  void publishJointState(const retrieval_core::JointVector& q, const ros::Time& stamp);
  void setJoints(const retrieval_core::JointVector& q);  // world_mutex_ held
  void onJointStateTimer(const ros::WallTimerEvent&);
  // Goals are checked completely on arrival and rejected (REJECTED, with error_code and reason)
  // before anything moves; an accepted goal replaces (cancels) the one executing.
  void onGoal(GoalHandle goal);
  void onCancel(GoalHandle goal);
  void onControlTimer(const ros::WallTimerEvent&);  // advances the active trajectory

  bool onCapture(retrieval_msgs::Capture::Request&, retrieval_msgs::Capture::Response& res);
  bool onGrasp(retrieval_msgs::Grasp::Request& req, retrieval_msgs::Grasp::Response& res);
  bool onRelease(retrieval_msgs::Release::Request&, retrieval_msgs::Release::Response& res);
  bool onLoadScene(retrieval_msgs::LoadScene::Request& req, retrieval_msgs::LoadScene::Response& res);
  bool onGenerateScene(retrieval_msgs::GenerateScene::Request& req, retrieval_msgs::GenerateScene::Response& res);
  bool onGroundTruth(retrieval_msgs::GroundTruth::Request&, retrieval_msgs::GroundTruth::Response& res);
  // The cabinet of the current scene, as last published on /cabinet (its stamp names the load).
  bool onCabinet(retrieval_msgs::GetCabinet::Request&, retrieval_msgs::GetCabinet::Response& res);

  ros::NodeHandle nh_, pnh_;
  // parameters
  double resolution_scale_ = 0.25, joint_state_rate_ = 100.0, time_scale_ = 1.0;
  double start_tolerance_ = 0.01, path_resolution_ = 0.005;
  int camera_threads_ = 2;
  int max_trajectory_points_ = 10000;  // longer goals are rejected
  retrieval_core::CameraIntrinsics intrinsics_;
  CameraNoise noise_;  // ~noise/*: none by default
  std::vector<std::string> scene_roots_;  // the only folders scene requests may name

  std::shared_ptr<const UR5eArm> arm_;
  std::mutex world_mutex_;  // guards world_ (joints, scene, held object)
  std::unique_ptr<SimWorld> world_;
  // The executing goal (under world_mutex_): scene changes, grasp and release wait for it.
  bool executing_ = false;
  GoalHandle active_goal_;
  TimedPath active_path_;
  ros::WallTime active_start_;
  std::mutex joints_mutex_;  // the last joint vector, for the joint-state timer (never blocked by the world)
  retrieval_core::JointVector published_q_;
  std::mutex cabinet_mutex_;
  retrieval_msgs::Cabinet cabinet_msg_;  // as last published
  std::mutex stamp_mutex_;
  ros::Time last_stamp_;

  ros::Publisher joint_state_pub_, cloud_pub_, info_pub_, label_pub_, cabinet_pub_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::unique_ptr<ArmTfPublisher> arm_tf_;
  ros::WallTimer joint_state_timer_, control_timer_;
  std::vector<ros::ServiceServer> services_;
  std::unique_ptr<ActionServer> action_server_;
};

}  // namespace ur5e_bullet_sim
