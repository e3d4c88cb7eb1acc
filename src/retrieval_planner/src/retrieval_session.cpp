#include "retrieval_planner/retrieval_session.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace retrieval_planner {

namespace {

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// The arm as execution drives it: each grasp and release followed by the matching map update, so
// that the map follows the rearrangement. A grasp whose map update is refused is undone. A released
// object's model is placed at carriedPose (the arm's own report only when the model was unknown).
class MappedArm : public ArmBackend {
 public:
  MappedArm(const retrieval_core::UR5eModel& robot, ArmBackend& arm, retrieval_core::PerceptionBackend& perception)
      : robot_(robot), arm_(arm), perception_(perception) {}

  JointVector joints() const override { return arm_.joints(); }
  bool executePath(const JointPath& path, std::string* error) override { return arm_.executePath(path, error); }

  bool grasp(int label, std::string* error) override {
    if (held_ != 0) {
      *error = "the gripper already holds label " + std::to_string(held_);
      return false;
    }
    const auto& objects = perception_.map().objects;
    const auto it = std::find_if(objects.begin(), objects.end(), [&](const auto& e) { return e.label == label; });
    if (!arm_.grasp(label, error)) return false;
    grasped_at_ = arm_.joints();
    model_at_grasp_.reset();
    if (it != objects.end()) model_at_grasp_ = it->model.pose;
    std::string why;
    if (!perception_.objectPicked(label, &why)) {
      std::string undo;  // the gripper and the map must agree: put the object down where it stands
      *error = "map update refused (" + why + "); " +
               (arm_.release(nullptr, &undo) ? "the object was released again" : "releasing it again failed: " + undo);
      return false;
    }
    held_ = label;
    return true;
  }

  bool release(retrieval_core::Pose2D* placed, std::string* error) override {
    if (held_ == 0) {
      *error = "the gripper holds nothing";
      return false;
    }
    retrieval_core::Pose2D at;
    if (!arm_.release(&at, error)) return false;
    const int label = held_;
    held_ = 0;
    if (model_at_grasp_)
      at = carriedPose(robot_, perception_.map().cabinet().pose(), grasped_at_, arm_.joints(), *model_at_grasp_);
    if (placed != nullptr) *placed = at;
    if (!perception_.objectPlaced(label, at, error)) {
      *error = "released, but the map update failed: " + *error;
      return false;
    }
    return true;
  }

 private:
  const retrieval_core::UR5eModel& robot_;
  ArmBackend& arm_;
  retrieval_core::PerceptionBackend& perception_;
  int held_ = 0;  // label in the gripper, 0 = none
  JointVector grasped_at_;
  std::optional<Pose2D> model_at_grasp_;  // the held object's model pose when it was grasped
};

std::string summary(const PipelineResult& r) {
  return std::to_string(r.totalViews()) + " views (" + std::to_string(r.ias_views) + " IAS, " +
         std::to_string(r.sas_views) + " SAS, " + std::to_string(r.fas_views) + " FAS), " + std::to_string(r.attempts) +
         " planner calls, " + std::to_string(r.objects_moved) + " objects to move";
}

// The arm to the plan's start the way views are reached: a route on the map, else via the start
// configuration (the last view may leave the arm deep in the cabinet, where no route out is found
// directly). Reported as the transit stage. Only for a plan that can run (executePlan says what is
// wrong with another, before anything moves).
bool moveToPlanStart(RoutedSensing& sensing, const PlanResult& plan,
                     const std::function<void(const std::string&)>& report, std::string* error) {
  const JointPath& first = plan.steps.empty() ? plan.target_reach : plan.steps.front().pick_path;
  const std::string stage = stageName(ExecutionStage::kTransit);
  if (report) report(stage);
  if (!sensing.moveTo(first.front(), error)) return false;
  if (report) report(stage + " done");
  return true;
}

// `last` with the rounds before it (`earlier`, partial plans that were executed) folded in: their
// views come first, and their calls, times and moves are added.
void foldEarlierRounds(const PipelineResult& earlier, PipelineResult* last) {
  last->views.insert(last->views.begin(), earlier.views.begin(), earlier.views.end());
  last->ias_views += earlier.ias_views;
  last->sas_views += earlier.sas_views;
  last->fas_views += earlier.fas_views;
  last->attempts += earlier.attempts;
  last->call_times.insert(last->call_times.begin(), earlier.call_times.begin(), earlier.call_times.end());
  last->planning_time += earlier.planning_time;
  last->wall_time += earlier.wall_time;
  if (last->success) {
    last->objects_moved += earlier.objects_moved;
    last->distance += earlier.distance;
  }
}

void addExecution(const ExecutionResult& part, ExecutionResult* total) {
  total->success = part.success;
  total->cancelled = part.cancelled;
  total->steps_done += part.steps_done;
  total->actions_done += part.actions_done;
  total->failed_stage = part.failed_stage;
  total->failed_step = part.failed_step;
  total->message = part.message;
  total->path_length += part.path_length;
  total->execution_time += part.execution_time;
}

}  // namespace

Pose2D carriedPose(const retrieval_core::UR5eModel& robot, const Eigen::Isometry3d& cabinet, const JointVector& at_grasp,
                   const JointVector& at_release, const Pose2D& before) {
  const Eigen::Isometry3d motion =
      cabinet.inverse() * robot.forward(at_release) * robot.forward(at_grasp).inverse() * cabinet;
  const Eigen::Vector3d at = motion * Eigen::Vector3d(before.x, before.y, 0.0);
  const Eigen::Vector3d axis = motion.linear() * Eigen::Vector3d(std::cos(before.yaw), std::sin(before.yaw), 0.0);
  return {at.x(), at.y(), std::atan2(axis.y(), axis.x())};
}

RetrievalSession::RetrievalSession(const retrieval_core::UR5eModel& robot, const GraspGenerator& grasps,
                                   ArmBackend& arm, retrieval_core::PerceptionBackend& perception,
                                   const SessionOptions& options)
    : robot_(robot), grasps_(grasps), arm_(arm), perception_(perception), options_(options) {}

SessionResult RetrievalSession::run(const SessionRequest& request, viewpoint_selection::ViewpointSource& selector,
                                    const CancelToken* cancel, const SessionCallbacks& callbacks) const {
  const Clock::time_point start = Clock::now();
  SessionResult res;
  RoutedSensing sensing(robot_, arm_, perception_, options_.routes, cancel, callbacks.log);
  auto finish = [&](bool success, const std::string& reason, const std::string& message) {
    res.success = success;
    res.failure_reason = success ? "" : reason;
    res.message = message;
    res.route_fallbacks = sensing.fallbacks();
    res.route_planning_time = sensing.routePlanningSeconds();
    res.wall_time = seconds(start);
    return res;
  };

  std::string error;
  if (!perception_.refresh(&error)) return finish(false, "system", error);
  // Every run starts from the start configuration: the views chosen (IK seeded at the arm's joints)
  // and so the run do not depend on where the last one left the arm.
  if (request.start_from_home && !sensing.moveTo(robot_.homeConfiguration(), &error))
    return finish(false, "system", "moving to the start configuration failed: " + error);
  if (request.reset_map && !perception_.reset(&error)) return finish(false, "system", "map reset failed: " + error);
  if (!perception_.setTarget(request.target, &error))
    return finish(false, "system", "setting the target failed: " + error);

  res.pipeline_ran = true;
  const Budget session_time(request.pipeline.time_limit, cancel);
  const RetrievalPipeline pipeline(robot_, grasps_);
  MappedArm mapped(robot_, arm_, perception_);
  ExecutionOptions eo;
  eo.speed_scale = options_.speed_scale;
  eo.cancel = cancel;
  const auto report = [&](const ExecutionProgress& p) {
    if (callbacks.execution)
      callbacks.execution((p.step >= 0 ? "step " + std::to_string(p.step) + " " : std::string()) + stageName(p.stage) +
                          (p.done ? " done" : ""));
  };
  // Moves to the plan's start and executes it (its relocations only when partial); false on failure,
  // with `res` finished.
  const auto execute = [&](const PipelineResult& r) {
    res.executed = true;
    ExecutionOptions options = eo;
    options.relocations_only = r.partial;
    const std::string what = r.partial ? "partial plan" : "planned";
    if (validatePlan(r.plan, options).empty() && !moveToPlanStart(sensing, r.plan, callbacks.execution, &error)) {
      res.execution.failed_stage = ExecutionStage::kTransit;
      res.execution.message = error;
      if (cancel != nullptr && cancel->cancelled()) finish(false, "cancelled", "execution cancelled: " + error);
      else finish(false, "execution_failed", what + " (" + summary(r) + "), moving to the plan's start failed: " + error);
      return false;
    }
    addExecution(executePlan(r.plan, mapped, options, nullptr, report), &res.execution);
    const ExecutionResult& ex = res.execution;
    // A cancel during a motion stops the arm: the path fails rather than being skipped.
    if (ex.cancelled || (cancel != nullptr && cancel->cancelled()))
      finish(false, "cancelled", "execution cancelled: " + ex.message);
    else if (!ex.success)
      finish(false, "execution_failed", what + " (" + summary(r) + "), execution failed: " + ex.message);
    return ex.success && !ex.cancelled && !(cancel != nullptr && cancel->cancelled());
  };

  PipelineResult earlier;  // the rounds whose partial plans were executed, folded together
  for (;;) {
    PipelineOptions po = request.pipeline;
    po.partial_plans = request.execute && res.partial_rounds < options_.max_partial_rounds;
    if (res.partial_rounds > 0) {
      po.time_limit = std::max(0.0, session_time.remaining());
      po.seed += static_cast<uint64_t>(earlier.attempts);  // every planner call of the goal draws anew
    }
    const ProgressCallback progress = [&](const PipelineProgress& p) {
      if (!callbacks.pipeline) return;
      PipelineProgress total = p;
      total.views += earlier.totalViews();
      total.attempts += earlier.attempts;
      total.elapsed = session_time.elapsed();
      callbacks.pipeline(total);
    };
    res.pipeline = pipeline.run(po, sensing, selector, cancel, progress);
    foldEarlierRounds(earlier, &res.pipeline);
    const PipelineResult& r = res.pipeline;
    if (!r.success) return finish(false, pipelineFailureName(r.reason), r.message + " [" + summary(r) + "]");
    if (!r.partial) break;
    if (callbacks.execution)
      callbacks.execution("partial plan " + std::to_string(res.partial_rounds + 1) + ": " +
                          std::to_string(r.plan.steps.size()) + " relocations, then sensing again");
    if (!execute(r)) return res;
    ++res.partial_rounds;
    earlier = r;
  }
  const PipelineResult& r = res.pipeline;
  const std::string rounds =
      res.partial_rounds == 0 ? "" : " (after " + std::to_string(res.partial_rounds) + " partial plans executed)";
  if (!request.execute) return finish(true, "", "planned: " + summary(r));
  if (!execute(r)) return res;
  return finish(true, "",
                "retrieved: " + summary(r) + rounds + ", executed in " + std::to_string(res.execution.steps_done) +
                    " relocations; the gripper holds label " + std::to_string(r.plan.target_label));
}

}  // namespace retrieval_planner
