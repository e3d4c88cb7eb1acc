#include "retrieval_planner/pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "retrieval_planner/baselines.h"
#include "retrieval_planner/collision_world.h"
#include "retrieval_planner/partial_plan.h"

namespace retrieval_planner {

using retrieval_core::CellState;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;
using viewpoint_selection::SensingBackend;
using viewpoint_selection::SensingResult;
using viewpoint_selection::ViewpointSource;

namespace {

const SensingVariant kVariants[] = {SensingVariant::kMas, SensingVariant::kIasFas, SensingVariant::kIasSas,
                                    SensingVariant::kDias, SensingVariant::kIas};

// Step 6's outcome: the plan made with the unobservable needed cells assumed free.
struct AssumedFreePlan {
  PlanResult plan;
  size_t cells = 0;         // the cells assumed free
  size_t views_before = 0;  // captures of the run when it was made
  size_t runnable = 0;      // its leading relocations that meet no unknown space of the map
  bool whole = false;       // every relocation and the target's paths meet none
  std::string why_not;      // when neither: what the message of the failure adds
  bool usable() const { return whole || runnable > 0; }
};

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The unknown cells of V_target and of the blockers' pick volumes: what SAS looks at, and FAS first
// while a checked motion meets them (then the precheck or a pick fails and no place can help).
VoxelSet requiredUnknown(const ReachabilityResult& reach) {
  VoxelSet cells = reach.target.unobserved;
  for (const auto& pick : reach.picks)
    if (pick) cells = cells.unionWith(pick->unobserved);
  return cells;
}

// Whether unknown space still meets a motion the planner will check: the target's reach and
// retreat (its precheck) or a blocker's pick. Once none does, the swept volumes' other unknown cells
// (in the one-cell margin round each volume, or beside a path rather than on it) cannot change the
// plan: f_orp ignores unknown space, and the planner would not test them.
bool pathsMeetUnknown(const retrieval_core::UR5eModel& robot, const WorldModel& map, const ReachabilityResult& reach) {
  CollisionWorld static_obstacles(robot, map);
  static_obstacles.setAllEnabled(false);  // walls, unknown space and unexplained cells only
  if (!static_obstacles.pathValid(reach.target.reach, &reach.target.held)) return true;
  for (const auto& pick : reach.picks)
    if (pick && !static_obstacles.pathValid(pick->reach, &pick->held)) return true;
  return false;
}

// f_orp once more with unknown space as an obstacle: its result when the target and the blockers'
// picks have paths that keep out of unknown space (then nothing left unseen can refuse them), none
// otherwise.
std::optional<ReachabilityResult> reachAroundUnknown(const retrieval_core::UR5eModel& robot, const WorldModel& map,
                                                     const GraspGenerator& grasps, ReachabilityOptions options,
                                                     const Budget& budget) {
  options.unobserved_blocks_paths = true;
  ReachabilityResult clear = planReachability(robot, map, grasps, options, budget);
  if (!clear.ok || pathsMeetUnknown(robot, map, clear)) return std::nullopt;
  return clear;
}

// The backend as the pipeline uses it: refuses captures once the run must stop (so that the
// sensing loops end promptly on cancel and at the time limit), records every capture under the
// current stage, keeps the time spent capturing (not robot computation), and reports progress.
class MeteredBackend : public SensingBackend {
 public:
  MeteredBackend(SensingBackend& inner, const Budget& run, const ProgressCallback& progress, PipelineResult* result)
      : inner_(inner), run_(run), progress_(progress), result_(result) {}

  bool moveAndCapture(const viewpoint_selection::Viewpoint& v, std::string* error) override {
    unreachable_ = false;
    if (run_.stopRequested()) {
      *error = run_.cancelled() ? "cancelled" : "time limit reached";
      return false;
    }
    VoxelSet needed = inner_.map().cellsInState(CellState::kUnobserved, needed_);
    const Clock::time_point t = Clock::now();
    const bool ok = inner_.moveAndCapture(v, error);
    capture_seconds_ += seconds(t);
    unreachable_ = !ok && inner_.lastViewUnreachable() && !run_.stopRequested();
    if (ok) {
      TakenView taken;
      taken.stage = stage_;
      taken.view = v;
      taken.needed_uncovered = static_cast<int>(needed.size() - unobservedNeeded());
      taken.needed = std::move(needed);
      result_->views.push_back(std::move(taken));
      report();
    }
    return ok;
  }
  const WorldModel& map() const override { return inner_.map(); }
  retrieval_core::JointVector currentJoints() const override { return inner_.currentJoints(); }
  bool targetDetected() const override { return inner_.targetDetected(); }
  bool lastViewUnreachable() const override { return unreachable_; }

  void enter(Stage stage) {
    stage_ = stage;
    report();
  }
  // The cells the plan needs observed, by the latest f_orp: each view is credited with those it observes.
  void watch(const ReachabilityResult& reach) { needed_ = requiredUnknown(reach); }
  size_t unobservedNeeded() const { return inner_.map().cellsInState(CellState::kUnobserved, needed_).size(); }
  // Wall clock spent outside the robot's own computation.
  double idleSeconds() const { return capture_seconds_ + callback_seconds_; }

 private:
  void report() {
    if (!progress_) return;
    const Clock::time_point t = Clock::now();
    PipelineProgress p;
    p.stage = stage_;
    p.views = static_cast<int>(result_->views.size());
    p.coverage = inner_.map().coverage();
    p.attempts = result_->attempts;
    p.elapsed = run_.elapsed();
    p.run = result_;
    progress_(p);
    callback_seconds_ += seconds(t);
  }

  SensingBackend& inner_;
  const Budget& run_;
  const ProgressCallback& progress_;
  PipelineResult* result_;  // views are recorded here; attempts read from it
  Stage stage_ = Stage::kIas;
  VoxelSet needed_;
  bool unreachable_ = false;
  double capture_seconds_ = 0.0, callback_seconds_ = 0.0;
};

Budget callBudget(double call_budget, const Budget& run) {
  return Budget(std::max(0.0, std::min(call_budget, run.remaining())), run.token());
}

// The pipeline's failure for an f_orp failure.
PipelineFailure pipelineFailureOf(ReachFailure f) {
  switch (f) {
    case ReachFailure::kUngraspable: return PipelineFailure::kTargetUngraspable;
    case ReachFailure::kOutOfReach: return PipelineFailure::kTargetOutOfReach;
    case ReachFailure::kBlockedByUnpickable: return PipelineFailure::kBlockedByUnpickable;
    default: return PipelineFailure::kNoTargetPath;
  }
}

// The unobserved cells around the objects an f_orp failure is about (the target, or the
// unpickable objects in its way): their footprint's bounding square grown by `margin`, from the
// floor to `margin` above their top. Sensing them tells their true size before it is judged.
VoxelSet surroundingsUnknown(const WorldModel& map, const ReachabilityResult& reach, double margin) {
  std::vector<int> objects = reach.unpickable;
  if (reach.failure != ReachFailure::kBlockedByUnpickable) objects = {targetIndex(map)};
  VoxelSet cells;
  const auto& grid = map.grid();
  for (int i : objects) {
    if (i < 0 || i >= static_cast<int>(map.objects.size())) continue;
    const retrieval_core::SceneObject& o = map.objects[i].model;
    const double r = o.footprintRadius() + margin;
    std::vector<uint32_t> box;
    for (uint32_t c = 0; c < grid.size(); ++c) {
      const Eigen::Vector3d p = grid.centre(c);
      if (std::abs(p.x() - o.pose.x) <= r && std::abs(p.y() - o.pose.y) <= r && p.z() <= o.height() + margin &&
          map.state(c) == CellState::kUnobserved)
        box.push_back(c);
    }
    cells = cells.unionWith(VoxelSet(std::move(box)));
  }
  return cells;
}

}  // namespace

const char* variantName(SensingVariant variant) {
  switch (variant) {
    case SensingVariant::kMas: return "mas";
    case SensingVariant::kIasFas: return "ias_fas";
    case SensingVariant::kIasSas: return "ias_sas";
    case SensingVariant::kDias: return "dias";
    case SensingVariant::kIas: return "ias";
  }
  return "unknown";
}

bool parseVariant(const std::string& name, SensingVariant* variant) {
  for (SensingVariant v : kVariants)
    if (name == variantName(v)) {
      *variant = v;
      return true;
    }
  return false;
}

const std::vector<std::string>& variantNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (SensingVariant v : kVariants) n.push_back(variantName(v));
    return n;
  }();
  return names;
}

bool usesSas(SensingVariant v) { return v == SensingVariant::kMas || v == SensingVariant::kIasSas; }
bool usesFas(SensingVariant v) { return v == SensingVariant::kMas || v == SensingVariant::kIasFas; }

const std::vector<std::string>& pipelinePlannerNames() {
  static const std::vector<std::string> names{"or_mcts", "ss_mcts", "tsad", "wtl"};
  return names;
}

const char* pipelineFailureName(PipelineFailure reason) {
  switch (reason) {
    case PipelineFailure::kNone: return "none";
    case PipelineFailure::kInvalidInput: return "invalid_input";
    case PipelineFailure::kTargetNotFound: return "target_not_found";
    case PipelineFailure::kTargetUngraspable: return "target_ungraspable";
    case PipelineFailure::kTargetOutOfReach: return "target_out_of_reach";
    case PipelineFailure::kNoTargetPath: return "no_target_path";
    case PipelineFailure::kBlockedByUnpickable: return "blocked_by_unpickable";
    case PipelineFailure::kPlanningFailed: return "planning_failed";
    case PipelineFailure::kSceneExhausted: return "scene_exhausted";
    case PipelineFailure::kTimeLimit: return "time_limit";
    case PipelineFailure::kCancelled: return "cancelled";
  }
  return "unknown";
}

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::kIas: return "ias";
    case Stage::kDias: return "dias";
    case Stage::kReachability: return "reachability";
    case Stage::kSas: return "sas";
    case Stage::kPlanning: return "planning";
    case Stage::kFas: return "fas";
    case Stage::kDone: return "done";
  }
  return "unknown";
}

std::string PipelineOptions::validate() const {
  if (std::find(std::begin(kVariants), std::end(kVariants), variant) == std::end(kVariants))
    return "unknown sensing variant (one of " + joined(variantNames()) + ")";
  const auto& planners = pipelinePlannerNames();
  if (std::find(planners.begin(), planners.end(), planner) == planners.end())
    return "unknown planner '" + planner + "' (one of " + joined(planners) + ")";
  if (!(call_budget > 0.0) || !std::isfinite(call_budget)) return "call_budget must be a positive number of seconds";
  if (!(time_limit >= 0.0)) return "time_limit must be a number of seconds >= 0";
  if (max_sas_views < 0) return "max_sas_views must be >= 0";
  if (max_tree_nodes < 100 || max_tree_nodes > 10000000) return "max_tree_nodes must be in [100, 10000000]";
  if (max_confirm_rounds < 0) return "max_confirm_rounds must be >= 0";
  if (sensing.max_views < 1) return "sensing.max_views must be >= 1";
  if (sensing.view_retries < 0) return "sensing.view_retries must be >= 0";
  if (!(sensing.coverage_goal > 0.0 && sensing.coverage_goal <= 1.0)) return "sensing.coverage_goal must be in (0, 1]";
  if (!(sensing.glimpse_margin >= 0.0 && std::isfinite(sensing.glimpse_margin)))
    return "sensing.glimpse_margin must be a distance >= 0";
  return "";
}

ReachabilityResult sweptVolumeSensing(const retrieval_core::UR5eModel& robot, const GraspGenerator& grasps,
                                      ViewpointSource& selector, SensingBackend& backend,
                                      const viewpoint_selection::SensingParams& sensing,
                                      const ReachabilityOptions& reachability, int max_views, double call_budget,
                                      const Budget& run, int* views,
                                      const std::function<void(const ReachabilityResult&)>& on_forp) {
  auto forp = [&] {
    ReachabilityResult r = planReachability(robot, backend.map(), grasps, reachability, callBudget(call_budget, run));
    if (on_forp) on_forp(r);
    return r;
  };
  // One view at a time, each chosen for all the needed cells together, and f_orp after each: a
  // view changes which cells are needed (a pocket it shrinks below an object's volume drops out,
  // f_orp may choose another grasp), so the next view is chosen for what is needed then.
  viewpoint_selection::SensingParams one_view = sensing;
  one_view.max_views = 1;
  ReachabilityResult reach = forp();
  size_t last_needed = SIZE_MAX;
  // Views look at the swept volumes of the smallest one (the paper's SAS). Before each, f_orp once
  // more with unknown space as an obstacle: when the target and the blockers' picks have paths that
  // keep out of it, nothing left unseen can refuse them, and SAS ends with those rather than chase
  // the leftovers of the volumes, which each view sees only a little of (the gap beside an object is
  // seen from nowhere while the object stands). Before the first view too: what IAS saw may already
  // hold such paths (benchmark: 3.74 -> 3.66 views per MAS success, the same scenes retrieved).
  for (int taken = 0; taken < max_views && reach.ok && !run.stopRequested(); ++taken) {
    const VoxelSet needed = requiredUnknown(reach);
    if (needed.empty() || needed.size() >= last_needed || !pathsMeetUnknown(robot, backend.map(), reach)) break;
    if (auto clear = reachAroundUnknown(robot, backend.map(), grasps, reachability, callBudget(call_budget, run))) {
      if (on_forp) on_forp(*clear);
      return std::move(*clear);
    }
    last_needed = needed.size();
    const SensingResult sensed = viewpoint_selection::regionSensing(selector, backend, needed, one_view);
    if (views != nullptr) *views += static_cast<int>(sensed.views.size());
    if (sensed.views.empty()) break;  // the map is unchanged: f_orp would say the same
    reach = forp();
  }
  return reach;
}

RetrievalPipeline::RetrievalPipeline(const retrieval_core::UR5eModel& robot, const GraspGenerator& grasps)
    : robot_(robot), grasps_(grasps) {}

PipelineResult RetrievalPipeline::run(const PipelineOptions& requested, SensingBackend& backend,
                                      ViewpointSource& selector, const CancelToken* cancel,
                                      const ProgressCallback& progress) const {
  const Clock::time_point start = Clock::now();
  // f_orp, the planner and FAS share the run's sweeps (none is made twice; the cache ends with the
  // run, so a long-running server holds none between goals).
  PipelineOptions options = requested;
  const auto sweeps = std::make_shared<SweepCache>();
  if (!options.reachability.sweep_cache) options.reachability.sweep_cache = sweeps;
  if (!options.search.sweep_cache) options.search.sweep_cache = sweeps;
  PipelineResult res;
  if (const std::string error = options.validate(); !error.empty()) {
    res.reason = PipelineFailure::kInvalidInput;
    res.message = error;
    res.map = backend.map();
    res.coverage = backend.map().coverage();
    return res;
  }
  seedMotionPlanning(options.seed);  // a run's RRTConnect calls draw the same whatever ran before
  const Budget total(options.time_limit, cancel);
  MeteredBackend metered(backend, total, progress, &res);

  auto finish = [&](PipelineFailure reason, const std::string& message) -> PipelineResult {
    res.success = reason == PipelineFailure::kNone;
    res.reason = reason;
    res.message = message;
    for (const TakenView& v : res.views) {
      if (v.stage == Stage::kSas) ++res.sas_views;
      else if (v.stage == Stage::kFas) ++res.fas_views;
      else ++res.ias_views;
    }
    res.coverage = backend.map().coverage();
    if (res.success) {
      res.objects_moved = res.plan.objects_moved;
      res.distance = res.plan.distance;
    }
    metered.enter(Stage::kDone);
    res.wall_time = seconds(start);
    res.planning_time = std::max(0.0, res.wall_time - metered.idleSeconds());
    return std::move(res);
  };
  auto stopped = [&](const std::string& where) {
    return finish(total.cancelled() ? PipelineFailure::kCancelled : PipelineFailure::kTimeLimit,
                  std::string(total.cancelled() ? "cancelled" : "time limit reached") + " during " + where);
  };
  if (total.stopRequested()) {
    res.map = backend.map();
    return stopped("start");
  }

  // 1. IAS (or DIAS): until the target is detected (DIAS: to the coverage goal).
  const bool dense = options.variant == SensingVariant::kDias;
  metered.enter(dense ? Stage::kDias : Stage::kIas);
  const SensingResult initial = dense ? viewpoint_selection::runDIAS(selector, metered, options.sensing)
                                      : viewpoint_selection::runIAS(selector, metered, options.sensing);
  if (total.stopRequested()) {
    res.map = backend.map();
    return stopped(stageName(dense ? Stage::kDias : Stage::kIas));
  }
  if (!backend.targetDetected()) {
    res.map = backend.map();
    return finish(PipelineFailure::kTargetNotFound,
                  std::string(dense ? "DIAS" : "IAS") + " ended without detecting the target (" +
                      viewpoint_selection::stopReasonName(initial.reason) + ": " + initial.message + ")");
  }

  // 6. The planner with the needed unknown cells of the snapshot assumed free; its leading
  // relocations that meet no unknown space of the map as it is now can run before anything more is
  // sensed.
  auto planAssumingFree = [&](int attempt) {
    AssumedFreePlan out;
    const WorldModel now = backend.map();
    const VoxelSet assumed = res.map.cellsInState(CellState::kUnobserved, requiredUnknown(res.reachability));
    out.cells = assumed.size();
    out.views_before = res.views.size();
    // A view since the snapshot that found another object: the snapshot's plan may not know it.
    if (assumed.empty() || now.objects.size() != res.map.objects.size()) return out;
    metered.enter(Stage::kPlanning);
    const WorldModel hopeful_map = assumedFree(res.map, assumed);
    const SearchProblem hopeful(robot_, hopeful_map, res.reachability, grasps_, options.search);
    const Clock::time_point hopeful_start = Clock::now();
    out.plan = makePlanner(options.planner, true, options.max_tree_nodes)
                   ->plan(hopeful, callBudget(options.call_budget, total),
                          options.seed + static_cast<uint64_t>(attempt) + 1);
    res.call_times.push_back(seconds(hopeful_start));
    ++res.attempts;
    const std::string with = "; with " + std::to_string(out.cells) + " unknown cells assumed free";
    if (!out.plan.success) {
      out.why_not = with + " too (" + failureName(out.plan.reason) + ": " + out.plan.message + ")";
      return out;
    }
    out.runnable = leadingStepsValid(robot_, now, hopeful, out.plan);
    out.whole = out.runnable == out.plan.steps.size() && targetPathsValid(robot_, now, hopeful, out.plan);
    if (!out.usable()) out.why_not = with + ", the plan's first relocation meets them";
    return out;
  };
  auto finishAssumedFree = [&](AssumedFreePlan made) {
    const std::string cells = std::to_string(made.cells);
    if (made.whole) {
      res.plan = std::move(made.plan);  // nothing it does meets an assumed cell: a plan like any other
      return finish(PipelineFailure::kNone, "plan found at attempt " + std::to_string(res.attempts) + " (" + cells +
                                                " unknown cells assumed free, none met): " +
                                                std::to_string(res.plan.objects_moved) + " objects moved");
    }
    const size_t planned = made.plan.steps.size();
    keepLeadingSteps(made.runnable, &made.plan);
    res.plan = std::move(made.plan);
    res.partial = true;
    return finish(PipelineFailure::kNone, "partial plan: " + std::to_string(made.runnable) + " of " +
                                              std::to_string(planned) + " relocations meet no unknown space (" + cells +
                                              " cells no view observes assumed free); sense again after them");
  };

  std::vector<VoxelSet> futile;  // FAS clusters whose sensing uncovered nothing (map unchanged there)
  // A FAS round takes one view, for the best region it can uncover anything of, then plans again.
  viewpoint_selection::SensingParams fas_view = options.sensing;
  fas_view.max_views = 1;
  for (int attempt = 0;; ++attempt) {
    // 2.-3. f_orp, with SAS around it for the variants that have it.
    if (usesSas(options.variant)) {
      metered.enter(Stage::kSas);
      res.reachability = sweptVolumeSensing(robot_, grasps_, selector, metered, options.sensing, options.reachability,
                                            options.max_sas_views, options.call_budget, total, nullptr,
                                            [&](const ReachabilityResult& r) { metered.watch(r); });
    } else {
      metered.enter(Stage::kReachability);
      res.reachability = planReachability(robot_, backend.map(), grasps_, options.reachability,
                                          callBudget(options.call_budget, total));
      // As SAS does before each view: paths that keep out of what is still unseen, when the map
      // holds some, are paths no unknown cell can refuse, so the planner's precheck passes and
      // FAS need not sense what the first paths met.
      if (res.reachability.ok && pathsMeetUnknown(robot_, backend.map(), res.reachability))
        if (auto clear = reachAroundUnknown(robot_, backend.map(), grasps_, options.reachability,
                                            callBudget(options.call_budget, total)))
          res.reachability = std::move(*clear);
      metered.watch(res.reachability);
    }
    // An f_orp failure counts once the objects it names are seen well: sense them up close first.
    for (int round = 0; round < options.max_confirm_rounds && !res.reachability.ok && !total.stopRequested() &&
                        res.reachability.failure != ReachFailure::kStopped;
         ++round) {
      const VoxelSet around = surroundingsUnknown(backend.map(), res.reachability, 0.05);
      if (around.empty()) break;
      metered.enter(usesSas(options.variant) ? Stage::kSas : Stage::kReachability);
      if (viewpoint_selection::regionSensing(selector, metered, around, options.sensing).views.empty()) break;
      res.reachability = planReachability(robot_, backend.map(), grasps_, options.reachability,
                                          callBudget(options.call_budget, total));
      metered.watch(res.reachability);
    }
    res.map = backend.map();  // the snapshot the planner searches (the backend's map may change later)
    if (total.stopRequested()) return stopped(stageName(usesSas(options.variant) ? Stage::kSas : Stage::kReachability));
    if (!res.reachability.ok)
      return finish(pipelineFailureOf(res.reachability.failure), "f_orp: " + res.reachability.message);

    // 4. The planner.
    metered.enter(Stage::kPlanning);
    res.needed_unknown_at_plan = static_cast<int>(metered.unobservedNeeded());
    const Clock::time_point call_start = Clock::now();
    const SearchProblem problem(robot_, res.map, res.reachability, grasps_, options.search);
    const std::unique_ptr<RetrievalPlanner> planner = makePlanner(options.planner, true, options.max_tree_nodes);
    res.plan = planner->plan(problem, callBudget(options.call_budget, total), options.seed + static_cast<uint64_t>(attempt));
    res.call_times.push_back(seconds(call_start));
    ++res.attempts;
    if (res.plan.success)
      return finish(PipelineFailure::kNone, "plan found at attempt " + std::to_string(res.attempts) + ": " +
                                                std::to_string(res.plan.objects_moved) + " objects moved");
    if (total.stopRequested()) return stopped("planning");
    const std::string failed = std::string(failureName(res.plan.reason)) + ": " + res.plan.message;
    if (!usesFas(options.variant)) return finish(PipelineFailure::kPlanningFailed, "planner failed (" + failed + ")");

    // 5. FAS: rank the unobserved clusters for the failed tree's most promising node.
    metered.enter(Stage::kFas);
    SearchState state = problem.initial();
    if (const auto* mcts = dynamic_cast<const OrMcts*>(planner.get()); mcts != nullptr && !mcts->tree().empty())
      state = mcts->tree()[mcts->mostPromising()].state;
    std::vector<UnobservedCluster> clusters =
        rankClusters(robot_, problem, state, grasps_, options.fas, callBudget(options.call_budget, total));
    if (total.stopRequested()) return stopped("FAS ranking");
    res.fas_clusters = clusters;
    // The regions to sense, in order: the unknown cells of V_target and of the needed picks while
    // a checked motion meets them (then no opened place can help: the paper's FAS weighs the
    // complete robot motion), all together first (a view that sees two volumes is worth two), then
    // each cluster holding some of them alone (the view best for all may see none of them, where a
    // view aimed at one cluster does); then the other clusters as ranked.
    const VoxelSet required =
        pathsMeetUnknown(robot_, res.map, res.reachability) ? requiredUnknown(res.reachability) : VoxelSet();
    std::vector<VoxelSet> needed_regions, others;
    if (!required.empty()) needed_regions.push_back(required);
    for (UnobservedCluster& c : clusters)
      (c.cells.intersects(required) ? needed_regions : others).push_back(std::move(c.cells));
    const size_t region_count = needed_regions.size() + others.size();  // for the message, as ranked
    // One view for the first region of `regions` a view uncovers something of; false when none.
    auto senseFirstUseful = [&](const std::vector<VoxelSet>& regions) {
      for (const VoxelSet& region : regions) {
        if (total.stopRequested()) return false;
        if (std::find(futile.begin(), futile.end(), region) != futile.end()) continue;
        const size_t before = backend.map().cellsInState(CellState::kUnobserved, region).size();
        viewpoint_selection::regionSensing(selector, metered, region, fas_view);
        if (backend.map().cellsInState(CellState::kUnobserved, region).size() < before) return true;
        futile.push_back(region);
      }
      return false;
    };
    bool uncovered = senseFirstUseful(needed_regions);
    if (total.stopRequested()) return stopped("FAS sensing");
    // The needed cells no view uncovers block every plan while the objects stand where they are, so
    // views of other clusters cannot make the next attempt succeed: move the blockers first (step
    // 6), and sense the other clusters only when the planner finds no such first relocation.
    std::optional<AssumedFreePlan> assumed_free;
    if (!uncovered && options.partial_plans && !required.empty()) {
      assumed_free = planAssumingFree(attempt);
      if (total.stopRequested()) return stopped("planning with unknown cells assumed free");
      if (assumed_free->usable()) return finishAssumedFree(std::move(*assumed_free));
      metered.enter(Stage::kFas);
    }
    if (!uncovered) uncovered = senseFirstUseful(others);
    if (total.stopRequested()) return stopped("FAS sensing");
    if (uncovered) continue;
    const std::string exhausted = "planner failed (" + failed + ") and FAS can uncover nothing more (" +
                                  std::to_string(region_count) + " unobserved regions, after " +
                                  std::to_string(res.attempts) + " attempts)";
    if (!options.partial_plans) return finish(PipelineFailure::kSceneExhausted, exhausted);
    if (!assumed_free || assumed_free->views_before != res.views.size()) {  // the map has changed since
      assumed_free = planAssumingFree(attempt);
      if (total.stopRequested()) return stopped("planning with unknown cells assumed free");
    }
    if (assumed_free->usable()) return finishAssumedFree(std::move(*assumed_free));
    return finish(PipelineFailure::kSceneExhausted, exhausted + assumed_free->why_not);
  }
}

}  // namespace retrieval_planner
