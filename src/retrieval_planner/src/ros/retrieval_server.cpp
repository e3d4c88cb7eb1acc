#include "retrieval_server.h"

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "node_watch.h"
#include "retrieval_core/camera_model.h"
#include "retrieval_markers.h"
#include "retrieval_ros/params.h"
#include "ros_arm.h"
#include "ros_viewpoint_source.h"

namespace retrieval_planner {

namespace {

using retrieval_ros::paramAtLeast;
using retrieval_ros::paramInRange;
using retrieval_ros::positiveParam;

geometry_msgs::Pose2D toPose2D(const Pose2D& p) {
  geometry_msgs::Pose2D m;
  m.x = p.x;
  m.y = p.y;
  m.theta = p.yaw;
  return m;
}

}  // namespace

RetrievalServer::RetrievalServer(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  defaults_.call_budget = positiveParam(pnh_, "call_budget", 30.0);
  defaults_.time_limit = positiveParam(pnh_, "time_limit", 300.0);
  defaults_.seed = static_cast<uint64_t>(paramAtLeast(pnh_, "seed", 1, 1));
  defaults_.max_sas_views = paramAtLeast(pnh_, "max_sas_views", defaults_.max_sas_views, 0);
  defaults_.sensing.max_views = paramAtLeast(pnh_, "max_views", defaults_.sensing.max_views, 1);

  link_params_.speed_scale = positiveParam(pnh_, "speed_scale", link_params_.speed_scale);
  if (link_params_.speed_scale > 1.0) throw std::invalid_argument("~speed_scale must be in (0, 1]");
  link_params_.resolution = positiveParam(pnh_, "resolution", link_params_.resolution);
  link_params_.fusion_timeout = positiveParam(pnh_, "fusion_timeout", link_params_.fusion_timeout);
  link_params_.capture_attempts = positiveParam(pnh_, "capture_attempts", link_params_.capture_attempts);
  pnh_.param("sim_ns", link_params_.sim_ns, link_params_.sim_ns);
  pnh_.param("fusion_ns", link_params_.fusion_ns, link_params_.fusion_ns);
  pnh_.param("arm_action", link_params_.arm_action, link_params_.arm_action);
  session_options_.routes.plan_time = positiveParam(pnh_, "view_plan_time", session_options_.routes.plan_time);
  session_options_.speed_scale = link_params_.speed_scale;
  session_options_.max_partial_rounds =
      paramAtLeast(pnh_, "max_partial_rounds", session_options_.max_partial_rounds, 0);
  perception_options_.settle_time = paramInRange(pnh_, "settle_time", perception_options_.settle_time, 0.0, 10.0);
  system_timeout_ = positiveParam(pnh_, "system_timeout", system_timeout_);
  const double place_time = positiveParam(pnh_, "place_time", 30.0);
  defaults_.max_tree_nodes = static_cast<size_t>(
      paramAtLeast(pnh_, "max_tree_nodes", static_cast<int>(defaults_.max_tree_nodes), 100));
  pnh_.param("start_from_home", start_from_home_, start_from_home_);

  // Views come from the viewpoint_selection nodelet, with its own parameters (RosViewpointSource).
  pnh_.param("viewpoint_service", link_params_.viewpoint_service, link_params_.viewpoint_service);
  // The driver's camera resolution scale: the view frustums the markers draw.
  camera_scale_ = positiveParam(pnh_, "camera_resolution_scale", camera_scale_);
  if (const std::string e = defaults_.validate(); !e.empty()) throw std::invalid_argument(e);

  link_ = std::make_unique<SystemLink>(nh_, link_params_);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("retrieval/markers", 1, true);
  place_ = std::make_unique<PlaceServer>(nh_, robot_, *link_, perception_options_, arm_mutex_, place_time,
                                         system_timeout_);
  server_ = std::make_unique<Server>(
      nh_, "retrieve_object",
      [this](const retrieval_msgs::RetrieveObjectGoalConstPtr& goal) {
        execute(goal);
        // A goal's search can allocate over 100 MB at its peak, on several threads; glibc keeps
        // what was freed in its arenas, so the node's resident memory would stay at the largest
        // goal's peak (the 100-goal soak: 68 MB after goal 10, 197 MB from goal 50 on). Give it back.
        malloc_trim(0);
      },
      false);
  server_->registerPreemptCallback([this] { preempt(); });
  server_->start();
  // Until the system is complete once, say what is missing (a goal waits for it too).
  system_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
    const std::string missing = link_->missing();
    if (missing.empty()) {
      ROS_INFO("retrieval_server: driver, fusion and viewpoint selection are up");
      system_timer_.stop();
    } else {
      ROS_INFO_THROTTLE(5.0, "retrieval_server: waiting for %s", missing.c_str());
    }
  });
  ROS_INFO("retrieval_server: /retrieve_object ready (call budget %.0f s, time limit %.0f s, speed scale %.2f)",
           defaults_.call_budget, defaults_.time_limit, link_params_.speed_scale);
}

void RetrievalServer::preempt() { cancel_.cancel(); }

std::string RetrievalServer::checkGoal(const retrieval_msgs::RetrieveObjectGoal& goal, PipelineOptions* options) const {
  *options = defaults_;
  if (goal.target.empty()) return "no target given (an object name or class from /label_table)";
  if (!goal.variant.empty() && !parseVariant(goal.variant, &options->variant)) {
    std::string names;
    for (const auto& n : variantNames()) names += (names.empty() ? "" : ", ") + n;
    return "unknown sensing variant '" + goal.variant + "' (one of " + names + ")";
  }
  if (!goal.planner.empty()) options->planner = goal.planner;
  if (!std::isfinite(goal.call_budget) || goal.call_budget < 0.0) return "call_budget must be >= 0 s (0 = default)";
  if (!std::isfinite(goal.time_limit) || goal.time_limit < 0.0) return "time_limit must be >= 0 s (0 = default)";
  if (goal.call_budget > 0.0) options->call_budget = goal.call_budget;
  if (goal.time_limit > 0.0) options->time_limit = goal.time_limit;
  if (goal.seed > 0) options->seed = goal.seed;
  return options->validate();  // names the planner when it is unknown
}

std::string RetrievalServer::checkTarget(const std::string& target) const {
  const auto table = link_->labelTable();
  if (!table) return "no /label_table from the driver";
  std::string known, of_class;
  int instances = 0;
  for (const auto& row : table->labels) {
    if (row.name == target) return "";
    if (row.object_class == target) {
      ++instances;
      of_class += (of_class.empty() ? "" : ", ") + row.name;
    }
    known += (known.empty() ? "" : ", ") + row.name;
  }
  if (instances == 1) return "";
  // Fusion flags every instance of a class; the pipeline needs exactly one target.
  if (instances > 1)
    return "target class '" + target + "' names " + std::to_string(instances) + " objects (" + of_class +
           "): give one object name";
  return "unknown target '" + target + "': no object name or class in /label_table (objects: " + known + ")";
}

void RetrievalServer::fillPlanResult(const PipelineResult& r, retrieval_msgs::RetrieveObjectResult* result) const {
  result->planning_time = r.planning_time;
  result->wall_time = r.wall_time;
  result->views = static_cast<uint32_t>(r.totalViews());
  result->ias_views = static_cast<uint32_t>(r.ias_views);
  result->sas_views = static_cast<uint32_t>(r.sas_views);
  result->fas_views = static_cast<uint32_t>(r.fas_views);
  result->attempts = static_cast<uint32_t>(r.attempts);
  result->call_times = r.call_times;
  result->objects_moved = static_cast<uint32_t>(r.objects_moved);
  result->relocation_distance = r.distance;
  result->coverage = r.coverage;
  if (!r.success) return;
  const PlanResult& plan = r.plan;
  result->target_label = static_cast<uint32_t>(plan.target_label);
  auto add = [&](const std::string& name, const JointPath& path) {
    result->trajectory_names.push_back(name);
    result->trajectories.push_back(link_->toTrajectory(path));
  };
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    retrieval_msgs::RelocationMove m;
    m.label = static_cast<uint32_t>(s.label);
    if (s.object >= 0 && s.object < static_cast<int>(r.map.objects.size())) {
      m.name = r.map.objects[s.object].model.name;
      m.object_class = r.map.objects[s.object].model.cls;
    }
    m.pick = toPose2D(s.pick);
    m.place = toPose2D(s.place);
    m.distance = s.distance;
    result->moves.push_back(m);
    const std::string tag = "step " + std::to_string(i) + " ";
    add(tag + "pick", s.pick_path);
    add(tag + "place", s.place_path);
    add(tag + "retreat", s.retreat_path);
  }
  add("target reach", plan.target_reach);
  add("target retrieve", plan.target_retrieve);
}

void RetrievalServer::finish(retrieval_msgs::RetrieveObjectResult& result, bool success, const std::string& reason,
                             const std::string& message) {
  result.success = success;
  result.failure_reason = success ? "" : reason;
  result.message = message;
  if (success) {
    ROS_INFO("retrieval_server: succeeded: %s", message.c_str());
    server_->setSucceeded(result, message);
  } else if (reason == "cancelled" && server_->isPreemptRequested()) {
    ROS_INFO("retrieval_server: preempted: %s", message.c_str());
    server_->setPreempted(result, message);
  } else {
    ROS_WARN("retrieval_server: aborted (%s): %s", reason.c_str(), message.c_str());
    server_->setAborted(result, message);
  }
}

void RetrievalServer::execute(const retrieval_msgs::RetrieveObjectGoalConstPtr& goal) {
  cancel_.reset();
  if (server_->isPreemptRequested()) cancel_.cancel();
  const Budget since_accept;
  retrieval_msgs::RetrieveObjectResult result;
  ROS_INFO("retrieval_server: goal: target '%s', variant '%s', planner '%s', execute %s", goal->target.c_str(),
           goal->variant.c_str(), goal->planner.c_str(), goal->execute ? "true" : "false");

  std::unique_lock<std::mutex> arm_lock(arm_mutex_, std::try_to_lock);
  if (!arm_lock.owns_lock()) return finish(result, false, "system", "a /place_object goal is running: the arm is busy");
  PipelineOptions options;
  if (const std::string bad = checkGoal(*goal, &options); !bad.empty()) return finish(result, false, "invalid_goal", bad);
  std::string error;
  if (!link_->waitForSystem(std::min(system_timeout_, options.time_limit), &error))
    return finish(result, false, "system", error);
  ros::Time scene;
  if (!link_->waitForCurrentScene(system_timeout_, &error, &scene)) return finish(result, false, "system", error);
  if (const auto held = place_->holding(scene); held && goal->execute)
    return finish(result, false, "invalid_goal",
                  "the gripper still holds '" + held->object.model.name + "' (label " + std::to_string(held->label) +
                      ") from the last goal: send a /place_object goal first");
  if (const std::string bad = checkTarget(goal->target); !bad.empty()) return finish(result, false, "invalid_goal", bad);

  RosArm arm(*link_, &cancel_);
  RosPerception perception(*link_, perception_options_);
  // The nodelet selects on the map the session decides on (the one perception last read).
  RosViewpointSource selector(link_params_.viewpoint_service, options.seed, [this] { return link_->lastMapStamp(); });

  std::string cabinet_frame = "cabinet";
  retrieval_core::Cabinet cabinet;
  link_->cabinet(&cabinet, &cabinet_frame);
  const retrieval_core::CameraIntrinsics camera = retrieval_core::CameraIntrinsics::wristCamera(camera_scale_);
  retrieval_msgs::RetrieveObjectFeedback feedback;
  SessionCallbacks callbacks;
  callbacks.pipeline = [&](const PipelineProgress& p) {
    // The markers of the run so far at each stage change (before the feedback that announces it,
    // so that a viewer of the stages sees them with it); the first one clears the last goal's.
    if (feedback.stage != stageName(p.stage) && p.run != nullptr)
      marker_pub_.publish(buildRetrievalMarkers(*p.run, cabinet_frame, ros::Time::now(), camera));
    feedback.stage = stageName(p.stage);
    feedback.views = static_cast<uint32_t>(p.views);
    feedback.coverage = p.coverage;
    feedback.attempts = static_cast<uint32_t>(p.attempts);
    feedback.elapsed = since_accept.elapsed();
    server_->publishFeedback(feedback);
  };
  size_t first_executed = SIZE_MAX;  // the arm's trajectories from here on are the plan's execution
  callbacks.execution = [&](const std::string& stage) {
    if (first_executed == SIZE_MAX) first_executed = arm.executed().size();
    feedback.stage = "execute: " + stage;
    feedback.elapsed = since_accept.elapsed();
    server_->publishFeedback(feedback);
  };
  callbacks.log = [](const std::string& message) { ROS_WARN("retrieval_server: %s", message.c_str()); };
  SessionRequest request;
  request.target = goal->target;
  request.pipeline = options;
  request.reset_map = goal->reset_map;
  request.execute = goal->execute;
  request.start_from_home = start_from_home_;
  // A node the goal depends on that vanishes or restarts mid-goal stops it (ABORTED, the node named)
  // rather than leaving it to time-outs or to a respawned driver's other scene.
  const NodeWatch watch({{"the driver " + link_params_.sim_ns, link_params_.sim_ns + "/cabinet"},
                         {"octomap_fusion " + link_params_.fusion_ns, link_params_.fusion_ns + "/reset"},
                         {"the viewpoint_selection nodelet", link_params_.viewpoint_service}},
                        0.25, [this](const std::string& why) {
                          ROS_ERROR("retrieval_server: %s: stopping the goal", why.c_str());
                          cancel_.cancel();
                        });
  const SessionResult s =
      RetrievalSession(robot_, grasps_, arm, perception, session_options_).run(request, selector, &cancel_, callbacks);
  if (s.pipeline_ran) {
    fillPlanResult(s.pipeline, &result);
    marker_pub_.publish(buildRetrievalMarkers(s.pipeline, cabinet_frame, ros::Time::now(), camera));
  }
  if (s.executed) {
    const ExecutionResult& ex = s.execution;
    result.executed = true;
    result.execution_success = ex.success;
    result.execution_message = ex.message;
    result.execution_steps_done = static_cast<uint32_t>(ex.steps_done);
    result.partial_rounds = static_cast<uint32_t>(s.partial_rounds);
    result.execution_time = ex.execution_time;
    if (first_executed < arm.executed().size())
      result.executed_trajectories.assign(arm.executed().begin() + first_executed, arm.executed().end());
  }
  std::string message = s.message;
  if (!s.success && !selector.unavailable().empty())
    message += " (viewpoint selection: " + selector.unavailable() + ")";
  if (const std::string fault = watch.fault(); !fault.empty())
    return finish(result, false, "system", fault + "; the goal stopped: " + message);
  if (s.success && s.executed)
    if (const auto held = heldAfterRetrieval(robot_, s.pipeline)) place_->remember(*held, scene);
  finish(result, s.success, s.failure_reason, message);
}

}  // namespace retrieval_planner
