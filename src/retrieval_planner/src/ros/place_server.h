// The actionlib server /place_object: puts down what the gripper holds after an executed
// /retrieve_object goal (placeHeldObject over RosArm and RosPerception). RetrievalServer tells it
// what was retrieved (remember), with the stamp of the scene loaded then: a scene load empties the
// gripper, so a held object counts only while that scene is current. One arm: a goal of either
// server is refused while the other runs (they share `arm`).
#pragma once

#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>

#include <mutex>
#include <optional>

#include "retrieval_core/ur5e_model.h"
#include "retrieval_msgs/PlaceObjectAction.h"
#include "retrieval_planner/cancel.h"
#include "retrieval_planner/place_held.h"
#include "ros_perception.h"
#include "system_link.h"

namespace retrieval_planner {

class PlaceServer {
 public:
  // Everything given must outlive the server; starts the action server.
  PlaceServer(ros::NodeHandle nh, const retrieval_core::UR5eModel& robot, SystemLink& link,
              const RosPerceptionOptions& perception, std::mutex& arm, double place_time, double system_timeout);

  void remember(const HeldItem& held, const ros::Time& scene);
  // What the gripper holds while `scene` (a ~cabinet stamp) is current, if anything.
  std::optional<HeldItem> holding(const ros::Time& scene) const;

 private:
  using Server = actionlib::SimpleActionServer<retrieval_msgs::PlaceObjectAction>;
  void execute(const retrieval_msgs::PlaceObjectGoalConstPtr& goal);
  void finish(bool success, const std::string& message, const PlaceResult* placed = nullptr);

  const retrieval_core::UR5eModel& robot_;
  SystemLink& link_;
  RosPerceptionOptions perception_options_;
  std::mutex& arm_;
  double place_time_, system_timeout_;
  mutable std::mutex held_mutex_;
  std::optional<HeldItem> held_;
  ros::Time held_scene_;
  CancelToken cancel_;
  std::unique_ptr<Server> server_;
};

}  // namespace retrieval_planner
