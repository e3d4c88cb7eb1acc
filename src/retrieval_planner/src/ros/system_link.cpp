#include "system_link.h"

#include <std_srvs/Trigger.h>

#include <cmath>
#include <map>
#include <vector>

#include "retrieval_core/ur5e_model.h"
#include "retrieval_msgs/Capture.h"
#include "retrieval_msgs/GetCabinet.h"
#include "retrieval_msgs/Grasp.h"
#include "retrieval_msgs/ObjectPicked.h"
#include "retrieval_msgs/ObjectPlaced.h"
#include "retrieval_msgs/Release.h"
#include "retrieval_msgs/SetFusionTarget.h"
#include "retrieval_planner/plan_execution.h"
#include "retrieval_ros/cabinet_conversion.h"
#include "retrieval_ros/octomap_conversion.h"
#include "start_hints.h"

namespace retrieval_planner {

namespace {

constexpr double kCancelConfirmTime = 5.0;  // s a cancelled trajectory waits for the driver to confirm

const char* kRefusals[] = {"refused_no_cabinet",     "refused_empty", "refused_size_mismatch",
                           "refused_missing_fields", "refused_label_type", "refused_unknown_frame",
                           "refused_stale",          "refused_no_valid_points"};

std::string refusalReason(const retrieval_msgs::FusionStats& before, const retrieval_msgs::FusionStats& now) {
  const uint64_t b[] = {before.refused_no_cabinet,     before.refused_empty,      before.refused_size_mismatch,
                        before.refused_missing_fields, before.refused_label_type, before.refused_unknown_frame,
                        before.refused_stale,          before.refused_no_valid_points};
  const uint64_t n[] = {now.refused_no_cabinet,     now.refused_empty,      now.refused_size_mismatch,
                        now.refused_missing_fields, now.refused_label_type, now.refused_unknown_frame,
                        now.refused_stale,          now.refused_no_valid_points};
  std::string out;
  for (size_t i = 0; i < sizeof(b) / sizeof(b[0]); ++i)
    if (n[i] > b[i]) out += (out.empty() ? "" : ", ") + std::string(kRefusals[i]);
  return out.empty() ? "unknown counter" : out;
}

template <class Srv>
bool callService(const std::string& name, const char* provider, Srv& srv, std::string* error) {
  if (!ros::service::call(name, srv)) {
    *error = "service " + name + " unavailable: is " + provider + " running?";
    return false;
  }
  if (!srv.response.success) {
    *error = name + ": " + srv.response.message;
    return false;
  }
  return true;
}

}  // namespace

SystemLink::SystemLink(ros::NodeHandle nh, const SystemLinkParams& params) : nh_(nh), params_(params) {
  joint_sub_ = nh_.subscribe("/joint_states", 10, &SystemLink::onJoints, this);
  octomap_sub_ = nh_.subscribe("/octomap_binary", 2, &SystemLink::onOctomap, this);
  objects_sub_ = nh_.subscribe("/detected_objects", 2, &SystemLink::onObjects, this);
  stats_sub_ = nh_.subscribe(params_.fusion_ns + "/stats", 5, &SystemLink::onStats, this);
  cabinet_sub_ = nh_.subscribe("/cabinet", 1, &SystemLink::onCabinet, this);
  labels_sub_ = nh_.subscribe("/label_table", 1, &SystemLink::onLabels, this);
  arm_ = std::make_unique<ArmClient>(nh_, params_.arm_action, false);
}

void SystemLink::onJoints(const sensor_msgs::JointState::ConstPtr& msg) {
  JointVector q;
  if (!retrieval_core::UR5eModel::jointsFromNamed(msg->name, msg->position, &q)) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    joints_ = q;
    have_joints_ = true;
  }
  cv_.notify_all();
}

void SystemLink::onOctomap(const retrieval_msgs::Octomap::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    octomap_ = msg;
    ++octomaps_;
  }
  cv_.notify_all();
}

void SystemLink::onObjects(const retrieval_msgs::DetectedObjectArray::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    objects_ = msg;
    ++object_msgs_;
  }
  cv_.notify_all();
}

void SystemLink::onStats(const retrieval_msgs::FusionStats::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_ = msg;
  }
  cv_.notify_all();
}

void SystemLink::onCabinet(const retrieval_msgs::Cabinet::ConstPtr& msg) {
  if (const std::string bad = retrieval_ros::checkCabinetMsg(*msg); !bad.empty()) {
    ROS_ERROR("retrieval_server: /cabinet refused: %s", bad.c_str());
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cabinet_ = msg;
  }
  cv_.notify_all();
}

void SystemLink::onLabels(const retrieval_msgs::LabelTable::ConstPtr& msg) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    labels_ = msg;
  }
  cv_.notify_all();
}

bool SystemLink::waitUntil(const std::function<bool()>& done, double timeout) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout));
  std::unique_lock<std::mutex> lock(mutex_);
  while (!done()) {
    if (!ros::ok()) return false;
    // Short waits: ros::ok() turning false does not notify.
    if (cv_.wait_until(lock, std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(100))) ==
            std::cv_status::timeout &&
        std::chrono::steady_clock::now() >= deadline)
      return done();
  }
  return true;
}

bool SystemLink::pairReady() const {
  return octomap_ && objects_ && octomap_->header.stamp == objects_->header.stamp;
}

std::string SystemLink::missing() const {
  std::map<std::string, std::vector<std::string>> by_node;  // provider -> what of it is missing
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!cabinet_) by_node[kDriverHint].push_back(cabinet_sub_.getTopic());
    if (!labels_) by_node[kDriverHint].push_back(labels_sub_.getTopic());
    if (!have_joints_) by_node[kDriverHint].push_back(joint_sub_.getTopic() + " with the arm's joints");
    if (!pairReady())
      by_node[kFusionHint].push_back("a map on " + octomap_sub_.getTopic() + " + " + objects_sub_.getTopic());
    if (!stats_) by_node[kFusionHint].push_back(stats_sub_.getTopic());
  }
  if (!arm_->isServerConnected()) by_node[kDriverHint].push_back("action " + params_.arm_action);
  const std::pair<std::string, const char*> services[] = {
      {params_.sim_ns + "/capture", kDriverHint},           {params_.sim_ns + "/grasp", kDriverHint},
      {params_.sim_ns + "/release", kDriverHint},           {params_.fusion_ns + "/set_target", kFusionHint},
      {params_.fusion_ns + "/object_picked", kFusionHint},  {params_.fusion_ns + "/object_placed", kFusionHint},
      {params_.fusion_ns + "/reset", kFusionHint},          {params_.viewpoint_service, kViewpointHint}};
  for (const auto& [name, node] : services)
    if (!ros::service::exists(name, false)) by_node[node].push_back("service " + name);
  std::string out;
  for (const auto& [node, parts] : by_node) {
    std::string list;
    for (const std::string& p : parts) list += (list.empty() ? "" : ", ") + p;
    out += (out.empty() ? "" : "; ") + node + ": " + list;
  }
  return out;
}

bool SystemLink::waitForSystem(double timeout, std::string* error) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok()) {
    const std::string left = missing();
    if (left.empty()) return true;
    if (ros::WallTime::now() >= end) {
      *error = "after " + std::to_string(static_cast<int>(timeout)) + " s still waiting for " + left;
      return false;
    }
    ROS_INFO_THROTTLE(5.0, "retrieval_server: waiting for %s", left.c_str());
    ros::WallDuration(0.25).sleep();
  }
  *error = "shutting down";
  return false;
}

bool SystemLink::joints(JointVector* q) const {
  std::lock_guard<std::mutex> lock(mutex_);
  *q = joints_;
  return have_joints_;
}

bool SystemLink::cabinet(retrieval_core::Cabinet* cabinet, std::string* frame) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!cabinet_) return false;
  *cabinet = retrieval_ros::fromCabinetMsg(*cabinet_);
  *frame = retrieval_ros::cabinetFrame(*cabinet_);
  return true;
}

retrieval_msgs::LabelTable::ConstPtr SystemLink::labelTable() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return labels_;
}

retrieval_msgs::DetectedObjectArray::ConstPtr SystemLink::objects() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return objects_;
}

uint64_t SystemLink::mapGeneration() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return octomaps_;
}

bool SystemLink::waitForMapAfter(uint64_t after, double timeout) {
  return waitUntil([&] { return octomaps_ > after && pairReady(); }, timeout);
}

ros::Time SystemLink::lastMapStamp() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_map_stamp_;
}

bool SystemLink::latestMap(retrieval_core::WorldModel* map, std::string* error) const {
  retrieval_msgs::Octomap::ConstPtr octo;
  retrieval_msgs::DetectedObjectArray::ConstPtr objs;
  retrieval_msgs::Cabinet::ConstPtr cab;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!pairReady() || !cabinet_) {
      *error = "no consistent map from octomap_fusion yet (or no /cabinet)";
      return false;
    }
    octo = octomap_;
    objs = objects_;
    cab = cabinet_;
    last_map_stamp_ = octo->header.stamp;
  }
  retrieval_ros::MapFrames frames;
  frames.cabinet = retrieval_ros::fromCabinetMsg(*cab);
  frames.cabinet_frame = retrieval_ros::cabinetFrame(*cab);
  return retrieval_ros::worldModelFromMapMsgs(*octo, *objs, frames, params_.resolution, map, error);
}

bool SystemLink::captureAndFuse(std::string* error) {
  const std::string service = params_.sim_ns + "/capture";
  for (int attempt = 1; attempt <= params_.capture_attempts; ++attempt) {
    retrieval_msgs::FusionStats::ConstPtr before;
    uint64_t generation = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      before = stats_;
      generation = octomaps_;
    }
    if (!before) {
      *error = "no " + params_.fusion_ns + "/stats from octomap_fusion";
      return false;
    }
    retrieval_msgs::Capture cap;
    if (!ros::service::call(service, cap)) {
      *error = "service " + service + " unavailable: is " + kDriverHint + " running?";
      return false;
    }
    if (!cap.response.success) {
      *error = "capture refused by the driver: " + cap.response.message;
      return false;
    }
    // Fusion answers each cloud with ~stats: inserted (then a new map pair) or refused with a reason.
    retrieval_msgs::FusionStats::ConstPtr verdict;
    const bool answered = waitUntil(
        [&] {
          if (!stats_ || stats_->clouds_received <= before->clouds_received) return false;
          verdict = stats_;
          return true;
        },
        params_.fusion_timeout);
    std::string why;
    if (!answered) {
      std::lock_guard<std::mutex> lock(mutex_);
      why = "no verdict from octomap_fusion within " + std::to_string(static_cast<int>(params_.fusion_timeout)) + " s";
      if (stats_ && !stats_->waiting_for.empty())
        why += ": it holds the cloud, waiting for " + stats_->waiting_for +
               " (is the arm's tf published? the driver does with ~publish_tf, or robot_state_publisher)";
    } else if (verdict->clouds_inserted > before->clouds_inserted) {
      if (waitUntil([&] { return octomaps_ > generation && pairReady(); }, params_.fusion_timeout)) return true;
      why = "fusion inserted the cloud but published no new map";
    } else {
      why = "refused (" + refusalReason(*before, *verdict) + "): " + verdict->last_refusal;
    }
    *error = "octomap_fusion did not insert capture " + std::to_string(attempt) + ": " + why;
    ROS_WARN("retrieval_server: %s%s", error->c_str(), attempt < params_.capture_attempts ? "; retrying" : "");
  }
  return false;
}

trajectory_msgs::JointTrajectory SystemLink::toTrajectory(const JointPath& path) const {
  trajectory_msgs::JointTrajectory t;
  const auto& names = retrieval_core::UR5eModel::jointNames();
  t.joint_names.assign(names.begin(), names.end());
  const TimedTrajectory timed = timeParameterize(path, ur5eMaxVelocity(), params_.speed_scale);
  for (size_t i = 0; i < timed.points.size(); ++i) {
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions.assign(timed.points[i].data(), timed.points[i].data() + retrieval_core::kNumJoints);
    p.time_from_start = ros::Duration(timed.times[i]);
    t.points.push_back(p);
  }
  return t;
}

bool SystemLink::runPath(const JointPath& path, const CancelToken* cancel, trajectory_msgs::JointTrajectory* sent,
                         std::string* error) {
  retrieval_msgs::FollowJointTrajectoryGoal goal;
  goal.trajectory = toTrajectory(path);
  if (goal.trajectory.points.empty()) {
    *error = "the path cannot be time-parameterised (empty or not finite)";
    return false;
  }
  if (sent) *sent = goal.trajectory;
  if (goal.trajectory.points.size() == 1) return true;  // already there
  const JointVector last = path.back();
  const double duration = goal.trajectory.points.back().time_from_start.toSec();
  arm_->sendGoal(goal);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(duration + params_.trajectory_margin);
  bool cancelled = false;
  ros::WallTime cancelled_at;
  while (!arm_->getState().isDone()) {
    if (!ros::ok()) {
      *error = "shutting down";
      return false;
    }
    if (!cancelled && cancel != nullptr && cancel->cancelled()) {
      arm_->cancelGoal();
      cancelled = true;
      cancelled_at = ros::WallTime::now();
    }
    // A driver that vanished never confirms the stop: a cancel is not held up by it.
    if (cancelled && ros::WallTime::now() - cancelled_at > ros::WallDuration(kCancelConfirmTime)) {
      *error = "cancelled (the driver did not confirm the stop within " + std::to_string(kCancelConfirmTime) + " s)";
      return false;
    }
    if (ros::WallTime::now() > end) {
      arm_->cancelGoal();
      *error = "the driver did not finish the trajectory within " + std::to_string(duration + params_.trajectory_margin) + " s";
      return false;
    }
    ros::WallDuration(0.005).sleep();
  }
  const actionlib::SimpleClientGoalState state = arm_->getState();
  if (state != actionlib::SimpleClientGoalState::SUCCEEDED) {
    const auto result = arm_->getResult();
    *error = cancelled ? "cancelled" : "driver " + state.toString() + (result && !result->error_string.empty() ? ": " + result->error_string : "");
    return false;
  }
  // The next path (and the driver's own start check) begins from the joint state: wait until it
  // shows the end of this one.
  if (!waitUntil([&] { return have_joints_ && (joints_ - last).cwiseAbs().maxCoeff() < 1e-3; }, 2.0)) {
    *error = "the trajectory succeeded but /joint_states does not show its end";
    return false;
  }
  return true;
}

bool SystemLink::simGrasp(int label, std::string* error) {
  retrieval_msgs::Grasp srv;
  srv.request.label = static_cast<uint32_t>(label);
  return callService(params_.sim_ns + "/grasp", kDriverHint, srv, error);
}

bool SystemLink::simRelease(geometry_msgs::Pose2D* placed, std::string* error) {
  retrieval_msgs::Release srv;
  if (!callService(params_.sim_ns + "/release", kDriverHint, srv, error)) return false;
  *placed = srv.response.placed_pose;
  return true;
}

bool SystemLink::fusionPicked(int label, std::string* error) {
  retrieval_msgs::ObjectPicked srv;
  srv.request.label = static_cast<uint32_t>(label);
  return callService(params_.fusion_ns + "/object_picked", kFusionHint, srv, error);
}

bool SystemLink::fusionPlaced(int label, const geometry_msgs::Pose2D& pose, std::string* error) {
  retrieval_msgs::ObjectPlaced srv;
  srv.request.label = static_cast<uint32_t>(label);
  srv.request.pose = pose;
  return callService(params_.fusion_ns + "/object_placed", kFusionHint, srv, error);
}

bool SystemLink::fusionSetTarget(const std::string& target, std::string* error) {
  retrieval_msgs::SetFusionTarget srv;
  srv.request.name_or_class = target;
  return callService(params_.fusion_ns + "/set_target", kFusionHint, srv, error);
}

bool SystemLink::fusionReset(std::string* error) {
  std_srvs::Trigger srv;
  return callService(params_.fusion_ns + "/reset", kFusionHint, srv, error);
}

bool SystemLink::waitForCurrentScene(double timeout, std::string* error, ros::Time* scene_stamp) {
  const std::string service = params_.sim_ns + "/cabinet";
  retrieval_msgs::GetCabinet srv;
  if (!ros::service::call(service, srv)) {
    *error = "service " + service + " unavailable: is the driver running?";
    return false;
  }
  const ros::Time scene = srv.response.cabinet.header.stamp;
  if (scene_stamp != nullptr) *scene_stamp = scene;
  const auto here = [&] {
    return cabinet_ && cabinet_->header.stamp == scene && labels_ && labels_->header.stamp == scene;
  };
  const auto fused = [&] {
    return stats_ && stats_->cabinet_stamp == scene && pairReady() && octomap_->header.stamp >= scene;
  };
  if (waitUntil([&] { return here() && fused(); }, timeout)) return true;
  std::lock_guard<std::mutex> lock(mutex_);
  std::string lagging;
  if (!here()) lagging = "this node's /cabinet and /label_table";
  if (!fused())
    lagging += std::string(lagging.empty() ? "" : " and ") + "octomap_fusion's map (" +
               (stats_ ? "its ~stats name the cabinet loaded at " + std::to_string(stats_->cabinet_stamp.toSec())
                       : std::string("no ~stats")) +
               ")";
  *error = "the scene loaded at " + std::to_string(scene.toSec()) + " has not reached " + lagging + " within " +
           std::to_string(static_cast<int>(timeout)) + " s";
  return false;
}

}  // namespace retrieval_planner
