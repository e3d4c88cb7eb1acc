// retrieval_bench_run: one benchmark run (a scene x method) in a process of its own, printed as one
// JSON object on stdout (the bench front, scripts/bench, runs many side by side and writes
// runs.csv). A process per run makes each run independent of every other: OMPL's process-global
// RNG is seeded with the run's seed before anything draws from it, so a run gives the same result
// whatever ran before it, in any shard, on any machine (budgets are wall clock: a run that hits
// one may still differ).
//   --scene SPEC     gen:<style>:<small|large>:<seed> or file:<path> (required)
//   --method M       <sensing>/<planner> (e.g. mas/or_mcts) or oracle (required)
//   --seed S         planner, viewpoint and OMPL seed (default 1)
//   --budget B       s per planner call (default 30)
//   --time-limit T   s per run (default 300, the action server's)
//   --no-execute     plan only (executed success is then never claimed)
//   --noise S,D,L    camera noise: depth sigma S (m), dropout D and label error L (fractions); default none
//   --check          only check the scene and the method (exit 0, or 2 with the reason)
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "retrieval_bench/bench_run.h"
#include "retrieval_bench/scene_source.h"

namespace {

int usage(const std::string& why) {
  std::fprintf(
      stderr,
      "retrieval_bench_run: %s\nusage: retrieval_bench_run --scene SPEC --method M [--seed S] [--budget SECONDS] "
      "[--time-limit SECONDS] [--noise SIGMA,DROPOUT,LABEL_ERROR] [--no-execute] [--check]\n",
      why.c_str());
  return 2;
}

bool positive(const std::string& v, double* out) {
  char* end = nullptr;
  *out = std::strtod(v.c_str(), &end);
  return !v.empty() && *end == '\0' && *out > 0.0;
}

// "S,D,L": depth sigma, dropout, label error; false when not three numbers or out of range.
bool parseNoise(const std::string& v, ur5e_bullet_sim::CameraNoise* noise, std::string* error) {
  double x[3];
  const char* p = v.c_str();
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    x[i] = std::strtod(p, &end);
    if (end == p || *end != (i < 2 ? ',' : '\0')) {
      *error = "--noise needs SIGMA,DROPOUT,LABEL_ERROR (three numbers), got '" + v + "'";
      return false;
    }
    p = end + 1;
  }
  noise->depth_sigma = x[0], noise->dropout = x[1], noise->label_error = x[2];
  *error = ur5e_bullet_sim::validate(*noise);
  if (!error->empty()) *error = "--noise: " + *error;
  return error->empty();
}

}  // namespace

int main(int argc, char** argv) {
  std::string scene_spec, method_name;
  bool check_only = false;
  retrieval_bench::RunOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage("help");
      return 0;
    }
    if (a == "--no-execute") {
      options.execute = false;
      continue;
    }
    if (a == "--check") {
      check_only = true;
      continue;
    }
    if (i + 1 >= argc) return usage("missing value for " + a);
    const std::string v = argv[++i];
    if (a == "--scene") {
      scene_spec = v;
    } else if (a == "--method") {
      method_name = v;
    } else if (a == "--seed") {
      char* end = nullptr;
      const unsigned long long s = std::strtoull(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || s == 0) return usage("--seed must be a positive integer");
      options.seed = s;
    } else if (a == "--budget") {
      if (!positive(v, &options.budget)) return usage("--budget must be a positive number of seconds");
    } else if (a == "--time-limit") {
      if (!positive(v, &options.time_limit)) return usage("--time-limit must be a positive number of seconds");
    } else if (a == "--noise") {
      std::string why;
      if (!parseNoise(v, &options.noise, &why)) return usage(why);
    } else {
      return usage("unknown option " + a);
    }
  }
  if (scene_spec.empty() || method_name.empty()) return usage("--scene and --method are required");
  retrieval_bench::Method method;
  std::string error;
  if (!retrieval_bench::parseMethod(method_name, &method, &error)) return usage(error);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(options.seed));
  try {
    const retrieval_core::Scene scene = retrieval_bench::loadScene(scene_spec);
    if (check_only) return 0;
    const retrieval_bench::RunRecord r = retrieval_bench::runOne(scene_spec, scene, method, options);
    std::printf("%s\n", retrieval_bench::toJson(r).c_str());
  } catch (const std::exception& e) {
    return usage(e.what());
  }
  return 0;
}
