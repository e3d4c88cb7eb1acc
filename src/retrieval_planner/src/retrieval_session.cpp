#include "retrieval_planner/retrieval_session.h"

namespace retrieval_planner {

namespace {

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// The arm as execution drives it: each grasp and release followed by the matching map update, so
// that the map follows the rearrangement. A grasp whose map update is refused is undone.
class MappedArm : public ArmBackend {
 public:
  MappedArm(ArmBackend& arm, retrieval_core::PerceptionBackend& perception) : arm_(arm), perception_(perception) {}

  JointVector joints() const override { return arm_.joints(); }
  bool executePath(const JointPath& path, std::string* error) override { return arm_.executePath(path, error); }

  bool grasp(int label, std::string* error) override {
    if (held_ != 0) {
      *error = "the gripper already holds label " + std::to_string(held_);
      return false;
    }
    if (!arm_.grasp(label, error)) return false;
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
    if (placed != nullptr) *placed = at;
    if (!perception_.objectPlaced(label, at, error)) {
      *error = "released, but the map update failed: " + *error;
      return false;
    }
    return true;
  }

 private:
  ArmBackend& arm_;
  retrieval_core::PerceptionBackend& perception_;
  int held_ = 0;  // label in the gripper, 0 = none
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

}  // namespace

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
  res.pipeline =
      RetrievalPipeline(robot_, grasps_).run(request.pipeline, sensing, selector, cancel, callbacks.pipeline);
  const PipelineResult& r = res.pipeline;
  if (!r.success) return finish(false, pipelineFailureName(r.reason), r.message + " [" + summary(r) + "]");
  if (!request.execute) return finish(true, "", "planned: " + summary(r));

  res.executed = true;
  ExecutionOptions eo;
  eo.speed_scale = options_.speed_scale;
  eo.cancel = cancel;
  if (validatePlan(r.plan, eo).empty() && !moveToPlanStart(sensing, r.plan, callbacks.execution, &error)) {
    res.execution.failed_stage = ExecutionStage::kTransit;
    res.execution.message = error;
    if (cancel != nullptr && cancel->cancelled()) return finish(false, "cancelled", "execution cancelled: " + error);
    return finish(false, "execution_failed", "planned (" + summary(r) + "), moving to the plan's start failed: " + error);
  }
  MappedArm mapped(arm_, perception_);
  const auto report = [&](const ExecutionProgress& p) {
    if (callbacks.execution)
      callbacks.execution((p.step >= 0 ? "step " + std::to_string(p.step) + " " : std::string()) + stageName(p.stage) +
                          (p.done ? " done" : ""));
  };
  res.execution = executePlan(r.plan, mapped, eo, nullptr, report);
  const ExecutionResult& ex = res.execution;
  // A cancel during a motion stops the arm: the path fails rather than being skipped.
  if (ex.cancelled || (cancel != nullptr && cancel->cancelled()))
    return finish(false, "cancelled", "execution cancelled: " + ex.message);
  if (!ex.success)
    return finish(false, "execution_failed", "planned (" + summary(r) + "), execution failed: " + ex.message);
  return finish(true, "",
                "retrieved: " + summary(r) + ", executed in " + std::to_string(ex.steps_done) +
                    " relocations; the gripper holds label " + std::to_string(r.plan.target_label));
}

}  // namespace retrieval_planner
