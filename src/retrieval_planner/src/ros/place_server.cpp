#include "place_server.h"

#include <cmath>

#include "ros_arm.h"

namespace retrieval_planner {

PlaceServer::PlaceServer(ros::NodeHandle nh, const retrieval_core::UR5eModel& robot, SystemLink& link,
                         const RosPerceptionOptions& perception, std::mutex& arm, double place_time,
                         double system_timeout)
    : robot_(robot),
      link_(link),
      perception_options_(perception),
      arm_(arm),
      place_time_(place_time),
      system_timeout_(system_timeout) {
  server_ = std::make_unique<Server>(
      nh, "place_object", [this](const retrieval_msgs::PlaceObjectGoalConstPtr& goal) { execute(goal); }, false);
  server_->registerPreemptCallback([this] { cancel_.cancel(); });
  server_->start();
}

void PlaceServer::remember(const HeldItem& held, const ros::Time& scene) {
  std::lock_guard<std::mutex> lock(held_mutex_);
  held_ = held;
  held_scene_ = scene;
}

std::optional<HeldItem> PlaceServer::holding(const ros::Time& scene) const {
  std::lock_guard<std::mutex> lock(held_mutex_);
  if (!held_ || held_scene_ != scene) return std::nullopt;
  return held_;
}

void PlaceServer::finish(bool success, const std::string& message, const PlaceResult* placed) {
  retrieval_msgs::PlaceObjectResult result;
  result.success = success;
  result.message = message;
  if (placed != nullptr) {
    result.placed.x = placed->placed.x;
    result.placed.y = placed->placed.y;
    result.placed.theta = placed->placed.yaw;
  }
  {
    std::lock_guard<std::mutex> lock(held_mutex_);
    if (held_) result.label = static_cast<uint32_t>(held_->label);
    if (success) held_.reset();
  }
  if (success) {
    ROS_INFO("retrieval_server: place: %s", message.c_str());
    server_->setSucceeded(result, message);
  } else if (server_->isPreemptRequested()) {
    server_->setPreempted(result, message);
  } else {
    ROS_WARN("retrieval_server: place refused: %s", message.c_str());
    server_->setAborted(result, message);
  }
}

void PlaceServer::execute(const retrieval_msgs::PlaceObjectGoalConstPtr& goal) {
  cancel_.reset();
  std::unique_lock<std::mutex> arm(arm_, std::try_to_lock);
  if (!arm.owns_lock()) return finish(false, "a /retrieve_object goal is running: the arm is busy");
  PlaceRequest request;
  request.at_pose = goal->at_pose;
  request.pose = {goal->pose.x, goal->pose.y, goal->pose.theta};
  if (!std::isfinite(goal->time_limit) || goal->time_limit < 0.0)
    return finish(false, "time_limit must be >= 0 s (0 = default)");
  request.time_limit = goal->time_limit > 0.0 ? goal->time_limit : place_time_;
  std::string error;
  if (!link_.waitForSystem(system_timeout_, &error)) return finish(false, error);
  ros::Time scene;
  if (!link_.waitForCurrentScene(system_timeout_, &error, &scene)) return finish(false, error);
  const std::optional<HeldItem> held = holding(scene);
  if (!held) return finish(false, "the gripper holds nothing (no executed retrieval since the scene was loaded)");
  retrieval_msgs::PlaceObjectFeedback feedback;
  feedback.stage = "planning";
  server_->publishFeedback(feedback);
  RosArm rosarm(link_, &cancel_);
  RosPerception perception(link_, perception_options_);
  const PlaceResult placed = placeHeldObject(robot_, *held, request, rosarm, perception, &cancel_);
  feedback.stage = "done";
  server_->publishFeedback(feedback);
  finish(placed.success, placed.message, &placed);
}

}  // namespace retrieval_planner
