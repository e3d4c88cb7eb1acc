// The actionlib servers /retrieve_object and (PlaceServer) /place_object. /retrieve_object: per
// goal, one RetrievalSession (home, reset, target, Algorithm 1, execution with the map updates),
// once the scene loaded last has reached every node, over the ROS bindings of the robot ports (RosArm,
// RosPerception); the goal checked against the driver's label table, feedback from the session's
// progress, its views chosen by the viewpoint_selection nodelet (RosViewpointSource), preemption
// through a CancelToken, markers of the run on /retrieval/markers. The action callback blocks: run
// the node with an AsyncSpinner of at least two threads so that the subscriptions keep flowing
// during a goal.
#pragma once

#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>

#include <memory>
#include <mutex>
#include <string>

#include "retrieval_core/ur5e_model.h"
#include "retrieval_msgs/RetrieveObjectAction.h"
#include "retrieval_planner/cancel.h"
#include "retrieval_planner/grasp_generator.h"
#include "retrieval_planner/pipeline.h"
#include "retrieval_planner/retrieval_session.h"
#include "place_server.h"
#include "ros_perception.h"
#include "system_link.h"

namespace retrieval_planner {

class RetrievalServer {
 public:
  // Reads and validates the parameters (throws std::invalid_argument naming the bad one), then
  // starts the action server; never blocks.
  RetrievalServer(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  using Server = actionlib::SimpleActionServer<retrieval_msgs::RetrieveObjectAction>;

  void execute(const retrieval_msgs::RetrieveObjectGoalConstPtr& goal);
  void preempt();
  // "" when the goal can run; fills `options` from the goal and the defaults.
  std::string checkGoal(const retrieval_msgs::RetrieveObjectGoal& goal, PipelineOptions* options) const;
  // "" when `target` is a name or class of the label table, else why not.
  std::string checkTarget(const std::string& target) const;
  void fillPlanResult(const PipelineResult& r, retrieval_msgs::RetrieveObjectResult* result) const;
  void finish(retrieval_msgs::RetrieveObjectResult& result, bool success, const std::string& reason,
              const std::string& message);

  ros::NodeHandle nh_, pnh_;
  retrieval_core::UR5eModel robot_;
  PrimitiveGraspGenerator grasps_;
  SystemLinkParams link_params_;
  std::unique_ptr<SystemLink> link_;
  RosPerceptionOptions perception_options_;
  SessionOptions session_options_;
  PipelineOptions defaults_;
  double system_timeout_ = 30.0;
  double camera_scale_ = 0.25;  // ~camera_resolution_scale: the driver's, for the view frustum markers
  bool start_from_home_ = true;
  CancelToken cancel_;
  ros::Publisher marker_pub_;
  ros::WallTimer system_timer_;
  std::unique_ptr<Server> server_;
  std::mutex arm_mutex_;  // one goal of /retrieve_object or /place_object moves the arm at a time
  std::unique_ptr<PlaceServer> place_;  // /place_object: puts down what an executed goal left in the gripper
};

}  // namespace retrieval_planner
