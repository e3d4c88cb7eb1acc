// retrieval_viz_bench (DESIGN.md §8, no roscore): how long a 1280x720 snapshot of a retrieval takes
// (scene from markers, drawing with OSMesa/llvmpipe, labels, PNG file), against the same scene with
// every cube drawn by naive immediate-mode calls (glBegin/glEnd per cube, all six faces), measured
// in the same run. The scene: a generated large cabinet, the robot at its home configuration from
// the URDF, the map (occupied cells, an unobserved back third), the objects with labels, V_target
// and three pick volumes, six view frusta and two moves.
//   rosrun retrieval_viz retrieval_viz_bench [--repeats N] [--out FILE.png]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "retrieval_core/scene_generator.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_ros/marker_builders.h"
#include "retrieval_viz/renderer.h"

using namespace retrieval_viz;
using retrieval_core::CellState;
using retrieval_core::VoxelSet;
using retrieval_ros::MarkerData;

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The cells of a box (cabinet frame), as a corridor in front of an object.
VoxelSet corridor(const retrieval_core::CabinetGrid& g, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::vector<uint32_t> cells;
  for (uint32_t c = 0; c < g.size(); ++c) {
    const Eigen::Vector3d p = g.centre(c);
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) cells.push_back(c);
  }
  return VoxelSet(std::move(cells));
}

struct BenchScene {
  retrieval_core::Cabinet cabinet;
  std::vector<MarkerData> markers;  // cabinet frame
  std::map<std::string, Eigen::Isometry3d> links;
};

BenchScene makeScene(const RobotModel& robot) {
  // The easy style: the scene this bench was first measured on, so that its figures stay comparable.
  const retrieval_core::Scene scene =
      retrieval_core::generateScene(3, retrieval_core::SceneSize::kLarge, retrieval_core::SceneStyle::kEasy);
  BenchScene b;
  b.cabinet = scene.cabinet;
  retrieval_core::WorldModel map = retrieval_core::WorldModel::fromScene(scene, 0.01);
  const auto& g = map.grid();
  for (uint32_t c = 0; c < g.size(); ++c)
    if (g.centre(c).x() > 0.66 * scene.cabinet.depth && map.state(c) == CellState::kFree)
      map.setState(c, CellState::kUnobserved);
  b.markers = mapMarkers(map, 4);
  std::vector<VoxelSet> picks;
  std::vector<retrieval_ros::MoveArrow> moves;
  for (size_t i = 0; i < scene.objects.size() && picks.size() < 4; ++i) {
    const auto& o = scene.objects[i].pose;
    picks.push_back(corridor(g, {0.0, o.y - 0.07, 0.02}, {o.x, o.y + 0.07, 0.2}));
    moves.push_back({{o.x, o.y, 0.03}, {o.x * 0.5, -o.y, 0.03}, scene.objects[i].name});
  }
  const VoxelSet v_target = picks.front();
  std::vector<const VoxelSet*> pick_volumes;
  for (size_t i = 1; i < picks.size(); ++i) pick_volumes.push_back(&picks[i]);
  const auto swept = retrieval_ros::sweptVolumeMarkers(g, v_target, pick_volumes);
  b.markers.insert(b.markers.end(), swept.begin(), swept.end());
  moves.resize(2);
  const auto arrows = retrieval_ros::moveMarkers(moves);
  b.markers.insert(b.markers.end(), arrows.begin(), arrows.end());
  std::vector<retrieval_ros::ViewMarker> views;
  for (int v = 0; v < 6; ++v) {
    const Eigen::Vector3d eye(-0.15, -0.3 + 0.12 * v, scene.cabinet.height + 0.1);
    const Eigen::Vector3d z = (Eigen::Vector3d(0.4, 0.0, 0.05) - eye).normalized();
    const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
    retrieval_ros::ViewMarker view;
    view.camera.linear() << x, z.cross(x), z;
    view.camera.translation() = eye;
    view.colour = {0.0f, 0.8f, 0.8f, 0.9f};
    views.push_back(view);
  }
  const auto frusta = retrieval_ros::viewpointFrusta(views, retrieval_core::CameraIntrinsics::wristCamera(), 0.1);
  b.markers.insert(b.markers.end(), frusta.begin(), frusta.end());
  const retrieval_core::UR5eModel model;
  const retrieval_core::JointVector home = model.homeConfiguration();
  std::map<std::string, double> joints;
  for (int j = 0; j < retrieval_core::kNumJoints; ++j) joints[retrieval_core::UR5eModel::jointNames()[j]] = home[j];
  b.links = robot.linkPoses(joints);
  return b;
}

RenderScene sceneOf(const BenchScene& b, const RobotModel& robot) {
  RenderScene s;
  addRobot(robot, b.links, &s);
  addCabinet(b.cabinet, &s);
  for (const MarkerData& m : b.markers) addMarker(m, b.cabinet.pose(), &s);
  return s;
}

struct Timing {
  double scene = 0, draw = 0, png = 0;
  double total() const { return scene + draw + png; }
};

}  // namespace

int main(int argc, char** argv) {
  int repeats = 7;
  std::string out = "/tmp/retrieval_viz_bench.png";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
      out = argv[++i];
    else {
      std::fprintf(stderr, "usage: retrieval_viz_bench [--repeats N] [--out FILE.png]\n");
      return 2;
    }
  }
  std::ifstream urdf_file(RETRIEVAL_URDF_PATH);
  std::stringstream urdf;
  urdf << urdf_file.rdbuf();
  RobotModel robot;
  std::string error;
  if (!RobotModel::fromUrdf(urdf.str(), false, &robot, &error)) {
    std::fprintf(stderr, "retrieval_viz_bench: %s\n", error.c_str());
    return 1;
  }
  const BenchScene bench = makeScene(robot);
  ViewOptions vo;  // 1280 x 720
  const ViewCamera camera = frontView(bench.cabinet, vo);
  RenderOptions batched;
  batched.font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  RenderOptions immediate = batched;
  immediate.immediate_batches = true;

  Renderer renderer;
  Image picture;
  RenderStats stats, stats_immediate;
  auto run = [&](const RenderOptions& options, RenderStats* st, Image* image) {
    Timing t;
    Clock::time_point c = Clock::now();
    const RenderScene s = sceneOf(bench, robot);
    t.scene = since(c);
    c = Clock::now();
    if (!renderer.render(s, camera, options, image, &error, st)) {
      std::fprintf(stderr, "retrieval_viz_bench: %s\n", error.c_str());
      std::exit(1);
    }
    t.draw = since(c);
    c = Clock::now();
    if (!writePng(*image, out, &error)) {
      std::fprintf(stderr, "retrieval_viz_bench: %s\n", error.c_str());
      std::exit(1);
    }
    t.png = since(c);
    return t;
  };
  run(batched, &stats, &picture);  // warm-up: context, meshes, font
  std::vector<double> scene_s, draw_s, png_s, total_s, draw_immediate_s, total_immediate_s;
  Image immediate_picture;
  for (int r = 0; r < repeats; ++r) {  // interleaved, so that load on the shared machine hits both alike
    const Timing a = run(batched, &stats, &picture);
    const Timing b = run(immediate, &stats_immediate, &immediate_picture);
    scene_s.push_back(a.scene), draw_s.push_back(a.draw), png_s.push_back(a.png), total_s.push_back(a.total());
    draw_immediate_s.push_back(b.draw), total_immediate_s.push_back(b.total());
  }
  run(batched, &stats, &picture);  // leave the batched picture in `out`
  // How far the two pictures differ: the baseline also draws the faces between neighbouring cubes,
  // which shows through translucent volumes only.
  size_t differ = 0;
  for (size_t i = 0; i < picture.rgba.size(); i += 4) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(picture.rgba[i + c] - immediate_picture.rgba[i + c]));
    differ += d > 8;
  }
  const double n_pixels = static_cast<double>(picture.width) * picture.height;

  std::printf(
      "retrieval_viz_bench: %dx%d front view, %d repeats (median), %zu solids, %zu cubes in batches, %zu labels\n",
      camera.width, camera.height, repeats, stats.solids, stats.cubes, stats.labels);
  std::printf("%-34s %10s %10s %12s\n", "", "draw s", "total s", "cube faces");
  std::printf("%-34s %10.4f %10.4f %12zu\n", "batched (vertex arrays, culled)", median(draw_s), median(total_s),
              stats.faces);
  std::printf("%-34s %10.4f %10.4f %12zu\n", "baseline (immediate, per cube)", median(draw_immediate_s),
              median(total_immediate_s), stats_immediate.faces);
  std::printf(
      "batched snapshot: scene %.4f s + draw %.4f s + PNG %.4f s; pixels differing from the baseline: %.2f %%\n",
      median(scene_s), median(draw_s), median(png_s), 100.0 * differ / n_pixels);
  std::printf("picture: %s\n", out.c_str());
  std::printf(
      "RESULT snapshot_s=%.4f draw_s=%.4f baseline_draw_s=%.4f draw_speedup=%.2f snapshot_speedup=%.2f cubes=%zu\n",
      median(total_s), median(draw_s), median(draw_immediate_s), median(draw_immediate_s) / median(draw_s),
      median(total_immediate_s) / median(total_s), stats.cubes);
  return 0;
}
