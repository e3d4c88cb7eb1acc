// Reachability survey for the default cabinet placement: for the largest and the smallest cabinet
// and candidate placements (opening distance in front of the base, floor height relative to the
// base), the fraction of floor positions where a side grasp at 0.08 m height is reachable
// (reachability.h), over the whole floor and over the front 70 % of the depth x middle 60 % of the
// width. Then a map of the chosen default placement.
//   retrieval_core_reachability [--grid 0.02] [--map-grid 0.01]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "retrieval_core/reachability.h"
#include "retrieval_core/scene_file.h"

using namespace retrieval_core;

namespace {

constexpr double kGraspHeight = 0.08;
constexpr double kProbeRadius = 0.03;  // a can-sized probe, grasped at half its height

struct Survey {
  int total = 0, reached = 0, region_total = 0, region_reached = 0;
  double fraction() const { return total ? double(reached) / total : 0.0; }
  double regionFraction() const { return region_total ? double(region_reached) / region_total : 0.0; }
};

bool inRegion(const Cabinet& c, double x, double y) { return x <= 0.7 * c.depth && std::abs(y) <= 0.3 * c.width; }

Survey survey(const UR5eModel& model, const Cabinet& cabinet, double grid, bool print_map) {
  SceneObject probe;
  probe.name = "probe";
  probe.cls = "probe";
  probe.shape = ShapeType::kCylinder;
  probe.size = Eigen::Vector3d(2 * kProbeRadius, 2 * kProbeRadius, 2 * kGraspHeight);
  const ReachabilityParams params;
  Survey s;
  const int nx = static_cast<int>((cabinet.depth - 2 * kProbeRadius) / grid + 1e-9) + 1;
  const int ny = static_cast<int>((cabinet.width - 2 * kProbeRadius) / grid + 1e-9) + 1;
  std::vector<double> deepest(ny, -1.0);  // per column: depth up to which every point is reachable
  std::vector<bool> column_open(ny, true);
  for (int ix = 0; ix < nx; ++ix) {
    std::string row;
    const double x = kProbeRadius + ix * grid;
    for (int iy = ny - 1; iy >= 0; --iy) {  // printed left (+y) to right (-y), as seen from the robot
      const double y = -0.5 * cabinet.width + kProbeRadius + iy * grid;
      probe.pose = {x, y, 0.0};
      const bool ok = !reachableGrasps(model, cabinet, probe, params, true).empty();
      ++s.total;
      s.reached += ok;
      if (inRegion(cabinet, x, y)) ++s.region_total, s.region_reached += ok;
      if (column_open[iy] && ok) deepest[iy] = x;
      if (!ok) column_open[iy] = false;
      row += ok ? (inRegion(cabinet, x, y) ? '#' : '+') : (inRegion(cabinet, x, y) ? 'X' : '.');
    }
    if (print_map) std::printf("  x=%.3f %s\n", x, row.c_str());
  }
  if (print_map) {
    double min_deep_middle = 1e9;
    for (int iy = 0; iy < ny; ++iy) {
      const double y = -0.5 * cabinet.width + kProbeRadius + iy * grid;
      if (std::abs(y) <= 0.3 * cabinet.width) min_deep_middle = std::min(min_deep_middle, deepest[iy]);
    }
    std::printf("  (#/+ reachable inside/outside the front-70%% x middle-60%% region, X/. not reachable)\n");
    std::printf("  every position reachable from the opening to x = %.3f m (%.0f %% of the depth) across the "
                "middle 60 %% of the width\n",
                min_deep_middle + kProbeRadius, 100.0 * (min_deep_middle + kProbeRadius) / cabinet.depth);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  double grid = 0.02, map_grid = 0.01;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--grid") && i + 1 < argc) {
      grid = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--map-grid") && i + 1 < argc) {
      map_grid = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--grid METRES] [--map-grid METRES]\n", argv[0]);
      return std::strcmp(argv[i], "--help") ? 2 : 0;
    }
  }
  if (!(grid >= 0.005 && map_grid >= 0.005)) {
    std::fprintf(stderr, "grid sizes must be >= 0.005 m\n");
    return 2;
  }
  const UR5eModel model;
  Cabinet large, small;
  large.depth = 0.9, large.width = 1.2, large.height = 0.55;
  small.depth = 0.5, small.width = 0.8, small.height = 0.40;

  std::printf("grasp height %.2f m, grid %.3f m; region = front 70%% of depth x middle 60%% of width\n",
              kGraspHeight, grid);
  std::printf("%8s %8s | %-22s | %-22s\n", "opening", "floor", "large: all / region", "small: all / region");
  for (double x : {0.15, 0.20, 0.25, 0.30, 0.35}) {
    for (double z : {-0.10, -0.05, 0.0, 0.05}) {
      Cabinet l = large, s = small;
      l.x = s.x = x;
      l.z = s.z = z;
      const Survey a = survey(model, l, grid, false), b = survey(model, s, grid, false);
      std::printf("%8.2f %8.2f | %9.1f%% / %8.1f%% | %9.1f%% / %8.1f%%\n", x, z, 100 * a.fraction(),
                  100 * a.regionFraction(), 100 * b.fraction(), 100 * b.regionFraction());
      std::fflush(stdout);
    }
  }
  for (const Cabinet* c : {&large, &small}) {
    const Cabinet placed = defaultCabinetPlacement(*c);
    std::printf("\ndefault placement x=%.3f y=%.3f z=%.3f yaw=%.3f, cabinet %.2f x %.2f x %.2f, grid %.3f m:\n",
                placed.x, placed.y, placed.z, placed.yaw, placed.depth, placed.width, placed.height, map_grid);
    const Survey s = survey(model, placed, map_grid, true);
    std::printf("  reachable: %.1f %% of all %d floor positions, %.1f %% of the %d in the region\n",
                100 * s.fraction(), s.total, 100 * s.regionFraction(), s.region_total);
    std::printf("RESULT cabinet=%s reachable_all=%.4f reachable_region=%.4f\n", c == &large ? "large" : "small",
                s.fraction(), s.regionFraction());
  }
  return 0;
}
