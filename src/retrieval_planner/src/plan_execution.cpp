#include "retrieval_planner/plan_execution.h"

#include <cmath>

#include "retrieval_core/ur5e_model.h"

namespace retrieval_planner {

namespace {

std::string stepTag(int step) { return step < 0 ? std::string() : "step " + std::to_string(step) + " "; }

// One path of the plan in execution order, with what it is called in messages.
struct PlanPath {
  ExecutionStage stage;
  int step;
  const JointPath* path;
};

std::vector<PlanPath> planPaths(const PlanResult& plan, bool relocations_only) {
  std::vector<PlanPath> out;
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const int s = static_cast<int>(i);
    out.push_back({ExecutionStage::kPick, s, &plan.steps[i].pick_path});
    out.push_back({ExecutionStage::kPlace, s, &plan.steps[i].place_path});
    out.push_back({ExecutionStage::kRetreat, s, &plan.steps[i].retreat_path});
  }
  if (relocations_only) return out;
  out.push_back({ExecutionStage::kTargetReach, -1, &plan.target_reach});
  out.push_back({ExecutionStage::kTargetRetrieve, -1, &plan.target_retrieve});
  return out;
}

std::string pathName(const PlanPath& p) { return stepTag(p.step) + stageName(p.stage) + " path"; }

}  // namespace

double pathLength(const JointPath& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

const JointVector& ur5eMaxVelocity() {
  static const JointVector v = retrieval_core::UR5eModel().limits().max_velocity;
  return v;
}

const char* stageName(ExecutionStage stage) {
  switch (stage) {
    case ExecutionStage::kNone:
      return "none";
    case ExecutionStage::kValidate:
      return "validate";
    case ExecutionStage::kTransit:
      return "transit";
    case ExecutionStage::kPick:
      return "pick";
    case ExecutionStage::kGrasp:
      return "grasp";
    case ExecutionStage::kPlace:
      return "place";
    case ExecutionStage::kRelease:
      return "release";
    case ExecutionStage::kRetreat:
      return "retreat";
    case ExecutionStage::kTargetReach:
      return "target reach";
    case ExecutionStage::kTargetGrasp:
      return "target grasp";
    case ExecutionStage::kTargetRetrieve:
      return "target retrieve";
  }
  return "unknown";
}

std::string validatePlan(const PlanResult& plan, const ExecutionOptions& options) {
  if (!plan.success)
    return "the plan did not succeed (" + std::string(failureName(plan.reason)) + ": " + plan.message + ")";
  if (plan.target_label <= 0)
    return "the plan names no target (target_label " + std::to_string(plan.target_label) + ")";
  for (size_t i = 0; i < plan.steps.size(); ++i)
    if (plan.steps[i].label <= 0)
      return stepTag(static_cast<int>(i)) + "grasps label " + std::to_string(plan.steps[i].label) + " (labels are > 0)";
  if (options.relocations_only && plan.steps.empty()) return "relocations only, but the plan has no step";
  const JointPath* previous = nullptr;
  for (const PlanPath& p : planPaths(plan, options.relocations_only)) {
    if (p.path->empty()) return pathName(p) + " is empty";
    for (size_t w = 0; w < p.path->size(); ++w)
      if (!(*p.path)[w].allFinite()) return pathName(p) + ": waypoint " + std::to_string(w) + " is not finite";
    if (previous != nullptr) {
      const double gap = (p.path->front() - previous->back()).cwiseAbs().maxCoeff();
      if (!(gap <= options.join_tolerance))
        return pathName(p) + " starts " + std::to_string(gap) + " rad from where the previous path ends";
    }
    previous = p.path;
  }
  return "";
}

ExecutionResult executePlan(const PlanResult& plan, ArmBackend& arm, const ExecutionOptions& options,
                            const MotionPlanner* transit, const ExecutionProgressCallback& progress) {
  ExecutionResult result;
  auto fail = [&](ExecutionStage stage, int step, const std::string& why) {
    result.failed_stage = stage;
    result.failed_step = step;
    result.message = why;
    return result;
  };
  if (const std::string invalid = validatePlan(plan, options); !invalid.empty())
    return fail(ExecutionStage::kValidate, -1, "invalid plan, nothing moved: " + invalid);
  if (!(options.speed_scale > 0.0 && options.speed_scale <= 1.0))
    return fail(ExecutionStage::kValidate, -1, "speed_scale must be in (0, 1], nothing moved");

  auto report = [&](ExecutionStage stage, int step, bool done) {
    if (progress) progress({stage, step, plan.steps.size(), done});
  };
  auto cancelled = [&](ExecutionStage stage, int step) {
    if (options.cancel == nullptr || !options.cancel->cancelled()) return false;
    result.cancelled = true;
    fail(stage, step, "cancelled before " + stepTag(step) + stageName(stage));
    return true;
  };
  // Each action: poll the cancel, report, run, account; false when the run stops here.
  auto move = [&](ExecutionStage stage, int step, const JointPath& path) {
    if (cancelled(stage, step)) return false;
    report(stage, step, false);
    std::string error;
    if (!arm.executePath(path, &error)) {
      fail(
          stage, step,
          stepTag(step) + stageName(stage) + " path (" + std::to_string(path.size()) + " waypoints) refused: " + error);
      return false;
    }
    ++result.actions_done;
    result.path_length += pathLength(path);
    result.execution_time += timeParameterize(path, options.max_velocity, options.speed_scale).duration();
    report(stage, step, true);
    return true;
  };
  auto gripper = [&](ExecutionStage stage, int step, int label) {  // label 0: release
    if (cancelled(stage, step)) return false;
    report(stage, step, false);
    std::string error;
    const bool ok = stage == ExecutionStage::kRelease ? arm.release(nullptr, &error) : arm.grasp(label, &error);
    if (!ok) {
      fail(stage, step,
           stepTag(step) + stageName(stage) + (label > 0 ? " of label " + std::to_string(label) : std::string()) +
               " failed: " + error);
      return false;
    }
    ++result.actions_done;
    result.execution_time += options.gripper_time;
    report(stage, step, true);
    return true;
  };

  const JointPath& first = plan.steps.empty() ? plan.target_reach : plan.steps.front().pick_path;
  const JointVector start = arm.joints();
  if (!start.allFinite()) return fail(ExecutionStage::kTransit, -1, "the arm reports non-finite joints");
  const double off = (first.front() - start).cwiseAbs().maxCoeff();
  if (off > options.start_tolerance) {
    if (transit == nullptr)
      return fail(
          ExecutionStage::kTransit, -1,
          "the arm stands " + std::to_string(off) + " rad from the plan's start and no transit planner was given");
    if (cancelled(ExecutionStage::kTransit, -1)) return result;
    const auto path = transit->connect(start, first.front(), nullptr, Budget(options.transit_time, options.cancel));
    if (!path)
      return fail(ExecutionStage::kTransit, -1,
                  "no transit from the arm's joints to the plan's start found in " +
                      std::to_string(options.transit_time) + " s");
    if (!move(ExecutionStage::kTransit, -1, *path)) return result;
  }

  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& st = plan.steps[i];
    const int s = static_cast<int>(i);
    if (!move(ExecutionStage::kPick, s, st.pick_path) || !gripper(ExecutionStage::kGrasp, s, st.label) ||
        !move(ExecutionStage::kPlace, s, st.place_path) || !gripper(ExecutionStage::kRelease, s, 0) ||
        !move(ExecutionStage::kRetreat, s, st.retreat_path))
      return result;
    ++result.steps_done;
  }
  if (options.relocations_only) {
    result.success = true;
    return result;
  }
  if (!move(ExecutionStage::kTargetReach, -1, plan.target_reach) ||
      !gripper(ExecutionStage::kTargetGrasp, -1, plan.target_label) ||
      !move(ExecutionStage::kTargetRetrieve, -1, plan.target_retrieve))
    return result;
  result.success = true;
  return result;
}

}  // namespace retrieval_planner
