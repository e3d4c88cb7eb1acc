#include "ros_viewpoint_source.h"

#include "retrieval_core/ur5e_model.h"
#include "retrieval_ros/pose_conversion.h"
#include "start_hints.h"

namespace retrieval_planner {

using viewpoint_selection::Selection;

RosViewpointSource::RosViewpointSource(const std::string& service, uint64_t seed, std::function<ros::Time()> map_stamp)
    : service_(service), seed_(seed), map_stamp_(std::move(map_stamp)) {}

Selection RosViewpointSource::selectCoverage(const retrieval_core::WorldModel&,
                                             const retrieval_core::JointVector& current) {
  retrieval_msgs::SelectViewpoint srv;
  srv.request.mode = "coverage";
  return call(srv, current);
}

Selection RosViewpointSource::selectRegion(const retrieval_core::WorldModel& map,
                                           const retrieval_core::VoxelSet& region,
                                           const retrieval_core::JointVector& current) {
  if (region.empty()) {
    Selection none;
    none.message = "empty region";
    return none;
  }
  retrieval_msgs::SelectViewpoint srv;
  srv.request.mode = "region";
  srv.request.cell_centres.reserve(region.size());
  for (uint32_t c : region.cells()) srv.request.cell_centres.push_back(retrieval_ros::toPointMsg(map.grid().centre(c)));
  return call(srv, current);
}

void RosViewpointSource::refuse(const viewpoint_selection::Viewpoint& view) {
  refused_.push_back(retrieval_ros::toPointMsg(view.camera_in_cabinet.translation()));
}

Selection RosViewpointSource::call(retrieval_msgs::SelectViewpoint& srv, const retrieval_core::JointVector& current) {
  const auto& names = retrieval_core::UR5eModel::jointNames();
  srv.request.current_joints.name.assign(names.begin(), names.end());
  srv.request.current_joints.position.assign(current.data(), current.data() + current.size());
  srv.request.map_stamp = map_stamp_();
  srv.request.seed = seed_;
  srv.request.refused_cameras = refused_;
  Selection s;
  // A persistent connection: no master lookup and no new TCP connection per view.
  if (!client_.isValid()) client_ = ros::NodeHandle().serviceClient<retrieval_msgs::SelectViewpoint>(service_, true);
  if (!client_.call(srv)) {
    client_.shutdown();  // reconnect with the next request (the nodelet may come back)
    unavailable_ = "no answer on " + service_ + ": is " + kViewpointHint + " running?";
    s.message = unavailable_;
    return s;
  }
  seed_ = 0;
  last_selection_time_ = srv.response.selection_time;
  s.message = srv.response.message;
  if (!srv.response.success) return s;
  if (!retrieval_core::UR5eModel::jointsFromNamed(srv.response.joint_solution.name,
                                                  srv.response.joint_solution.position, &s.best.joints)) {
    s.message = service_ + " answered without a joint solution for the UR5e's joints";
    return s;
  }
  if (!retrieval_ros::fromPoseMsg(srv.response.camera_pose.pose, &s.best.camera_in_base) ||
      !retrieval_ros::fromPoseMsg(srv.response.camera_in_cabinet, &s.best.camera_in_cabinet)) {
    s.message = service_ + " answered with a camera pose that is not finite";
    return s;
  }
  s.ok = true;
  s.best.focus = retrieval_ros::fromPointMsg(srv.response.focus);
  s.best.gain = srv.response.predicted_gain;
  return s;
}

}  // namespace retrieval_planner
