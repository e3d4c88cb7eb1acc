// viewpoint_service_bench (DESIGN.md §8, issue 14): what choosing a view through the viewpoint_selection
// nodelet's ~select_viewpoint costs the retrieval server per view, against today's in-process
// ViewpointSelector call on the same map, in the same run.
//
// Needs a master and the nodelet with its default parameters, and nothing else publishing the map:
//   roscore -p 11500 &
//   rosrun nodelet nodelet standalone viewpoint_selection/ViewpointSelectionNodelet __name:=viewpoint_selection &
//   rosrun retrieval_planner viewpoint_service_bench [--scenes N] [--views K]
// The bench plays fusion and the driver: per view it publishes the fused map on /octomap_binary (as
// octomap_fusion does), reads it back as the server does, then asks the nodelet through the server's
// adapter (RosViewpointSource: map stamp, joints, seed; the nodelet waits for that map and converts
// it) and the in-process selector with the nodelet's default parameters. Views: IAS-style coverage
// views, then region views on what is still unobserved in the cabinet's back half; each view taken
// is captured in the simulator core and fused. Both answers must agree (same joints, same gain).
// The overhead of a call is its wall time less the selection time the nodelet reports for it
// (transport, (de)serialisation, waiting for the map's conversion): measured within one call, so it
// does not drown in the noise between two selections on a shared machine. Start the nodelet at the
// bench's priority (both under the same `nice`), or the in-process figures are not comparable.
//   --scenes N   generated scenes (paper style), alternately small and large, seeds 1..N (default 4)
//   --views K    views per scene (default 6: the first K/2 coverage, the rest region)
// RESULT: per-view medians in ms: service (the adapter's whole call), inprocess (selectCoverage /
// selectRegion), their ratio; the overhead (median, mean, worst, region views only); the bare ROS
// round trip of a request the nodelet refuses at once (roundtrip, the floor of any service call on
// this machine now); how many views agreed; the server-side map conversion (not overhead: the server
// reads every map anyway).
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "octomap_fusion/octree_export.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_msgs/Octomap.h"
#include "retrieval_ros/cabinet_conversion.h"
#include "retrieval_ros/octree_conversion.h"
#include "viewpoint_selection/viewpoint_selector.h"
// The simulator + fusion sensing backend of viewpoint_selection's tests (bench-only, DESIGN §3).
#include "../../viewpoint_selection/test/sim_fusion_sensing.h"
#include "../src/ros/ros_viewpoint_source.h"

using retrieval_core::CellState;
using retrieval_core::VoxelSet;
using retrieval_core::WorldModel;
using viewpoint_selection::Selection;

namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point since) { return std::chrono::duration<double, std::milli>(Clock::now() - since).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / v.size();
}

bool same(const Selection& a, const Selection& b) {
  if (a.ok != b.ok) return false;
  return !a.ok || ((a.best.joints - b.best.joints).cwiseAbs().maxCoeff() < 1e-12 && a.best.gain == b.best.gain);
}

// Unobserved cells of the back half of the cabinet (x beyond half the depth).
VoxelSet backHalfUnknown(const WorldModel& map) {
  const auto& g = map.grid();
  std::vector<uint32_t> cells;
  const VoxelSet unknown = map.cellsInState(CellState::kUnobserved);
  for (uint32_t c : unknown.cells())
    if (g.centre(c).x() > 0.5 * map.cabinet().depth) cells.push_back(c);
  return VoxelSet(std::move(cells));
}

int usage(const char* why) {
  std::fprintf(stderr, "viewpoint_service_bench: %s\nusage: viewpoint_service_bench [--scenes N] [--views K]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "viewpoint_service_bench");
  int scenes = 4, views = 6;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--scenes" || a == "--views") && i + 1 < argc) {
      (a == "--scenes" ? scenes : views) = std::atoi(argv[++i]);
    } else {
      return usage(("unknown argument '" + a + "'").c_str());
    }
  }
  if (scenes < 1 || views < 1) return usage("--scenes and --views must be >= 1");
  ros::NodeHandle nh;
  const std::string service = "/viewpoint_selection/select_viewpoint";
  if (!ros::service::waitForService(service, ros::Duration(10.0)))
    return usage(("no " + service + ": start the nodelet first (see the file's header)").c_str());
  ros::Publisher cabinet_pub = nh.advertise<retrieval_msgs::Cabinet>("/cabinet", 1, true);
  ros::Publisher map_pub = nh.advertise<retrieval_msgs::Octomap>("/octomap_binary", 1, true);
  const ros::WallTime connect_end = ros::WallTime::now() + ros::WallDuration(10.0);
  while ((cabinet_pub.getNumSubscribers() == 0 || map_pub.getNumSubscribers() == 0) &&
         ros::WallTime::now() < connect_end)
    ros::WallDuration(0.05).sleep();

  const retrieval_core::UR5eModel robot;
  ros::ServiceClient probe_client = nh.serviceClient<retrieval_msgs::SelectViewpoint>(service, true);
  std::vector<double> service_ms, inprocess_ms, overhead_ms, conversion_ms, region_overhead_ms, roundtrip_ms;
  int agree = 0, total = 0;
  std::printf("%-5s %-4s %-8s %8s %11s %13s %11s %5s\n", "scene", "view", "mode", "region", "service ms",
              "in-process ms", "overhead ms", "same");  // overhead: the call less the nodelet's own selection
  for (int n = 1; n <= scenes; ++n) {
    // The driver's default generator style.
    const auto scene =
        retrieval_core::generateScene(n, n % 2 ? retrieval_core::SceneSize::kSmall : retrieval_core::SceneSize::kLarge,
                                      retrieval_core::SceneStyle::kPaper);
    viewpoint_selection::SimFusionSensing backend(scene, robot);
    viewpoint_selection::SelectorParams params;  // the nodelet's defaults (config/viewpoint_selection.yaml)
    params.seed = static_cast<uint64_t>(n);
    viewpoint_selection::ViewpointSelector local(robot, retrieval_core::CameraIntrinsics::wristCamera(0.25), params);
    ros::Time stamp;
    // As the server per goal: one adapter (one connection), the scene's seed sent first.
    retrieval_planner::RosViewpointSource remote(service, static_cast<uint64_t>(n), [&stamp] { return stamp; });
    cabinet_pub.publish(retrieval_ros::toCabinetMsg(scene.cabinet, ros::Time::now()));
    for (int k = 0; k < views; ++k) {
      // As fusion publishes the map after a capture, and as the server reads it back.
      auto msg = boost::make_shared<retrieval_msgs::Octomap>();
      msg->header.frame_id = "cabinet";
      msg->header.stamp = stamp = ros::Time::now();
      msg->binary = true;
      msg->id = "OcTree";
      msg->resolution = backend.map().grid().resolution;
      msg->data = octomap_fusion::binaryData(*octomap_fusion::toOcTree(backend.map()));
      map_pub.publish(msg);
      const Clock::time_point c0 = Clock::now();
      std::string error;
      const auto tree =
          retrieval_ros::readBinaryTree(std::string(msg->data.begin(), msg->data.end()), msg->resolution, &error);
      if (!tree) return usage(error.c_str());
      const WorldModel map = retrieval_ros::worldModelFromOcTree(
          *tree, scene.cabinet, Eigen::Isometry3d::Identity(), backend.map().grid().resolution);
      conversion_ms.push_back(ms(c0));

      const bool coverage = k < (views + 1) / 2;
      const VoxelSet region = coverage ? VoxelSet() : backHalfUnknown(map);
      if (!coverage && region.empty()) break;
      const retrieval_core::JointVector q = backend.currentJoints();
      Clock::time_point t = Clock::now();
      const Selection over_ros = coverage ? remote.selectCoverage(map, q) : remote.selectRegion(map, region, q);
      const double t_service = ms(t);
      if (!remote.unavailable().empty()) return usage(remote.unavailable().c_str());
      // The call less the nodelet's own selection: transport, (de)serialisation, waiting for the map.
      const double overhead = t_service - 1000.0 * remote.lastSelectionTime();
      t = Clock::now();
      const Selection in_process = coverage ? local.selectCoverage(map, q) : local.selectRegion(map, region, q);
      const double t_local = ms(t);
      // The bare ROS round trip on the same connection kind: a request the nodelet refuses at once.
      retrieval_msgs::SelectViewpoint probe;
      t = Clock::now();
      if (!probe_client.call(probe)) return usage("the probe request got no answer");
      roundtrip_ms.push_back(ms(t));
      const bool agreed = same(over_ros, in_process);
      ++total;
      agree += agreed ? 1 : 0;
      service_ms.push_back(t_service);
      inprocess_ms.push_back(t_local);
      overhead_ms.push_back(overhead);
      if (!coverage) region_overhead_ms.push_back(overhead);
      const std::string why_not = agreed ? "" : "  (" + over_ros.message + " | " + in_process.message + ")";
      std::printf("%-5d %-4d %-8s %8zu %11.1f %13.1f %11.2f %5s%s\n", n, k, coverage ? "coverage" : "region",
                  region.size(), t_service, t_local, overhead, agreed ? "yes" : "NO", why_not.c_str());
      std::fflush(stdout);
      if (!in_process.ok) break;
      std::string why;
      if (!backend.moveAndCapture(in_process.best, &why)) break;
    }
  }
  if (total == 0) return usage("no view was selected");
  const double s = median(service_ms), l = median(inprocess_ms);
  std::printf(
      "\n%d views on %d scenes; server-side map conversion (not counted: the server reads the map anyway) "
      "median %.1f ms\n",
      total, scenes, median(conversion_ms));
  std::printf(
      "RESULT views=%d agree=%d service_ms=%.2f inprocess_ms=%.2f overhead_ms=%.2f overhead_mean_ms=%.2f "
      "overhead_max_ms=%.2f region_overhead_ms=%.2f roundtrip_ms=%.2f ratio=%.3f conversion_ms=%.2f\n",
      total, agree, s, l, median(overhead_ms), mean(overhead_ms),
      *std::max_element(overhead_ms.begin(), overhead_ms.end()), median(region_overhead_ms), median(roundtrip_ms),
      l > 0 ? s / l : 0.0, median(conversion_ms));
  return agree == total ? 0 : 1;
}
