// retrieval_planner_bench (DESIGN.md §8): OR-MCTS, SS-MCTS, TSAD, WTL and the oracle on generated
// scenes (alternately small and large), all on the same f_orp output. Prints a table per planner
// and ends with the RESULT line.
//   --n N            scenes (default 50)
//   --seed S         first scene seed (default 1)
//   --style S        generator style: paper (default), easy or authors (retrieval_core::SceneStyle)
//   --scenes DIR     every *.yaml scene file of DIR (sorted) instead of generated scenes
//   --budget B       seconds per planner call (default 30, the paper's)
//   --observation O  true: the fully known scene (default); front: the fused map of one view of
//                    the simulator camera from the home pose (unobserved cells are obstacles);
//                    sensed: IAS then SAS (paper §III-A, Algorithm 1 lines 2-4) with the
//                    viewpoint_selection core, the simulator camera and the fusion core: views
//                    until the target is detected, f_orp, pi_rs on the unobserved cells of V_target
//                    and of the blockers' pick volumes; every planner then plans on that map
// BENCH_VERBOSE=1 in the environment adds each failure's message to the per-scene lines.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_core/world_model.h"
#include "retrieval_planner/baselines.h"
#include "retrieval_planner/pipeline.h"
#include "retrieval_planner/routed_sensing.h"
// The simulator and fusion cores behind the robot ports (bench only, never the core: DESIGN §3).
#include "retrieval_sim_adapters/sim_robot.h"
#include "viewpoint_selection/viewpoint_selector.h"

using namespace retrieval_core;
using namespace retrieval_planner;

namespace {

struct Stats {
  std::vector<double> time, moved, distance;
  int success = 0, runs = 0;
  std::map<std::string, int> reasons;
};

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}
double sd(const std::vector<double>& v) {  // population standard deviation, as the paper
  if (v.empty()) return 0.0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / v.size());
}
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The map the planners get: the true scene, or one fused view of it from the start configuration.
WorldModel observe(const Scene& scene, const UR5eModel& robot, const std::string& observation) {
  if (observation == "true") return WorldModel::fromScene(scene, 0.01);
  retrieval_sim_adapters::SimRobotOptions options;
  options.perception.camera_scale = 1.0;
  retrieval_sim_adapters::SimRobot sim(scene, robot, options);
  std::string error;
  sim.perception().setTarget(scene.target()->name, &error);
  sim.perception().capture(&error);
  return sim.perception().map();
}

// What the sensed observation cost: views by stage.
struct SensingCost {
  int ias_views = 0, sas_views = 0;
  bool target_found = true;
};

// IAS then SAS through the session's view-motion policy (routes planned on the map).
WorldModel sense(const Scene& scene, const UR5eModel& robot, const GraspGenerator& grasps, uint64_t seed,
                 double budget, SensingCost* cost) {
  using namespace viewpoint_selection;
  retrieval_sim_adapters::SimRobot sim(scene, robot);
  std::string error;
  sim.perception().setTarget(scene.target()->name, &error);
  RoutedSensing backend(robot, sim.arm(), sim.perception(), RouteOptions{}, nullptr);
  SelectorParams sp;
  sp.seed = seed;
  ViewpointSelector selector(robot, CameraIntrinsics::wristCamera(), sp);
  const SensingParams params;
  const SensingResult ias = runIAS(selector, backend, params);
  cost->ias_views = static_cast<int>(ias.views.size());
  cost->target_found = ias.reason == StopReason::kTargetDetected;
  if (!cost->target_found) return backend.map();
  // SAS: the pipeline's own (a view for the unknown cells of V_target and of every blocker's pick
  // volume, f_orp on the new map, while those cells shrink).
  sweptVolumeSensing(robot, grasps, selector, backend, params, ReachabilityOptions{},
                     PipelineOptions{}.max_sas_views, budget, Budget(), &cost->sas_views);
  return backend.map();
}

int usage(const char* why) {
  std::fprintf(stderr, "retrieval_planner_bench: %s\nusage: retrieval_planner_bench [--n N] [--seed S] [--style paper|easy|authors] [--scenes DIR] [--budget SECONDS] [--observation true|front|sensed]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 50;
  uint64_t seed = 1;
  double budget = 30.0;
  std::string observation = "true", scene_dir;
  SceneStyle style = SceneStyle::kPaper;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage("help") == 2 ? 0 : 0;
    if (i + 1 >= argc) return usage(("missing value for " + a).c_str());
    const std::string v = argv[++i];
    char* end = nullptr;
    if (a == "--n") {
      n = static_cast<int>(std::strtol(v.c_str(), &end, 10));
      if (*end || n <= 0) return usage("--n must be a positive integer");
    } else if (a == "--seed") {
      seed = std::strtoull(v.c_str(), &end, 10);
      if (*end) return usage("--seed must be an integer");
    } else if (a == "--style") {
      if (!parseSceneStyle(v, &style)) return usage("--style must be paper, easy or authors");
    } else if (a == "--scenes") {
      scene_dir = v;
    } else if (a == "--budget") {
      budget = std::strtod(v.c_str(), &end);
      if (*end || !(budget > 0)) return usage("--budget must be a positive number of seconds");
    } else if (a == "--observation") {
      observation = v;
      if (observation != "true" && observation != "front" && observation != "sensed")
        return usage("--observation must be true, front or sensed");
    } else {
      return usage(("unknown option " + a).c_str());
    }
  }

  std::vector<Scene> scenes;
  if (!scene_dir.empty()) {
    try {
      scenes = loadSceneFolder(scene_dir);
    } catch (const std::exception& e) {
      return usage(e.what());
    }
    n = static_cast<int>(scenes.size());
  }
  const UR5eModel robot;
  const PrimitiveGraspGenerator grasps;
  std::map<std::string, Stats> stats;
  std::vector<double> forp_time, ias_views, sas_views;
  int targets_found = 0;
  double ratio_or = 0.0, ratio_oracle = 0.0;
  int ratio_scenes = 0, oracle_bounds = 0;
  std::printf("%-6s %-6s %-8s %-10s %s\n", "scene", "size", "blockers", "f_orp[s]", "planner: ok moved dist[m] time[s]");
  for (int i = 0; i < n; ++i) {
    const uint64_t s = seed + static_cast<uint64_t>(i);
    const Scene scene =
        scenes.empty() ? generateScene(s, i % 2 ? SceneSize::kLarge : SceneSize::kSmall, style) : scenes[i];
    const bool small = scene.cabinet.height < 0.475;
    SensingCost cost;
    const WorldModel map =
        observation == "sensed" ? sense(scene, robot, grasps, s, budget, &cost) : observe(scene, robot, observation);
    ias_views.push_back(cost.ias_views);
    sas_views.push_back(cost.sas_views);
    targets_found += cost.target_found;
    const Budget forp_budget(budget);
    const ReachabilityResult reach = planReachability(robot, map, grasps, ReachabilityOptions{}, forp_budget);
    forp_time.push_back(forp_budget.elapsed());
    std::printf("%-6llu %-6s %-8zu %-10.3f", static_cast<unsigned long long>(s), small ? "small" : "large",
                reach.blocking.size(), forp_budget.elapsed());
    // The oracle always plans on the fully known true scene (our lower bound).
    const WorldModel truth = WorldModel::fromScene(scene, 0.01);
    const ReachabilityResult truth_reach =
        observation == "true" ? reach : planReachability(robot, truth, grasps, ReachabilityOptions{}, Budget(budget));
    std::map<std::string, PlanResult> results;
    for (const auto& name : plannerNames()) {
      const bool oracle = name == "oracle";
      // Fresh caches: each planner pays its own geometry.
      SearchProblem problem(robot, oracle ? truth : map, oracle ? truth_reach : reach, grasps);
      auto planner = makePlanner(name);
      PlanResult r = planner->plan(problem, Budget(budget), s);
      Stats& st = stats[name];
      ++st.runs;
      st.time.push_back(r.planning_time);
      if (r.success) {
        ++st.success;
        st.moved.push_back(static_cast<double>(r.objects_moved));
        st.distance.push_back(r.distance);
      } else {
        ++st.reasons[failureName(r.reason)];
      }
      if (name == "oracle" && r.lower_bound_only) ++oracle_bounds;
      std::printf(" %s:%d %zu %.2f %.2f", name.c_str(), r.success ? 1 : 0, r.objects_moved, r.distance, r.planning_time);
      if (!r.success && std::getenv("BENCH_VERBOSE")) std::printf(" (%s)", r.message.c_str());
      std::fflush(stdout);
      results[name] = std::move(r);
    }
    if (observation == "sensed") std::printf("  views IAS %d SAS %d%s", cost.ias_views, cost.sas_views, cost.target_found ? "" : " (target not found)");
    std::printf("\n");
    const PlanResult& orm = results["or_mcts"];
    const PlanResult& ora = results["oracle"];
    // The ratio over scenes both solved (or the oracle proved a bound).
    if (orm.success && (ora.success || ora.lower_bound_only) && ora.objects_moved > 0) {
      ratio_or += static_cast<double>(orm.objects_moved);
      ratio_oracle += static_cast<double>(ora.objects_moved);
      ++ratio_scenes;
    }
  }
  std::printf("\nobservation=%s scenes=%d budget=%.1fs per planner call; f_orp %.3f +- %.3f s (median %.3f)\n",
              observation.c_str(), n, budget, mean(forp_time), sd(forp_time), median(forp_time));
  if (observation == "sensed")
    std::printf("sensing: IAS %.2f +- %.2f views (target found in %d of %d scenes), SAS %.2f +- %.2f views\n", mean(ias_views),
                sd(ias_views), targets_found, n, mean(sas_views), sd(sas_views));
  std::printf("%-8s %6s %20s %8s %16s %18s  %s\n", "planner", "SR", "time mean+-sd [s]", "median", "moved mean+-sd",
              "dist mean+-sd [m]", "failures");
  for (const auto& name : plannerNames()) {
    const Stats& st = stats[name];
    std::string fails;
    for (const auto& [why, count] : st.reasons) fails += why + "=" + std::to_string(count) + " ";
    std::printf("%-8s %6.2f %10.3f +- %-7.3f %8.3f %8.2f +- %-5.2f %9.3f +- %-6.3f  %s\n", name.c_str(),
                static_cast<double>(st.success) / st.runs, mean(st.time), sd(st.time), median(st.time), mean(st.moved),
                sd(st.moved), mean(st.distance), sd(st.distance), fails.c_str());
  }
  const double ratio = ratio_oracle > 0 ? ratio_or / ratio_oracle : 0.0;
  std::printf("oracle ratio (OR-MCTS objects moved / oracle's) over %d scenes = %.3f; oracle hit its node cap on %d scenes "
              "(there its count is a lower bound)\n",
              ratio_scenes, ratio, oracle_bounds);
  auto sr = [&](const std::string& p) { return static_cast<double>(stats[p].success) / std::max(1, stats[p].runs); };
  auto med = [&](const std::string& p) { return median(stats[p].time); };
  std::printf("RESULT or_mcts_sr=%.3f ss_mcts_sr=%.3f tsad_sr=%.3f wtl_sr=%.3f or_mcts_time_median=%.3f "
              "ss_mcts_time_median=%.3f tsad_time_median=%.3f wtl_time_median=%.3f oracle_ratio=%.3f\n",
              sr("or_mcts"), sr("ss_mcts"), sr("tsad"), sr("wtl"), med("or_mcts"), med("ss_mcts"), med("tsad"), med("wtl"),
              ratio);
  return 0;
}
