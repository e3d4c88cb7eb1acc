#include "retrieval_markers.h"

#include "retrieval_ros/marker_builders.h"
#include "retrieval_ros/marker_conversion.h"

namespace retrieval_planner {

using retrieval_ros::MarkerData;
using retrieval_ros::Rgba;

visualization_msgs::MarkerArray buildRetrievalMarkers(const PipelineResult& result, const std::string& frame,
                                                      const ros::Time& stamp,
                                                      const retrieval_core::CameraIntrinsics& camera) {
  std::vector<MarkerData> markers;
  const auto add = [&](const std::vector<MarkerData>& more) {
    markers.insert(markers.end(), more.begin(), more.end());
  };
  const ReachabilityResult& reach = result.reachability;
  if (reach.ok) {
    std::vector<const VoxelSet*> picks;
    for (const auto& pick : reach.picks) picks.push_back(pick ? &pick->swept : nullptr);
    add(retrieval_ros::sweptVolumeMarkers(result.map.grid(), reach.target.swept, picks));
  }
  std::vector<retrieval_ros::MoveArrow> moves;
  for (const PlanStep& s : result.plan.steps) {
    const bool known = s.object >= 0 && s.object < static_cast<int>(result.map.objects.size());
    moves.push_back({{s.pick.x, s.pick.y, 0.03},
                     {s.place.x, s.place.y, 0.03},
                     known ? result.map.objects[s.object].model.name : "label " + std::to_string(s.label)});
  }
  add(retrieval_ros::moveMarkers(moves));
  std::vector<retrieval_ros::ViewMarker> views;
  for (const TakenView& v : result.views)
    views.push_back({v.view.camera_in_cabinet, v.stage == Stage::kSas   ? Rgba{1.0f, 0.5f, 0.0f, 0.9f}
                                               : v.stage == Stage::kFas ? Rgba{0.8f, 0.1f, 0.8f, 0.9f}
                                                                        : Rgba{0.0f, 0.8f, 0.8f, 0.9f}});
  add(retrieval_ros::viewpointFrusta(views, camera, 0.1));
  std::vector<retrieval_ros::ScoredCells> clusters;
  for (const UnobservedCluster& c : result.fas_clusters) clusters.push_back({&c.cells, c.score});
  add(retrieval_ros::clusterMarkers(result.map.grid(), clusters));
  return retrieval_ros::toMarkerArray(markers, frame, stamp);
}

}  // namespace retrieval_planner
