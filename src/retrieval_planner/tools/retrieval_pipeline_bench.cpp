// retrieval_pipeline_bench (DESIGN.md §8): the whole of Algorithm 1 (RetrievalPipeline) on generated
// scenes (alternately small and large), sensing through the simulator camera and the fusion core
// (viewpoint_selection's SimFusionSensing: the bench, not the pipeline, knows the true scene).
// Table I: the sensing variants with OR-MCTS; Table II: MAS with each planner. Means and standard
// deviations are over the successful runs, as the paper's; the paper's figures are printed beside.
//   --n N              scenes (default 20)
//   --scenes DIR       every *.yaml scene file of DIR (sorted by name) instead of generated scenes
//   --seed S           first scene seed (default 1)
//   --budget B         seconds per planner call (default 30, the paper's)
//   --time-limit T     seconds per run, wall clock (default 120)
//   --variants a,b     Table I variants (default mas,ias_fas,ias_sas,dias,ias)
//   --planners a,b     Table II planners (default or_mcts,ss_mcts,tsad,wtl)
// BENCH_VERBOSE=1 in the environment adds each failure's message to the per-scene lines.
// RESULT: success rates as fractions (-1 for a run left out by --variants / --planners); mas_time,
// mas_views and mas_attempts are means over MAS + OR-MCTS's successful runs.
#include <algorithm>
#include <filesystem>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_planner/pipeline.h"
// The simulator + fusion sensing backend of viewpoint_selection's tests (bench-only, DESIGN §3).
#include "../../viewpoint_selection/test/sim_fusion_sensing.h"

using namespace retrieval_core;
using namespace retrieval_planner;

namespace {

struct Stats {
  int runs = 0, success = 0;
  std::vector<double> time, views, attempts, moved, distance_cm;  // successful runs only
  std::map<std::string, int> reasons;
};

double mean(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}
double sd(const std::vector<double>& v) {  // population standard deviation
  if (v.empty()) return 0.0;
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / v.size());
}
std::string pm(const std::vector<double>& v, int precision = 2) {
  if (v.empty()) return "-";  // no successful run
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f +- %.*f", precision, mean(v), precision, sd(v));
  return buf;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// The paper's Tables I and II (100 scenes, 30 s per planner call).
struct PaperRow {
  const char* sr;
  const char* time;
  const char* views;
  const char* attempts;
  const char* moved;
  const char* dist;
};
const std::map<std::string, PaperRow> kPaper = {
    {"mas/or_mcts", {"95", "10.20 +- 9.71", "3.71 +- 0.93", "1.41 +- 0.69", "3.83 +- 0.95", "57.55 +- 22.61"}},
    {"ias_fas/or_mcts", {"92", "9.71 +- 9.57", "3.74 +- 1.07", "3.97 +- 1.89", "", ""}},
    {"ias_sas/or_mcts", {"61", "18.08 +- 12.74", "3.29 +- 0.86", "1.00 +- 0.00", "", ""}},
    {"dias/or_mcts", {"27", "24.25 +- 11.51", "4.42 +- 1.76", "1.00 +- 0.00", "", ""}},
    {"ias/or_mcts", {"4", "38.75 +- 24.08", "1.26 +- 0.52", "1.00 +- 0.00", "", ""}},
    {"mas/ss_mcts", {"78", "14.90 +- 10.89", "", "1.66 +- 0.96", "3.46 +- 0.65", "44.78 +- 16.41"}},
    {"mas/tsad", {"79", "14.54 +- 10.94", "", "1.56 +- 1.10", "4.61 +- 2.66", "137.71 +- 88.99"}},
    {"mas/wtl", {"59", "18.58 +- 11.84", "", "2.02 +- 1.32", "3.41 +- 0.76", "152.22 +- 47.55"}},
};

int usage(const std::string& why) {
  std::fprintf(stderr,
               "retrieval_pipeline_bench: %s\nusage: retrieval_pipeline_bench [--n N] [--seed S] [--scenes DIR] [--budget SECONDS] "
               "[--time-limit SECONDS] [--variants mas,ias_fas,ias_sas,dias,ias] [--planners or_mcts,ss_mcts,tsad,wtl]\n",
               why.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 20;
  uint64_t seed = 1;
  double budget = 30.0, time_limit = 120.0;
  std::vector<std::string> variants = variantNames(), planners = pipelinePlannerNames();
  std::string scene_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage("help");
      return 0;
    }
    if (i + 1 >= argc) return usage("missing value for " + a);
    const std::string v = argv[++i];
    char* end = nullptr;
    if (a == "--n") {
      n = static_cast<int>(std::strtol(v.c_str(), &end, 10));
      if (*end || n <= 0) return usage("--n must be a positive integer");
    } else if (a == "--seed") {
      seed = std::strtoull(v.c_str(), &end, 10);
      if (*end) return usage("--seed must be an integer");
    } else if (a == "--scenes") {
      scene_dir = v;
    } else if (a == "--budget") {
      budget = std::strtod(v.c_str(), &end);
      if (*end || !(budget > 0)) return usage("--budget must be a positive number of seconds");
    } else if (a == "--time-limit") {
      time_limit = std::strtod(v.c_str(), &end);
      if (*end || !(time_limit > 0)) return usage("--time-limit must be a positive number of seconds");
    } else if (a == "--variants") {
      variants = split(v);
      SensingVariant parsed;
      for (const auto& name : variants)
        if (!parseVariant(name, &parsed)) return usage("unknown variant " + name);
    } else if (a == "--planners") {
      planners = split(v);
      PipelineOptions probe;
      for (const auto& name : planners) {
        probe.planner = name;
        if (!probe.validate().empty()) return usage(probe.validate());
      }
    } else {
      return usage("unknown option " + a);
    }
  }

  // The runs: Table I (each variant with OR-MCTS), then Table II (MAS with each other planner).
  std::vector<std::pair<std::string, std::string>> configs;
  for (const auto& v : variants) configs.emplace_back(v, "or_mcts");
  for (const auto& p : planners)
    if (p != "or_mcts" || std::find(variants.begin(), variants.end(), "mas") == variants.end())
      configs.emplace_back("mas", p);

  // The scenes: a folder's files, or generated ones (alternately small and large).
  std::vector<std::pair<uint64_t, Scene>> scenes;
  if (!scene_dir.empty()) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(scene_dir, ec))
      if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
    if (ec) return usage("cannot read --scenes " + scene_dir + ": " + ec.message());
    std::sort(files.begin(), files.end());
    for (size_t i = 0; i < files.size(); ++i) {
      try {
        scenes.emplace_back(seed + i, loadSceneFile(files[i]));
      } catch (const std::exception& e) {
        return usage(e.what());
      }
    }
    if (scenes.empty()) return usage("no *.yaml scene file in " + scene_dir);
    n = static_cast<int>(scenes.size());
  } else {
    for (int i = 0; i < n; ++i)
      scenes.emplace_back(seed + i, generateScene(seed + i, i % 2 ? SceneSize::kLarge : SceneSize::kSmall, SceneStyle::kEasy));
  }

  const UR5eModel robot;
  const PrimitiveGraspGenerator grasps;
  const RetrievalPipeline pipeline(robot, grasps);
  std::map<std::string, Stats> stats;
  const Budget wall;
  std::printf("budget %.1f s per planner call, time limit %.1f s per run, %d scenes from seed %llu\n", budget,
              time_limit, n, static_cast<unsigned long long>(seed));
  std::printf("%-5s %-5s %-16s %s\n", "scene", "size", "run", "ok reason views(ias+sas+fas) attempts time[s] moved dist[cm] wall[s]");
  for (int i = 0; i < n; ++i) {
    const uint64_t s = scenes[i].first;
    const Scene& scene = scenes[i].second;
    const char* size = scene.cabinet.height < 0.475 ? "small" : "large";
    for (const auto& [variant, planner] : configs) {
      const std::string key = variant + "/" + planner;
      std::fprintf(stderr, "[%d/%d scene %llu] %s (%.0f s elapsed)\n", i + 1, n, static_cast<unsigned long long>(s),
                   key.c_str(), wall.elapsed());
      viewpoint_selection::SimFusionSensing backend(scene, robot);
      viewpoint_selection::SelectorParams sp;
      sp.seed = s;
      viewpoint_selection::ViewpointSelector selector(robot, CameraIntrinsics::wristCamera(), sp);
      PipelineOptions o;
      parseVariant(variant, &o.variant);
      o.planner = planner;
      o.call_budget = budget;
      o.time_limit = time_limit;
      o.seed = s;
      const PipelineResult r = pipeline.run(o, backend, selector);
      Stats& st = stats[key];
      ++st.runs;
      if (r.success) {
        ++st.success;
        st.time.push_back(r.planning_time);
        st.views.push_back(r.totalViews());
        st.attempts.push_back(r.attempts);
        st.moved.push_back(static_cast<double>(r.objects_moved));
        st.distance_cm.push_back(100.0 * r.distance);
      } else {
        ++st.reasons[pipelineFailureName(r.reason)];
      }
      std::printf("%-5llu %-5s %-16s %d %-16s %2d+%d+%d %2d %7.2f %2zu %6.1f %6.1f", static_cast<unsigned long long>(s),
                  size, key.c_str(), r.success ? 1 : 0,
                  pipelineFailureName(r.reason), r.ias_views, r.sas_views, r.fas_views, r.attempts, r.planning_time,
                  r.objects_moved, 100.0 * r.distance, r.wall_time);
      if (!r.success && std::getenv("BENCH_VERBOSE")) std::printf("  (%s)", r.message.c_str());
      std::printf("\n");
      std::fflush(stdout);
    }
  }

  auto sr = [&](const std::string& key) {
    const Stats& st = stats[key];
    return st.runs ? 100.0 * st.success / st.runs : 0.0;
  };
  auto failures = [&](const std::string& key) {
    std::string out;
    for (const auto& [why, count] : stats[key].reasons) out += why + "=" + std::to_string(count) + " ";
    return out;
  };
  std::printf("\n%d scenes, budget %.1f s per planner call, time limit %.1f s per run, bench wall time %.0f s\n", n, budget,
              time_limit, wall.elapsed());
  std::printf("Means +- population sd over the successful runs (as the paper). time = planning time: everything the\n"
              "robot computes (viewpoint selection, f_orp, SAS, planner calls, FAS), not the simulated captures.\n");
  std::printf("\nTable I: sensing variants with OR-MCTS (ours | paper)\n");
  std::printf("%-9s %13s %32s %28s %28s  %s\n", "method", "SR[%]", "time[s]", "#viewpoints", "#attempts", "failures");
  for (const auto& v : variants) {
    const std::string key = v + "/or_mcts";
    const Stats& st = stats[key];
    const PaperRow& p = kPaper.at(key);
    std::printf("%-9s %5.1f | %-5s %14s | %-15s %12s | %-13s %12s | %-13s  %s\n", v.c_str(), sr(key), p.sr,
                pm(st.time).c_str(), p.time, pm(st.views).c_str(), p.views, pm(st.attempts).c_str(), p.attempts,
                failures(key).c_str());
  }
  std::printf("\nTable II: planners with MAS (ours | paper)\n");
  std::printf("%-9s %13s %32s %28s %28s %32s  %s\n", "planner", "SR[%]", "time[s]", "#attempts", "#objects moved",
              "relocation dist[cm]", "failures");
  for (const auto& p : planners) {
    const std::string key = "mas/" + p;
    const Stats& st = stats[key];
    const PaperRow& q = kPaper.at(key);
    std::printf("%-9s %5.1f | %-5s %14s | %-15s %12s | %-13s %12s | %-13s %14s | %-15s  %s\n", p.c_str(), sr(key), q.sr,
                pm(st.time).c_str(), q.time, pm(st.attempts).c_str(), q.attempts, pm(st.moved).c_str(), q.moved,
                pm(st.distance_cm, 1).c_str(), q.dist, failures(key).c_str());
  }
  auto frac = [&](const std::string& key) { return stats.count(key) ? sr(key) / 100.0 : -1.0; };
  const Stats& mas = stats["mas/or_mcts"];
  std::printf("RESULT mas_sr=%.3f mas_time=%.3f mas_views=%.3f mas_attempts=%.3f ias_fas_sr=%.3f ias_sas_sr=%.3f "
              "dias_sr=%.3f ias_sr=%.3f ss_mcts_sr=%.3f tsad_sr=%.3f wtl_sr=%.3f\n",
              frac("mas/or_mcts"), mean(mas.time), mean(mas.views), mean(mas.attempts), frac("ias_fas/or_mcts"),
              frac("ias_sas/or_mcts"), frac("dias/or_mcts"), frac("ias/or_mcts"), frac("mas/ss_mcts"), frac("mas/tsad"),
              frac("mas/wtl"));
  return 0;
}
