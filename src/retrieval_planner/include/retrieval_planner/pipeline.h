// RetrievalPipeline: the paper's Algorithm 1 (OR-MCTS via MAS), written once against the sensing
// port (viewpoint_selection::SensingBackend: move + capture + fuse, the fused map) and the
// viewpoint selector. ROS-free: the benchmark and tests bind the backend to the simulator and
// fusion cores in-process, the action server to the driver and fusion nodes.
//
//   1. IAS (coverage views until the target is detected), or DIAS (views to 95 % coverage);
//   2. f_orp on the map (its paths may cross unknown space: what they cross is what SAS and FAS
//      sense), once more with unknown space as an obstacle when they do: paths that keep out of it
//      are taken, since nothing unseen can refuse them; when f_orp finds no way to retrieve the
//      target, the objects it names (the target, or the unpickable objects in every path) are
//      sensed up close and f_orp runs again, before the failure (target_ungraspable,
//      target_out_of_reach, no_target_path, blocked_by_unpickable) is final;
//   3. SAS (mas, ias_sas): one view for all the unknown cells of V_target and of the blockers'
//      pick volumes together, f_orp again, while those cells shrink and unknown space still meets
//      the target's motion or a pick (the motions the planner tests; at most max_sas_views);
//   4. the planner, with a per-call budget;
//   5. on failure, FAS (mas, ias_fas): the failed tree's most promising node (the root state for
//      planners without a tree), its unobserved clusters ranked (rankClusters), one view for the
//      best region a view can still uncover (first the unknown cells of V_target and of the needed
//      picks while a checked motion meets them, all together, then each cluster holding some of them
//      alone; then the other clusters as ranked); then 2.-4. again. The run fails when no region
//      can be uncovered any more (the scene is observed as far as it can be), at the time limit,
//      or on cancel;
//   6. with partial_plans, before that failure: the planner once more on the map with the unknown
//      cells of V_target and of the needed picks assumed free (partial_plan.h); when the plan's
//      first relocations meet no unknown space, they are the result (PipelineResult::partial): the
//      caller executes them and runs the pipeline again, now that those blockers stand elsewhere.
//      This comes before the rest of FAS's regions as soon as no view uncovers any of those cells:
//      while they block every plan, views of other clusters cannot make an attempt succeed (they
//      are sensed when the planner finds no such first relocation).
// The planner only ever sees the backend's map (a snapshot per attempt), never ground truth.
// Deterministic for a fixed seed: OMPL's process-global RNG (RRTConnect in f_orp's and finishPlan's
// fallbacks) is restarted from the seed at the start of each run (wall-clock budgets remain).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "retrieval_planner/cancel.h"
#include "retrieval_planner/fas.h"
#include "retrieval_planner/planner.h"
#include "viewpoint_selection/sensing.h"

namespace retrieval_planner {

// The paper's Table I variants.
enum class SensingVariant { kMas, kIasFas, kIasSas, kDias, kIas };
const char* variantName(SensingVariant variant);        // "mas", "ias_fas", "ias_sas", "dias", "ias"
bool parseVariant(const std::string& name, SensingVariant* variant);
const std::vector<std::string>& variantNames();
bool usesSas(SensingVariant variant);
bool usesFas(SensingVariant variant);
// The planners the pipeline runs (paper Table II): or_mcts, ss_mcts, tsad, wtl.
const std::vector<std::string>& pipelinePlannerNames();

struct PipelineOptions {
  SensingVariant variant = SensingVariant::kMas;
  std::string planner = "or_mcts";
  double call_budget = 30.0;    // s per planner call and per f_orp (the paper's 30 s)
  double time_limit = 300.0;    // s, wall clock of the whole run (captures included)
  int max_sas_views = 8;        // SAS views per attempt (f_orp after each)
  // Before an f_orp failure counts, the objects it is about are sensed up close (their unobserved
  // surroundings, pi_rs) and f_orp runs again, at most this many times: a half-seen object is not
  // called too wide.
  int max_confirm_rounds = 2;
  // Step 6 (for callers that execute the result and then run again; RetrievalSession).
  bool partial_plans = false;
  uint64_t seed = 1;            // planner seeds: seed, seed + 1, ... per attempt
  size_t max_tree_nodes = 100000;  // nodes of an MCTS planner's tree, per call (memory bound)
  viewpoint_selection::SensingParams sensing;  // IAS / DIAS / pi_rs
  ReachabilityOptions reachability;
  SearchOptions search;
  FasOptions fas;

  std::string validate() const;  // "" when usable, else what is wrong
};

enum class PipelineFailure {
  kNone,
  kInvalidInput,     // bad options
  kTargetNotFound,   // IAS / DIAS ended without detecting the target
  // f_orp found no way to retrieve the target (decided once the objects concerned are seen well):
  kTargetUngraspable,   // too wide for the jaws every way
  kTargetOutOfReach,    // no grasp pose has an IK solution
  kNoTargetPath,        // IK exists, but every grasp or its way in meets the cabinet
  kBlockedByUnpickable, // every path meets an object that cannot be picked
  kPlanningFailed,   // the planner failed and the variant has no FAS
  kSceneExhausted,   // FAS found nothing more it could uncover
  kTimeLimit,
  kCancelled,
};
const char* pipelineFailureName(PipelineFailure reason);

enum class Stage { kIas, kDias, kReachability, kSas, kPlanning, kFas, kDone };
const char* stageName(Stage stage);

struct PipelineResult;

// What the progress callback receives (the action server's feedback).
struct PipelineProgress {
  Stage stage = Stage::kIas;
  int views = 0;          // captures so far, all stages
  double coverage = 0.0;  // cabinet coverage of the map now
  int attempts = 0;       // planner calls so far
  double elapsed = 0.0;   // s of wall clock since the run began
  // The run so far (views taken, the last f_orp and its map, the last FAS ranking), for pictures
  // of it (the server's markers); valid during the call only.
  const PipelineResult* run = nullptr;
};
using ProgressCallback = std::function<void(const PipelineProgress&)>;

struct TakenView {
  Stage stage = Stage::kIas;  // kIas, kDias, kSas or kFas
  viewpoint_selection::Viewpoint view;
  // The cells the plan needs observed (the unknown cells of V_target and of the blockers' pick
  // volumes, by the last f_orp) still unobserved just before the view, and how many of them the
  // view observed. Empty and 0 before the first f_orp (IAS, DIAS).
  retrieval_core::VoxelSet needed;
  int needed_uncovered = 0;
};

struct PipelineResult {
  bool success = false;
  PipelineFailure reason = PipelineFailure::kNone;
  std::string message;
  PlanResult plan;                       // the last planner call's result (joint paths on success)
  // Success with only the leading relocations of a plan made with unobservable cells assumed free
  // (step 6): plan.steps are those; the target's paths are not to be run. Execute the steps, then
  // run the pipeline again.
  bool partial = false;
  ReachabilityResult reachability;       // f_orp of the last attempt (V_target, O, picks)
  retrieval_core::WorldModel map;        // the map the last planner call saw
  std::vector<TakenView> views;          // every capture, in order
  std::vector<UnobservedCluster> fas_clusters;  // the last FAS ranking, best first
  int ias_views = 0, sas_views = 0, fas_views = 0;  // IAS counts DIAS's views too
  int totalViews() const { return ias_views + sas_views + fas_views; }
  int attempts = 0;                      // planner calls made
  int needed_unknown_at_plan = 0;        // cells of V_target and pick volumes unobserved at the last planner call
  std::vector<double> call_times;        // s, wall clock of each planner call
  // s of everything the robot computes (viewpoint selection, f_orp, SAS, planner calls, FAS
  // ranking), i.e. the run's wall clock less the time spent inside moveAndCapture.
  double planning_time = 0.0;
  double wall_time = 0.0;                // s, captures included
  double coverage = 0.0;                 // cabinet coverage at the end
  size_t objects_moved = 0;              // of the plan (0 on failure)
  double distance = 0.0;                 // m, the plan's relocation distance
};

// SAS (Algorithm 1 line 4) on its own: f_orp, then the best view for the unknown cells of V_target
// and of every blocker's pick volume together, f_orp again, while those cells shrink and unknown
// space meets the target's motion or a blocker's pick (at most `max_views` views). Before each view,
// f_orp also plans with unknown space as an obstacle; when that gives the target
// and every blocker paths clear of it, SAS ends with that result. Each f_orp gets `call_budget`
// seconds, cut to what is left of `run` (whose token also cancels). Returns f_orp on the final map;
// `views` (optional) counts the captures; `on_forp` (optional) sees the f_orp results that stand
// (not the tries that found no path clear of unknown space).
ReachabilityResult sweptVolumeSensing(const retrieval_core::UR5eModel& robot, const GraspGenerator& grasps,
                                      viewpoint_selection::ViewpointSource& selector,
                                      viewpoint_selection::SensingBackend& backend,
                                      const viewpoint_selection::SensingParams& sensing,
                                      const ReachabilityOptions& reachability, int max_views, double call_budget,
                                      const Budget& run, int* views,
                                      const std::function<void(const ReachabilityResult&)>& on_forp = {});

class RetrievalPipeline {
 public:
  // The robot model and the grasp generator must outlive the pipeline.
  RetrievalPipeline(const retrieval_core::UR5eModel& robot, const GraspGenerator& grasps);

  // One retrieval: Algorithm 1 from whatever the backend's map holds now (normally empty). Never
  // throws on bad options: the result says kInvalidInput and why. `cancel` may be set from any
  // thread; `progress` is called from the calling thread at every stage and after every capture.
  PipelineResult run(const PipelineOptions& options, viewpoint_selection::SensingBackend& backend,
                     viewpoint_selection::ViewpointSource& selector, const CancelToken* cancel = nullptr,
                     const ProgressCallback& progress = {}) const;

 private:
  const retrieval_core::UR5eModel& robot_;
  const GraspGenerator& grasps_;
};

}  // namespace retrieval_planner
