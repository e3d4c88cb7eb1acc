// retrieval_reach_survey: where in the cabinet can the arm retrieve an object standing alone, and
// which cabinet mount makes that most of the floor? For every mount (opening distance x in front of
// the base, inner floor height z above it), both cabinet sizes of the paper (small: the smallest of
// its range, large: the largest), every object class of the paper-style generator that the jaws fit
// across some side, 8 yaw bins of 45 deg and the floor positions of a grid, the object alone is
// retrievable when f_orp finds its path and the simulator replays it (reach_survey.h). Prints, per
// mount, the mean share over classes and bins per size; with --tables the class x yaw bin table;
// with --maps the floor maps; ends in one RESULT line for the best mount (DESIGN.md §8).
// No roscore. See --help.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "reach_survey.h"
#include "retrieval_core/gripper.h"
#include "retrieval_core/scene_file.h"

using namespace retrieval_core;
using namespace reach_survey;

namespace {

const char* kUsage =
    "usage: retrieval_reach_survey [options]\n"
    "  --x LIST         opening distances in front of the base, m (default: today's default mount)\n"
    "  --z LIST         inner floor heights above the base, m (default: today's default mount)\n"
    "                   every (x, z) pair of the two lists is surveyed\n"
    "  --grid M         floor grid, m (default 0.02)\n"
    "  --sizes LIST     small,large (default both; small 0.50 x 0.80 x 0.40, large 0.90 x 1.20 x 0.55)\n"
    "  --classes LIST   class names (default: every paper-style class the jaws fit across some side)\n"
    "  --bins LIST      yaw bins 0..7 (default all; bin k = [45 k, 45 k + 45) deg)\n"
    "  --grasps SET     new (default: the planner's grasp set) or old (before issue 9: level and\n"
    "                   15 deg side grasps, yaw within 80 deg in 20 deg steps, half height, no top)\n"
    "  --tables         print the class x yaw bin table of every mount (default with one mount)\n"
    "  --maps           print floor maps of every mount\n"
    "  --threads N      worker threads (default 2)\n"
    "  --seed S         seed of the yaws drawn inside the bins (default 1)\n"
    "  --budget S       seconds per f_orp call (default 30, the pipeline's)\n"
    "  --kept N         f_orp sweeps the first N Cartesian reaches and keeps the smallest volume\n"
    "                   (default 6, the pipeline's; 1 is faster and finds the same positions with a path)\n"
    "  --no-rrt         f_orp without its RRTConnect fallback (faster; the pipeline has it)\n"
    "  --resolution M   map resolution (default 0.01, the pipeline's)\n";

bool parseList(const char* text, std::vector<double>* out) {
  out->clear();
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) return false;
    out->push_back(v);
  }
  return !out->empty();
}

std::vector<std::string> splitNames(const char* text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

struct Options {
  std::vector<double> xs, zs;
  double grid = 0.02;
  std::vector<std::string> sizes{"small", "large"};
  std::vector<std::string> classes;  // empty: all that fit
  std::vector<int> bins{0, 1, 2, 3, 4, 5, 6, 7};
  bool old_grasps = false, tables = false, maps = false;
  int threads = 2;
  uint64_t seed = 1;
  double budget = 30.0, resolution = 0.01;
  int kept = retrieval_planner::GraspChoice().kept;
  bool rrt = true;
};

// Returns "" when parsed, "help" for --help, else the error.
std::string parseArgs(int argc, char** argv, Options* o) {
  bool tables_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return "help";
    if (a == "--tables") {
      o->tables = tables_given = true;
      continue;
    }
    if (a == "--maps") {
      o->maps = true;
      continue;
    }
    if (a == "--no-rrt") {
      o->rrt = false;
      continue;
    }
    if (i + 1 >= argc) return a + " needs a value (or is unknown)";
    const char* v = argv[++i];
    std::vector<double> list;
    if (a == "--x" || a == "--z") {
      if (!parseList(v, &list)) return a + ": not a comma-separated list of numbers: '" + v + "'";
      (a == "--x" ? o->xs : o->zs) = list;
    } else if (a == "--grid" || a == "--budget" || a == "--resolution") {
      if (!parseList(v, &list) || list.size() != 1) return a + ": not a number: '" + v + "'";
      (a == "--grid" ? o->grid : a == "--budget" ? o->budget : o->resolution) = list[0];
    } else if (a == "--sizes") {
      o->sizes = splitNames(v);
      for (const std::string& s : o->sizes)
        if (s != "small" && s != "large") return "--sizes: unknown size '" + s + "' (small, large)";
    } else if (a == "--classes") {
      o->classes = splitNames(v);
    } else if (a == "--bins") {
      if (!parseList(v, &list)) return "--bins: not a list: '" + std::string(v) + "'";
      o->bins.clear();
      for (double b : list) {
        if (b != std::floor(b) || b < 0 || b >= kYawBins) return "--bins: bins are 0..7, got '" + std::string(v) + "'";
        o->bins.push_back(static_cast<int>(b));
      }
    } else if (a == "--grasps") {
      if (std::strcmp(v, "new") && std::strcmp(v, "old")) return "--grasps: new or old, got '" + std::string(v) + "'";
      o->old_grasps = !std::strcmp(v, "old");
    } else if (a == "--threads") {
      o->threads = std::atoi(v);
      if (o->threads < 1 || o->threads > 64) return "--threads: 1..64, got '" + std::string(v) + "'";
    } else if (a == "--kept") {
      o->kept = std::atoi(v);
      if (o->kept < 1 || o->kept > 100) return "--kept: 1..100, got '" + std::string(v) + "'";
    } else if (a == "--seed") {
      o->seed = std::strtoull(v, nullptr, 10);
    } else {
      return "unknown option " + a;
    }
  }
  if (!(o->grid >= 0.005 && o->grid <= 0.2)) return "--grid must be in [0.005, 0.2] m";
  if (!(o->budget > 0.0)) return "--budget must be > 0 s";
  if (!(o->resolution >= 0.005 && o->resolution <= 0.05)) return "--resolution must be in [0.005, 0.05] m";
  if (o->sizes.empty()) return "--sizes: none given";
  const Cabinet today = defaultCabinetPlacement(Cabinet());
  if (o->xs.empty()) o->xs = {today.x};
  if (o->zs.empty()) o->zs = {today.z};
  if (!tables_given) o->tables = o->xs.size() * o->zs.size() == 1;
  return "";
}

Cabinet sizeCabinet(const std::string& size) {
  Cabinet c;
  const bool large = size == "large";
  c.depth = large ? 0.9 : 0.5;
  c.width = large ? 1.2 : 0.8;
  c.height = large ? 0.55 : 0.40;
  c.wall_thickness = 0.03;
  return c;
}

// The old grasp set (the planner's before issue 9), on today's reach shapes and jaw rule.
GraspSetParams oldGraspSet() {
  GraspSetParams p;
  p.yaw_step = 20.0 * M_PI / 180.0;
  p.max_yaw = 80.0 * M_PI / 180.0;
  p.pitches = {0.0, 15.0 * M_PI / 180.0};
  p.top = false;
  p.height_fractions = {0.5};
  return p;
}

bool fitsJaws(const ObjectClass& cls) {
  SceneObject o;
  o.shape = cls.shape;
  o.size = cls.size;
  return narrowestFootprintWidth(o) <= Gripper2F85::maxWidth() + 1e-12;
}

// One (mount, size, class, bin) cell of the survey.
struct Cell {
  int mount = 0, size = 0, cls = 0, bin = 0;
  Cabinet cabinet;
  FloorGrid floor;
  std::vector<uint8_t> outcome;  // per position ix * ny + iy (Outcome)
  std::vector<uint8_t> rrt;
  int source = -1;  // the cell whose results these are (the same object), -1 when computed
};

struct Counts {
  int placed = 0, retrievable = 0, region_placed = 0, region_retrievable = 0, rrt = 0;
  int by_outcome[kNumOutcomes] = {0};
  double share() const { return placed ? double(retrievable) / placed : 0.0; }
  double regionShare() const { return region_placed ? double(region_retrievable) / region_placed : 0.0; }
};

Counts count(const Cell& c) {
  Counts n;
  for (int ix = 0; ix < c.floor.nx; ++ix)
    for (int iy = 0; iy < c.floor.ny; ++iy) {
      const size_t k = static_cast<size_t>(ix) * c.floor.ny + iy;
      const Outcome o = static_cast<Outcome>(c.outcome[k]);
      ++n.by_outcome[static_cast<int>(o)];
      if (o == Outcome::kNotPlaced) continue;
      const bool ok = o == Outcome::kRetrievable, region = inGoalRegion(c.cabinet, c.floor.x(ix), c.floor.y(iy));
      ++n.placed;
      n.retrievable += ok;
      n.rrt += ok && c.rrt[k];
      if (region) ++n.region_placed, n.region_retrievable += ok;
    }
  return n;
}

std::string pct(double f) {
  char b[16];
  std::snprintf(b, sizeof(b), "%5.1f", 100.0 * f);
  return b;
}

struct SizeSummary {
  double share = 0.0;         // mean over classes x bins
  double region_share = 0.0;  // mean over classes x bins, goal region
  double min_region_class = 1.0;  // the worst class's region share (mean over its bins)
  int classes_every_bin = 0, classes = 0;
};

// One refused case, enough to reproduce it.
std::string describe(const std::string& size, const Cabinet& cab, const ObjectClass& cls, double x, double y, double yaw,
                     const CheckResult& r) {
  const Eigen::Vector3d a = r.grasp.linear().col(2), t = r.grasp.translation();
  char b[400];
  std::snprintf(b, sizeof(b),
                "%s at x=%.3f y=%.3f yaw=%.9f, %s cabinet at x=%.2f z=%.2f; grasp TCP (%.3f, %.3f, %.3f), approach yaw "
                "%.1f deg pitch %.1f deg%s: %s",
                cls.name.c_str(), x, y, yaw, size.c_str(), cab.x, cab.z, t.x(), t.y(), t.z(),
                std::atan2(a.y(), a.x()) * 180.0 / M_PI, std::asin(std::clamp(-a.z(), -1.0, 1.0)) * 180.0 / M_PI,
                r.rrt ? ", RRTConnect" : "", r.why.c_str());
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  const std::string err = parseArgs(argc, argv, &opt);
  if (err == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (!err.empty()) {
    std::fprintf(stderr, "retrieval_reach_survey: %s\n%s", err.c_str(), kUsage);
    return 2;
  }
  // Classes.
  std::vector<ObjectClass> classes;
  for (const ObjectClass& c : generatorObjectClasses(SceneStyle::kPaper))
    if (fitsJaws(c) && (opt.classes.empty() || std::count(opt.classes.begin(), opt.classes.end(), c.name)))
      classes.push_back(c);
  for (const std::string& name : opt.classes)
    if (std::none_of(classes.begin(), classes.end(), [&](const ObjectClass& c) { return c.name == name; })) {
      std::fprintf(stderr, "retrieval_reach_survey: --classes: '%s' is no paper-style class the jaws fit across\n",
                   name.c_str());
      return 2;
    }
  struct Mount {
    double x, z;
  };
  std::vector<Mount> mounts;
  for (double x : opt.xs)
    for (double z : opt.zs) mounts.push_back({x, z});

  // Cells. A cylinder is the same object at every yaw: its first listed bin is computed and stands
  // for all. A box turned by 180 deg is the same box: bin k + 4 repeats bin k when that is listed
  // (as if its yaw had been drawn 180 deg from bin k's).
  std::vector<Cell> cells;
  std::vector<int> computed;  // indices of cells that are computed
  for (size_t m = 0; m < mounts.size(); ++m)
    for (size_t s = 0; s < opt.sizes.size(); ++s)
      for (size_t k = 0; k < classes.size(); ++k) {
        const size_t first = cells.size();
        for (size_t b = 0; b < opt.bins.size(); ++b) {
          Cell c;
          c.mount = m, c.size = s, c.cls = k, c.bin = opt.bins[b];
          c.cabinet = mounted(sizeCabinet(opt.sizes[s]), mounts[m].x, mounts[m].z);
          c.floor = floorGrid(c.cabinet, opt.grid);
          c.outcome.assign(static_cast<size_t>(c.floor.nx) * c.floor.ny, 0);
          c.rrt.assign(c.outcome.size(), 0);
          if (classes[k].shape == ShapeType::kCylinder && b > 0) {
            c.source = static_cast<int>(first);
          } else if (c.bin >= kYawBins / 2) {
            const auto same = std::find(opt.bins.begin(), opt.bins.end(), c.bin - kYawBins / 2);
            if (same != opt.bins.end()) c.source = static_cast<int>(first + (same - opt.bins.begin()));
          }
          if (c.source < 0) computed.push_back(static_cast<int>(cells.size()));
          cells.push_back(std::move(c));
        }
      }
  struct Task {
    int cell, ix, iy;
  };
  std::vector<Task> tasks;
  for (int ci : computed)
    for (int ix = 0; ix < cells[ci].floor.nx; ++ix)
      for (int iy = 0; iy < cells[ci].floor.ny; ++iy) tasks.push_back({ci, ix, iy});

  const GraspSetParams grasps = opt.old_grasps ? oldGraspSet() : GraspSetParams();
  retrieval_planner::GraspChoice choice;
  choice.kept = opt.kept;
  choice.ompl_fallback = opt.rrt;
  const AloneRetrievalCheck checker(grasps, opt.resolution, opt.budget, choice);
  std::printf("reach survey: %zu mount(s), sizes", mounts.size());
  for (const auto& s : opt.sizes) {
    const Cabinet c = sizeCabinet(s);
    std::printf(" %s %.2f x %.2f x %.2f", s.c_str(), c.depth, c.width, c.height);
  }
  std::printf(", %zu classes, %zu yaw bins (yaw uniform inside its bin, seed %llu), grid %.3f m, %s grasp set,\n"
              "f_orp keeps %d reaches%s, %zu floor positions to check (a cylinder once for all bins, a box's bins 4-7 = 0-3), %d threads\n",
              classes.size(), opt.bins.size(), static_cast<unsigned long long>(opt.seed), opt.grid,
              opt.old_grasps ? "old" : "new", opt.kept, opt.rrt ? "" : " (no RRTConnect fallback)", tasks.size(), opt.threads);
  std::fflush(stdout);

  // Workers pull tasks; the main thread prints progress on stderr.
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::atomic<size_t> next{0}, done{0};
  // Simulator refusals of f_orp paths: per kind (the message without its numbers), how often, and
  // the first case in full; CPU seconds per outcome.
  struct Refusal {
    int count = 0;
    std::string example;
  };
  std::map<std::string, Refusal> refusals;
  double cpu_by_outcome[kNumOutcomes] = {0.0};
  int n_by_outcome[kNumOutcomes] = {0};
  std::mutex stats_mutex;
  std::vector<std::thread> workers;
  for (int t = 0; t < opt.threads; ++t)
    workers.emplace_back([&] {
      for (size_t i = next++; i < tasks.size(); i = next++) {
        const Task& task = tasks[i];
        Cell& c = cells[task.cell];
        const double yaw = yawInBin(opt.seed, c.cls, c.bin, task.ix, task.iy);
        const CheckResult r = checker.check(c.cabinet, classes[c.cls], {c.floor.x(task.ix), c.floor.y(task.iy), yaw});
        const size_t k = static_cast<size_t>(task.ix) * c.floor.ny + task.iy;
        c.outcome[k] = static_cast<uint8_t>(r.outcome);
        c.rrt[k] = r.rrt;
        std::lock_guard<std::mutex> lock(stats_mutex);
        cpu_by_outcome[static_cast<int>(r.outcome)] += r.cpu_seconds;
        ++n_by_outcome[static_cast<int>(r.outcome)];
        if (!r.why.empty()) {
          const std::string kind = std::string(outcomeName(r.outcome)) + ": " + r.why.substr(0, r.why.find(" ("));
          Refusal& f = refusals[kind];
          if (f.count++ == 0) f.example = describe(opt.sizes[c.size], c.cabinet, classes[c.cls], c.floor.x(task.ix),
                                                     c.floor.y(task.iy), yaw, r);
        }
        ++done;
      }
    });
  for (double printed = -1e9; done < tasks.size();) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const size_t d = done;
    if (elapsed() - printed < 2.0 && d < tasks.size()) continue;
    printed = elapsed();
    const double t = elapsed();
    std::fprintf(stderr, "\r%zu / %zu positions, %.0f s, %.1f ms each, about %.0f s left   ", d, tasks.size(), t,
                 d ? 1e3 * t / d : 0.0, d ? t / d * (tasks.size() - d) : 0.0);
  }
  for (auto& w : workers) w.join();
  const double wall = elapsed();
  std::fprintf(stderr, "\n");
  for (Cell& c : cells)
    if (c.source >= 0) {
      c.outcome = cells[c.source].outcome;
      c.rrt = cells[c.source].rrt;
    }

  auto cellAt = [&](size_t m, size_t s, size_t k, size_t b) -> const Cell& {
    return cells[((m * opt.sizes.size() + s) * classes.size() + k) * opt.bins.size() + b];
  };
  auto summarise = [&](size_t m, size_t s) {
    SizeSummary r;
    r.classes = classes.size();
    for (size_t k = 0; k < classes.size(); ++k) {
      bool every_bin = true;
      double region = 0.0;
      for (size_t b = 0; b < opt.bins.size(); ++b) {
        const Counts n = count(cellAt(m, s, k, b));
        r.share += n.share();
        r.region_share += n.regionShare();
        region += n.regionShare();
        every_bin = every_bin && n.retrievable > 0;
      }
      r.min_region_class = std::min(r.min_region_class, region / opt.bins.size());
      r.classes_every_bin += every_bin;
    }
    const double n = static_cast<double>(classes.size() * opt.bins.size());
    r.share /= n;
    r.region_share /= n;
    return r;
  };

  // Per mount: the mean share per size and of both.
  std::printf("\n%8s %8s |", "opening", "floor");
  for (const auto& s : opt.sizes) std::printf(" %-28s |", (s + ": all % / region % / classes").c_str());
  std::printf(" mean of sizes\n");
  size_t best = 0;
  double best_mean = -1.0;
  for (size_t m = 0; m < mounts.size(); ++m) {
    std::printf("%8.2f %8.2f |", mounts[m].x, mounts[m].z);
    double mean = 0.0;
    for (size_t s = 0; s < opt.sizes.size(); ++s) {
      const SizeSummary r = summarise(m, s);
      std::printf(" %s / %s / %2d of %2d every bin |", pct(r.share).c_str(), pct(r.region_share).c_str(),
                  r.classes_every_bin, r.classes);
      mean += r.share / opt.sizes.size();
    }
    std::printf(" %s\n", pct(mean).c_str());
    if (mean > best_mean + 1e-12) best_mean = mean, best = m;
  }
  std::printf("(share = retrievable floor positions / positions where the object stands, mean over classes x bins;\n"
              " region = the front 70 %% of the depth x the middle 80 %% of the width)\n");

  for (size_t m = 0; m < mounts.size(); ++m) {
    if (!opt.tables && !(opt.maps && m == best)) continue;
    for (size_t s = 0; s < opt.sizes.size(); ++s) {
      const Cabinet& cab = cellAt(m, s, 0, 0).cabinet;
      std::printf("\nmount x=%.2f z=%.2f, %s cabinet %.2f x %.2f x %.2f: %% of floor positions retrievable\n",
                  mounts[m].x, mounts[m].z, opt.sizes[s].c_str(), cab.depth, cab.width, cab.height);
      std::printf("%-16s", "class");
      for (int b : opt.bins) std::printf(" %3d-%3d", 45 * b, 45 * b + 45);
      std::printf(" |  mean region  rrt\n");
      int by_outcome[kNumOutcomes] = {0};
      for (size_t k = 0; k < classes.size(); ++k) {
        std::printf("%-16s", classes[k].name.c_str());
        double mean = 0.0, region = 0.0;
        int rrt = 0;
        for (size_t b = 0; b < opt.bins.size(); ++b) {
          const Counts n = count(cellAt(m, s, k, b));
          std::printf("   %s", pct(n.share()).c_str());
          mean += n.share() / opt.bins.size();
          region += n.regionShare() / opt.bins.size();
          rrt += n.rrt;
          if (cellAt(m, s, k, b).source < 0)
            for (int o = 0; o < kNumOutcomes; ++o) by_outcome[o] += n.by_outcome[o];
        }
        std::printf(" | %s  %s %4d\n", pct(mean).c_str(), pct(region).c_str(), rrt);
      }
      std::printf("checked positions by outcome:");
      for (int o = 0; o < kNumOutcomes; ++o) std::printf(" %s %d", outcomeName(static_cast<Outcome>(o)), by_outcome[o]);
      std::printf("\n");
    }
  }
  std::printf("\nCPU per check by outcome:");
  for (int o = 0; o < kNumOutcomes; ++o)
    if (n_by_outcome[o]) std::printf(" %s %.1f ms (%d)", outcomeName(static_cast<Outcome>(o)), 1e3 * cpu_by_outcome[o] / n_by_outcome[o], n_by_outcome[o]);
  std::printf("\n");
  if (!refusals.empty()) {
    std::printf("\nsimulator refusals of f_orp paths, by kind: count, first case\n");
    for (const auto& [kind, f] : refusals) std::printf("  %6d  %s\n          %s\n", f.count, kind.c_str(), f.example.c_str());
  }

  if (opt.maps) {
    const size_t m = best;
    for (size_t s = 0; s < opt.sizes.size(); ++s) {
      const Cell& first = cellAt(m, s, 0, 0);
      const FloorGrid& g = first.floor;
      std::printf("\nmap, mount x=%.2f z=%.2f, %s cabinet: per position the share of (class, bin) retrievable in\n"
                  "tenths (0-9, # = all), '.' nothing stands there; rows from the opening (top) to the back, +y left;\n"
                  "'|' and '-' bound the goal region (front 70 %% x middle 80 %%)\n",
                  mounts[m].x, mounts[m].z, opt.sizes[s].c_str());
      for (int ix = 0; ix < g.nx; ++ix) {
        std::string row;
        for (int iy = g.ny - 1; iy >= 0; --iy) {
          int placed = 0, ok = 0;
          for (size_t k = 0; k < classes.size(); ++k)
            for (size_t b = 0; b < opt.bins.size(); ++b) {
              const Outcome o = static_cast<Outcome>(cellAt(m, s, k, b).outcome[static_cast<size_t>(ix) * g.ny + iy]);
              placed += o != Outcome::kNotPlaced;
              ok += o == Outcome::kRetrievable;
            }
          // Column separators where the goal region's width starts and ends (the same in every row).
          const bool band = inGoalRegion(first.cabinet, 0.0, g.y(iy));
          if (band && !(iy + 1 < g.ny && inGoalRegion(first.cabinet, 0.0, g.y(iy + 1)))) row += '|';
          row += placed == 0 ? '.' : ok == placed ? '#' : static_cast<char>('0' + std::min(9, 10 * ok / placed));
          if (band && !(iy >= 1 && inGoalRegion(first.cabinet, 0.0, g.y(iy - 1)))) row += '|';
        }
        std::printf("  x=%.2f %s\n", g.x(ix), row.c_str());
        if (inGoalRegion(first.cabinet, g.x(ix), 0.0) && !inGoalRegion(first.cabinet, g.x(ix) + g.grid, 0.0))
          std::printf("  %s\n", std::string(row.size() + 7, '-').c_str());
      }
      for (size_t k = 0; k < classes.size(); ++k) {
        std::printf("\n  %s, %s cabinet: yaw bins retrievable (of %zu), '.' it does not stand there\n",
                    classes[k].name.c_str(), opt.sizes[s].c_str(), opt.bins.size());
        for (int ix = 0; ix < g.nx; ++ix) {
          std::string row;
          for (int iy = g.ny - 1; iy >= 0; --iy) {
            int ok = 0;
            bool placed = false;
            for (size_t b = 0; b < opt.bins.size(); ++b) {
              const Outcome o = static_cast<Outcome>(cellAt(m, s, k, b).outcome[static_cast<size_t>(ix) * g.ny + iy]);
              placed = placed || o != Outcome::kNotPlaced;
              ok += o == Outcome::kRetrievable;
            }
            row += placed ? static_cast<char>('0' + ok) : '.';
          }
          std::printf("  x=%.2f %s\n", g.x(ix), row.c_str());
        }
      }
    }
  }

  // RESULT: the best mount (the only one with one mount).
  std::printf("\nbest mount: opening %.2f m in front of the base, floor %.2f m above it\n", mounts[best].x,
              mounts[best].z);
  std::printf("RESULT mounts=%zu best_x=%.3f best_z=%.3f best_mean_share=%.4f", mounts.size(), mounts[best].x,
              mounts[best].z, best_mean);
  for (size_t s = 0; s < opt.sizes.size(); ++s) {
    const SizeSummary r = summarise(best, s);
    std::printf(" %s_share=%.4f %s_region_share=%.4f %s_min_class_region_share=%.4f %s_classes_every_bin=%d/%d",
                opt.sizes[s].c_str(), r.share, opt.sizes[s].c_str(), r.region_share, opt.sizes[s].c_str(),
                r.min_region_class, opt.sizes[s].c_str(), r.classes_every_bin, r.classes);
  }
  std::printf(" positions=%zu wall_s=%.1f\n", tasks.size(), wall);
  return 0;
}
