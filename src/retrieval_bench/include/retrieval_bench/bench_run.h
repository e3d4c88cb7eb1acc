// One benchmark run: a scene x method through the same RetrievalSession as /retrieve_object, on
// the in-process robot (retrieval_sim_adapters), then judged on the simulator's ground truth
// (evaluation only: the session never reads it). Or the oracle's fewest moves on the true scene.
// ROS-free.
#pragma once

#include <cstdint>
#include <string>

#include "retrieval_core/scene.h"
#include "retrieval_planner/pipeline.h"
#include "ur5e_bullet_sim/camera_noise.h"

namespace retrieval_bench {

// "<sensing>/<planner>" (e.g. "mas/or_mcts") or "oracle".
struct Method {
  std::string name;
  bool oracle = false;
  retrieval_planner::SensingVariant variant = retrieval_planner::SensingVariant::kMas;
  std::string planner = "or_mcts";
};
// False with why for an unknown sensing variant or planner.
bool parseMethod(const std::string& name, Method* method, std::string* error);

struct RunOptions {
  double budget = 30.0;       // s per planner call and f_orp (the paper's 30 s)
  double time_limit = 300.0;  // s of a whole pipeline run (the action server's default)
  uint64_t seed = 1;          // planner and viewpoint seed
  bool execute = true;        // run the plan in the simulator (executed success)
  int camera_threads = 1;     // ray-casting threads per capture (the bench runs jobs side by side)
  ur5e_bullet_sim::CameraNoise noise;  // on every capture (default none); its seed is the run's seed
};

// One CSV row (tools/retrieval_bench_run prints it as one JSON object).
struct RunRecord {
  std::string scene, method;
  uint64_t seed = 0;
  int objects = 0;  // in the scene, target included
  double cabinet_width = 0.0, cabinet_depth = 0.0;
  bool plan_success = false;   // the paper's success: a plan found
  bool success = false;        // ours: executed, the target held out of the cabinet, no collision
  std::string failure_reason;  // "" on success; the session's reason, or "not_retrieved"
  std::string message;
  double time = 0.0;          // s, the pipeline's planning time (all robot computation but captures)
  double planner_time = 0.0;  // s, the planner calls alone
  double total_time = 0.0;    // s, the whole session wall clock (home, sensing, routes, execution)
  int viewpoints = 0, ias_views = 0, sas_views = 0, fas_views = 0;
  // Cells of V_target and the pick volumes (the plan's needs) the SAS and FAS views observed, and
  // how many were still unobserved at the last planner call (PipelineResult's per-view figures).
  int sas_uncovered = 0, fas_uncovered = 0, needed_unknown_at_plan = 0;
  std::string view_log;  // per view "<stage>:<observed>/<unobserved before>" of those cells, space-separated
  int attempts = 0;
  int objects_moved = 0;
  double relocation_distance_cm = 0.0;
  double coverage = 0.0;
  int route_fallbacks = 0;
  double max_rss_mb = 0.0;  // of the process after the run (one run per process)
};

RunRecord runOne(const std::string& scene_spec, const retrieval_core::Scene& scene, const Method& method,
                 const RunOptions& options);

std::string toJson(const RunRecord& record);

}  // namespace retrieval_bench
