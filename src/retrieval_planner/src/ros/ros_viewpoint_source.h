// viewpoint_selection::ViewpointSource over the viewpoint_selection nodelet's ~select_viewpoint: the
// shipped nodelet, with its one set of parameters, chooses the retrieval's views, and its ~markers
// show them. Each request names the map the pipeline decides on (the stamp of the /octomap_binary it
// was read from; the nodelet waits for that map) and the arm's joints (IK seed); the first request
// of a retrieval also carries its seed. So the views are those an in-process ViewpointSelector with
// the nodelet's parameters would choose on the same map.
#pragma once

#include <ros/ros.h>

#include <functional>
#include <string>
#include <vector>

#include "retrieval_msgs/SelectViewpoint.h"
#include "viewpoint_selection/viewpoint_source.h"

namespace retrieval_planner {

class RosViewpointSource : public viewpoint_selection::ViewpointSource {
 public:
  // `map_stamp` gives the stamp of the map the pipeline holds (SystemLink::lastMapStamp); `seed`
  // (> 0) restarts the nodelet's stream with the first request.
  RosViewpointSource(const std::string& service, uint64_t seed, std::function<ros::Time()> map_stamp);

  viewpoint_selection::Selection selectCoverage(const retrieval_core::WorldModel& map,
                                                const retrieval_core::JointVector& current) override;
  viewpoint_selection::Selection selectRegion(const retrieval_core::WorldModel& map,
                                              const retrieval_core::VoxelSet& region,
                                              const retrieval_core::JointVector& current) override;
  // Sent with every later request (the nodelet keeps no state per client).
  void refuse(const viewpoint_selection::Viewpoint& view) override;

  // Why the nodelet last could not be asked (it is not running, or stopped answering), with how to
  // start it; "" when every request got an answer.
  const std::string& unavailable() const { return unavailable_; }
  // s the nodelet spent on the last selection itself (the rest of a call is transport and waiting).
  double lastSelectionTime() const { return last_selection_time_; }

 private:
  viewpoint_selection::Selection call(retrieval_msgs::SelectViewpoint& srv, const retrieval_core::JointVector& current);

  std::string service_;
  uint64_t seed_;  // sent with the next request, then 0 (the nodelet's stream continues)
  std::function<ros::Time()> map_stamp_;
  std::vector<geometry_msgs::Point> refused_;  // cameras of refused views, cabinet frame
  ros::ServiceClient client_;
  std::string unavailable_;
  double last_selection_time_ = 0.0;
};

}  // namespace retrieval_planner
