#include "marker_builder.h"

#include "retrieval_ros/marker_builders.h"
#include "retrieval_ros/marker_conversion.h"

namespace octomap_fusion {

visualization_msgs::MarkerArray buildMarkers(const retrieval_core::WorldModel& map, const std::string& frame,
                                             const ros::Time& stamp, int stride) {
  // DELETEALL first: objects come and go (picked, placed).
  std::vector<retrieval_ros::MarkerData> markers = retrieval_ros::mapCellMarkers(map, stride);
  const std::vector<retrieval_ros::MarkerData> objects = retrieval_ros::objectMarkers(map.objects);
  markers.insert(markers.end(), objects.begin(), objects.end());
  const std::vector<retrieval_ros::MarkerData> glimpses = retrieval_ros::glimpseMarkers(map.glimpses);
  markers.insert(markers.end(), glimpses.begin(), glimpses.end());
  return retrieval_ros::toMarkerArray(markers, frame, stamp);
}

}  // namespace octomap_fusion
