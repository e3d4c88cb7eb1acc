// The ROS shell of the renderer (node `retrieval_viz`): keeps what a picture needs (robot model
// from robot_description, tf, /cabinet, fusion's map and objects, every subscribed MarkerArray),
// offers ~snapshot, and (~auto_snapshot) writes the stage strip of each /retrieve_object goal
// from its feedback, with a montage. Runs on one spinner thread: callbacks, the service and the
// strip timer never overlap.
#pragma once

#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "retrieval_msgs/Cabinet.h"
#include "retrieval_msgs/DetectedObjectArray.h"
#include "retrieval_msgs/Octomap.h"
#include "retrieval_msgs/RetrieveObjectActionFeedback.h"
#include "retrieval_msgs/RetrieveObjectActionGoal.h"
#include "retrieval_msgs/RetrieveObjectActionResult.h"
#include "retrieval_msgs/Snapshot.h"
#include "retrieval_viz/marker_store.h"
#include "retrieval_viz/renderer.h"
#include "retrieval_viz/robot_model.h"
#include "retrieval_viz/stage_strip.h"
#include "retrieval_viz/text_renderer.h"
#include "retrieval_viz/view_camera.h"

namespace retrieval_viz {

class VizServer {
 public:
  // Reads and validates the parameters (throws std::invalid_argument naming the bad one).
  VizServer(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void readParameters();
  void cabinetCallback(const retrieval_msgs::Cabinet::ConstPtr& msg);
  void markerCallback(const std::string& topic, const visualization_msgs::MarkerArray::ConstPtr& msg);
  void octomapCallback(const retrieval_msgs::Octomap::ConstPtr& msg);
  void objectsCallback(const retrieval_msgs::DetectedObjectArray::ConstPtr& msg);
  void goalCallback(const retrieval_msgs::RetrieveObjectActionGoal::ConstPtr& msg);
  void feedbackCallback(const retrieval_msgs::RetrieveObjectActionFeedback::ConstPtr& msg);
  void resultCallback(const retrieval_msgs::RetrieveObjectActionResult::ConstPtr& msg);
  void stripTimer(const ros::TimerEvent& event);
  bool snapshotService(retrieval_msgs::Snapshot::Request& req, retrieval_msgs::Snapshot::Response& res);

  // The picture of the current state from `view`; false with `error`; `notes` lists what was left out.
  bool render(ViewPreset view, Image* picture, std::string* error, std::string* notes);
  void buildScene(RenderScene* scene, std::vector<std::string>* notes);
  bool loadRobot(std::string* error);
  bool lookup(const std::string& frame, Eigen::Isometry3d* frame_in_world);
  void startStrip(const std::string& goal_id);
  void queuePicture(const std::string& name);

  ros::NodeHandle nh_, pnh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  std::vector<ros::Subscriber> subscribers_;
  ros::ServiceServer snapshot_srv_;
  ros::Timer strip_timer_;

  // Parameters.
  std::string output_dir_, world_frame_, camera_frame_, robot_param_, action_ns_;
  ViewOptions view_options_;
  ViewPreset default_view_ = ViewPreset::kFront;
  RenderOptions render_options_;
  std::vector<std::string> marker_topics_;
  bool collision_geometry_ = false, draw_map_ = true, auto_snapshot_ = false;
  int unobserved_stride_ = 4, montage_columns_ = 4, montage_tile_width_ = 480;
  double snapshot_delay_ = 0.3;

  Renderer renderer_;
  std::unique_ptr<RobotModel> robot_;
  retrieval_msgs::Cabinet::ConstPtr cabinet_;
  retrieval_msgs::Octomap::ConstPtr octomap_;
  retrieval_msgs::DetectedObjectArray::ConstPtr objects_;
  MarkerStore markers_;
  uint64_t refused_markers_ = 0;

  // The strip of the current goal.
  std::string goal_id_, strip_dir_;
  int strips_ = 0;
  StripPolicy policy_;
  std::deque<std::pair<ros::WallTime, std::string>> pending_;  // pictures due, oldest first
  std::vector<std::pair<std::string, Image>> tiles_;           // the strip so far, at montage size
  std::unique_ptr<TextRenderer> caption_font_;
};

}  // namespace retrieval_viz
