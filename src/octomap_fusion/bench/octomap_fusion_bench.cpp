// Insertion speed and agreement against stock OctoMap (DESIGN.md §8): the same cloud and origin go
// into octomap::OcTree::insertPointCloud and into the fusion core's filter + ray inserter, at 1 cm in
// the large cabinet; every cabinet cell's free/occupied/unobserved state is compared.
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "octomap_fusion/cloud_filter.h"
#include "octomap_fusion/fusion.h"
#include "octomap_fusion/octree_export.h"
#include "octomap_fusion/ray_inserter.h"
#include "synthetic_camera.h"

#ifdef OCTOMAP_FUSION_HAVE_SIM
#include "ur5e_bullet_sim/floating_arm.h"
#include "ur5e_bullet_sim/example_scenes.h"
#include "ur5e_bullet_sim/sim_world.h"
#endif

using namespace octomap_fusion;
using retrieval_core::CellState;
using retrieval_core::WorldModel;

namespace {

double medianSeconds(int repeats, const std::function<void()>& run) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto a = std::chrono::steady_clock::now();
    run();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

void configure(octomap::OcTree& tree, const retrieval_core::OccupancyParams& p) {
  tree.setProbHit(p.prob_hit);
  tree.setProbMiss(p.prob_miss);
  tree.setClampingThresMin(p.clamping_thres_min);
  tree.setClampingThresMax(p.clamping_thres_max);
  tree.setOccupancyThres(p.occupancy_thres);
}

CellState octomapState(const octomap::OcTree& tree, const Eigen::Vector3d& c) {
  const octomap::OcTreeNode* node = tree.search(c.x(), c.y(), c.z());
  if (!node) return CellState::kUnobserved;
  return tree.isNodeOccupied(node) ? CellState::kOccupied : CellState::kFree;
}

}  // namespace

int main(int argc, char** argv) {
  // `--scene cluttered`: the simulator's 9-object large scene (0.8 x 1.1 m) instead, to check that the
  // agreement holds elsewhere (memory_mb is then for that cabinet).
  const bool cluttered = argc > 2 && std::string(argv[1]) == "--scene" && std::string(argv[2]) == "cluttered";
  const double res = 0.01;
  const int repeats = 7;
  retrieval_core::Scene scene = octomap_fusion_test::benchScene(true);
#ifdef OCTOMAP_FUSION_HAVE_SIM
  if (cluttered) scene = ur5e_bullet_sim::clutteredLargeScene();
#else
  if (cluttered) std::printf("no simulator built: using the bench scene\n");
#endif
  // Sensor in front of the opening, about 0.45 m from the nearest objects.
  const Eigen::Isometry3d view = octomap_fusion_test::lookAt({-0.12, 0.0, 0.32}, {0.40, 0.0, 0.08});
  retrieval_core::LabelledCloud cloud;
  const char* source = "synthetic ray caster";
#ifdef OCTOMAP_FUSION_HAVE_SIM
  try {
    // A free-flying camera puts the simulator's wrist camera exactly at `sensor`.
    auto arm = std::make_shared<ur5e_bullet_sim::FloatingArm>();
    ur5e_bullet_sim::SimWorld world(scene, arm);
    world.setJoints(ur5e_bullet_sim::FloatingArm::toJoints(scene.cabinet.pose() * view));
    cloud = world.capture(retrieval_core::CameraIntrinsics::wristCamera(0.25));
    source = "simulator (SimWorld::capture)";
  } catch (const std::exception& e) {
    std::printf("simulator unavailable for this scene (%s): using the synthetic ray caster\n", e.what());
  }
#endif
  if (cloud.points.empty()) cloud = octomap_fusion_test::render(scene, view);
  const Eigen::Isometry3d sensor = scene.cabinet.pose().inverse() * cloud.sensor_in_base;

  // Stock OctoMap gets the very same points, in the cabinet frame so that both grids align.
  octomap::Pointcloud pc;
  const Eigen::Isometry3f sensor_f = sensor.cast<float>();  // the very transform the filter applies
  for (const auto& p : cloud.points) {
    const Eigen::Vector3f q = sensor_f * p;
    pc.push_back(q.x(), q.y(), q.z());
  }
  const Eigen::Vector3d o = sensor.translation();
  const octomap::point3d origin(o.x(), o.y(), o.z());
  const retrieval_core::OccupancyParams params;

  octomap::OcTree stock(res);
  const double t_stock = medianSeconds(repeats, [&] {
    stock.clear();
    configure(stock, params);
    stock.insertPointCloud(pc, origin, -1.0, false, false);
  });
  octomap::OcTree stock_discrete(res);
  const double t_stock_discrete = medianSeconds(repeats, [&] {
    stock_discrete.clear();
    configure(stock_discrete, params);
    stock_discrete.insertPointCloud(pc, origin, -1.0, false, true);
  });

  struct Row {
    const char* name;
    FilterParams filter;
    InsertParams insert;
    double seconds = 0.0, filter_seconds = 0.0, agreement = 0.0, agreement_observed = 0.0;
    size_t confusion[3][3] = {};
    FilterStats fstats = {};
    InsertStats istats = {};
  };
  FilterParams exact_surfaces;  // a return on a wall plane counts in the cell it falls in, as octomap does
  exact_surfaces.surface_tolerance = 0.0;
  InsertParams every_ray, half_cell, two_threads;
  two_threads.threads = 2;
  every_ray.dedupe_subdivision = 0;
  half_cell.dedupe_subdivision = 2;
  std::vector<Row> rows = {{"fusion, node defaults", FilterParams(), InsertParams()},
                           {"fusion, octomap surface semantics", exact_surfaces, InsertParams()},
                           {"fusion, octomap surface semantics, 2 threads", exact_surfaces, two_threads},
                           {"fusion, octomap semantics, every ray", exact_surfaces, every_ray},
                           {"fusion, octomap semantics, 1 ray per 1/2 cell", exact_surfaces, half_cell}};
  WorldModel map(scene.cabinet, res, params);
  RayInserter inserter;
  for (Row& row : rows) {
    row.seconds = medianSeconds(repeats, [&] {
      map = WorldModel(scene.cabinet, res, params);
      const auto a = std::chrono::steady_clock::now();
      const FilteredCloud rays = filterCloud(cloud, sensor, scene.cabinet, row.filter, &row.fstats);
      row.filter_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
      row.istats = inserter.insert(rays, map, row.insert);
    });
    size_t agree = 0, observed_either = 0, agree_observed = 0;
    const auto& g = map.grid();
    for (uint32_t c = 0; c < g.size(); ++c) {
      const CellState a = map.state(c), b = octomapState(stock, g.centre(c));
      ++row.confusion[static_cast<int>(a)][static_cast<int>(b)];
      agree += a == b;
      if (a != CellState::kUnobserved || b != CellState::kUnobserved) {
        ++observed_either;
        agree_observed += a == b;
      }
    }
    row.agreement = static_cast<double>(agree) / g.size();
    row.agreement_observed = observed_either ? static_cast<double>(agree_observed) / observed_either : 1.0;
  }
  // The same comparison for stock OctoMap's own discretised mode, for scale.
  size_t agree_discrete = 0;
  const auto& g = map.grid();
  for (uint32_t c = 0; c < g.size(); ++c)
    agree_discrete += octomapState(stock_discrete, g.centre(c)) == octomapState(stock, g.centre(c));

  // The whole core step the node runs per cloud (filter, rays, objects), and the octree it publishes.
  std::map<uint32_t, LabelInfo> table;
  for (size_t i = 0; i < scene.objects.size(); ++i)
    table[retrieval_core::Scene::labelOf(i)] = {scene.objects[i].name, scene.objects[i].cls};
  size_t objects_found = 0, octree_bytes = 0;
  const double t_fusion = medianSeconds(repeats, [&] {
    Fusion fusion(scene.cabinet, FusionParams());
    fusion.setLabelTable(table);
    fusion.insert(cloud, sensor);
    objects_found = fusion.map().objects.size();
    map = fusion.map();
  });
  const double t_export = medianSeconds(repeats, [&] { octree_bytes = binaryData(*toOcTree(map)).size(); });

  // Map memory: one float log-odds and one state byte per cell, plus the inserter's scan stamps.
  const double memory_mb = (g.size() * (sizeof(float) + sizeof(uint8_t)) + inserter.memoryBytes()) / 1048576.0;

  std::printf("cloud: %zu points from the %s (sensor pose from the cloud), large cabinet %.2f x %.2f x %.2f m, %d x %d x %d cells at %.0f cm\n",
              cloud.points.size(), source, scene.cabinet.depth, scene.cabinet.width, scene.cabinet.height, g.nx,
              g.ny, g.nz, res * 100);
  std::printf("\n%-46s %10s %12s %9s %10s %10s %10s\n", "method (median of 7 runs)", "time [ms]", "points/s",
              "speedup", "rays cast", "agreement", "(observed)");
  std::printf("%-46s %10.2f %12.0f %9.2f %10zu %10s %10s\n", "octomap insertPointCloud", 1e3 * t_stock,
              cloud.points.size() / t_stock, 1.0, pc.size(), "1", "1");
  std::printf("%-46s %10.2f %12.0f %9.2f %10s %10.5f %10s\n", "octomap insertPointCloud (discretize)",
              1e3 * t_stock_discrete, cloud.points.size() / t_stock_discrete, t_stock / t_stock_discrete, "-",
              static_cast<double>(agree_discrete) / g.size(), "-");
  for (const Row& row : rows)
    std::printf("%-46s %10.2f %12.0f %9.2f %10zu %10.5f %10.5f\n", row.name, 1e3 * row.seconds,
                cloud.points.size() / row.seconds, t_stock / row.seconds, row.istats.cast, row.agreement,
                row.agreement_observed);
  std::printf("%-46s %10.2f %12.0f   (%zu of %zu objects reported)\n", "new map + Fusion::insert (filter, rays, objects)",
              1e3 * t_fusion, cloud.points.size() / t_fusion, objects_found, scene.objects.size());
  std::printf("%-46s %10.2f   (%zu bytes)\n", "octree export for /octomap_binary", 1e3 * t_export, octree_bytes);
  const char* names[3] = {"unobserved", "free", "occupied"};
  for (const Row& row : rows) {
    std::printf("\n%s: filter %.2f ms; %zu surface returns, %zu cropped, %zu blocked by walls\n", row.name,
                1e3 * row.filter_seconds, row.fstats.surface, row.fstats.cropped, row.istats.blocked_by_wall);
    std::printf("  %-12s %12s %12s %12s   (rows: fusion, columns: octomap)\n", "", "unobserved", "free", "occupied");
    for (int a = 0; a < 3; ++a)
      std::printf("  %-12s %12zu %12zu %12zu\n", names[a], row.confusion[a][0], row.confusion[a][1],
                  row.confusion[a][2]);
  }
  std::printf("\nmemory: fusion map %.2f MB (large cabinet, 1 cm), octomap tree %.2f MB\n", memory_mb,
              stock.memoryUsage() / 1048576.0);
  // The RESULT compares like with like: octomap semantics for returns on the walls (row 2). The node's
  // default (row 1) differs only in refusing to mark floor and wall cells occupied by the cabinet itself.
  const Row& result = rows[1];
  std::printf("RESULT speedup=%.2f agreement=%.5f points_per_s=%.0f memory_mb=%.2f default_agreement=%.5f\n",
              t_stock / result.seconds, result.agreement, cloud.points.size() / result.seconds, memory_mb,
              rows[0].agreement);
  return 0;
}
