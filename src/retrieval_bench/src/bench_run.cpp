#include "retrieval_bench/bench_run.h"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <numeric>

#include "retrieval_core/camera_model.h"
#include "retrieval_planner/baselines.h"
#include "retrieval_planner/retrieval_session.h"
#include "retrieval_sim_adapters/sim_robot.h"
#include "viewpoint_selection/viewpoint_selector.h"

namespace retrieval_bench {

using namespace retrieval_planner;

namespace {

const retrieval_core::UR5eModel& robot() {
  static const retrieval_core::UR5eModel model;
  return model;
}

const GraspGenerator& grasps() {
  static const PrimitiveGraspGenerator generator;
  return generator;
}

double maxRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // kB on Linux
}

// The oracle: fewest moves, then least distance, on the fully known true scene.
void runOracle(const retrieval_core::Scene& scene, const RunOptions& options, RunRecord* r) {
  const Clock::time_point start = Clock::now();
  const retrieval_core::WorldModel truth = retrieval_core::WorldModel::fromScene(scene, 0.01);
  const ReachabilityResult reach =
      planReachability(robot(), truth, grasps(), ReachabilityOptions{}, Budget(options.budget));
  const SearchProblem problem(robot(), truth, reach, grasps());
  const PlanResult plan = makePlanner("oracle")->plan(problem, Budget(options.budget), options.seed);
  r->plan_success = plan.success;
  r->success = plan.success;  // nothing is executed: the oracle is a bound, not a retrieval
  r->failure_reason = plan.success ? "" : failureName(plan.reason);
  r->message = plan.message;
  r->objects_moved = static_cast<int>(plan.objects_moved);
  r->relocation_distance_cm = 100.0 * plan.distance;
  r->time = r->planner_time = plan.planning_time;
  r->total_time = std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

bool parseMethod(const std::string& name, Method* method, std::string* error) {
  Method m;
  m.name = name;
  if (name == "oracle") {
    m.oracle = true;
    *method = m;
    return true;
  }
  const size_t slash = name.find('/');
  if (slash == std::string::npos) {
    *error = "method '" + name + "': expected <sensing>/<planner> (e.g. mas/or_mcts) or oracle";
    return false;
  }
  if (!parseVariant(name.substr(0, slash), &m.variant)) {
    *error = "method '" + name + "': unknown sensing variant '" + name.substr(0, slash) + "'";
    return false;
  }
  m.planner = name.substr(slash + 1);
  PipelineOptions probe;
  probe.planner = m.planner;
  if (const std::string bad = probe.validate(); !bad.empty()) {
    *error = "method '" + name + "': " + bad;
    return false;
  }
  *method = m;
  return true;
}

RunRecord runOne(const std::string& scene_spec, const retrieval_core::Scene& scene, const Method& method,
                 const RunOptions& options) {
  RunRecord r;
  r.scene = scene_spec;
  r.method = method.name;
  r.seed = options.seed;
  r.objects = static_cast<int>(scene.objects.size());
  r.cabinet_width = scene.cabinet.width;
  r.cabinet_depth = scene.cabinet.depth;
  if (method.oracle) {
    runOracle(scene, options, &r);
    r.max_rss_mb = maxRssMb();
    return r;
  }
  retrieval_sim_adapters::SimRobotOptions sim_options;
  sim_options.perception.camera_threads = options.camera_threads;
  retrieval_sim_adapters::SimRobot sim(scene, robot(), sim_options);
  if (options.noise.any()) {
    ur5e_bullet_sim::CameraNoise noise = options.noise;
    noise.seed = options.seed;
    sim.sim().setCameraNoise(noise);
  }
  viewpoint_selection::SelectorParams sp;
  sp.seed = options.seed;
  viewpoint_selection::ViewpointSelector selector(robot(), retrieval_core::CameraIntrinsics::wristCamera(), sp);
  SessionRequest request;
  request.target = scene.target()->name;
  request.pipeline.variant = method.variant;
  request.pipeline.planner = method.planner;
  request.pipeline.call_budget = options.budget;
  request.pipeline.time_limit = options.time_limit;
  request.pipeline.seed = options.seed;
  request.reset_map = true;
  request.execute = options.execute;
  const SessionResult s = RetrievalSession(robot(), grasps(), sim.arm(), sim.perception()).run(request, selector);
  const PipelineResult& p = s.pipeline;
  r.plan_success = p.success;
  r.message = s.message;
  r.failure_reason = s.failure_reason;
  if (s.success && options.execute) {
    // Judged on the truth: the gripper holds the target with its centre out past the opening.
    const retrieval_core::Scene now = sim.sim().scene();
    const int target = now.targetIndex();
    r.success = sim.sim().heldLabel() == retrieval_core::Scene::labelOf(target) && now.objects[target].pose.x < 0.0;
    if (!r.success) r.failure_reason = "not_retrieved";
  }
  r.time = p.planning_time;
  r.planner_time = std::accumulate(p.call_times.begin(), p.call_times.end(), 0.0);
  r.total_time = s.wall_time;
  r.viewpoints = p.totalViews();
  r.ias_views = p.ias_views;
  r.sas_views = p.sas_views;
  r.fas_views = p.fas_views;
  for (const TakenView& v : p.views) {
    if (v.stage == Stage::kSas) r.sas_uncovered += v.needed_uncovered;
    if (v.stage == Stage::kFas) r.fas_uncovered += v.needed_uncovered;
    r.view_log += (r.view_log.empty() ? "" : " ") + std::string(stageName(v.stage)) + ":" +
                  std::to_string(v.needed_uncovered) + "/" + std::to_string(v.needed.size());
  }
  r.needed_unknown_at_plan = p.needed_unknown_at_plan;
  r.attempts = p.attempts;
  r.objects_moved = static_cast<int>(p.objects_moved);
  r.relocation_distance_cm = 100.0 * p.distance;
  r.coverage = p.coverage;
  r.route_fallbacks = s.route_fallbacks;
  r.max_rss_mb = maxRssMb();
  return r;
}

std::string toJson(const RunRecord& r) {
  auto str = [](const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
      if (c == '"' || c == '\\') {
        out += '\\';
        out += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof(buf), "\\u%04x", c);
        out += buf;
      } else {
        out += c;
      }
    }
    return out + "\"";
  };
  auto num = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.6g", std::isfinite(v) ? v : 0.0);
    return std::string(buf);
  };
  std::string j = "{";
  auto add = [&](const char* key, const std::string& value) {
    j += (j.size() > 1 ? ", " : "") + str(key) + ": " + value;
  };
  add("scene", str(r.scene));
  add("method", str(r.method));
  add("seed", std::to_string(r.seed));
  add("objects", std::to_string(r.objects));
  add("cabinet_width", num(r.cabinet_width));
  add("cabinet_depth", num(r.cabinet_depth));
  add("plan_success", r.plan_success ? "1" : "0");
  add("success", r.success ? "1" : "0");
  add("failure_reason", str(r.failure_reason));
  add("time", num(r.time));
  add("planner_time", num(r.planner_time));
  add("total_time", num(r.total_time));
  add("viewpoints", std::to_string(r.viewpoints));
  add("ias_views", std::to_string(r.ias_views));
  add("sas_views", std::to_string(r.sas_views));
  add("fas_views", std::to_string(r.fas_views));
  add("sas_uncovered", std::to_string(r.sas_uncovered));
  add("fas_uncovered", std::to_string(r.fas_uncovered));
  add("needed_unknown_at_plan", std::to_string(r.needed_unknown_at_plan));
  add("view_log", str(r.view_log));
  add("attempts", std::to_string(r.attempts));
  add("objects_moved", std::to_string(r.objects_moved));
  add("relocation_distance_cm", num(r.relocation_distance_cm));
  add("coverage", num(r.coverage));
  add("route_fallbacks", std::to_string(r.route_fallbacks));
  add("max_rss_mb", num(r.max_rss_mb));
  add("message", str(r.message));
  return j + "}";
}

}  // namespace retrieval_bench
