#include "viewpoint_selection_server.h"

#include <visualization_msgs/MarkerArray.h>

#include <stdexcept>

#include "retrieval_ros/cabinet_conversion.h"
#include "retrieval_ros/marker_builders.h"
#include "retrieval_ros/marker_conversion.h"
#include "retrieval_ros/octomap_conversion.h"
#include "retrieval_ros/params.h"
#include "retrieval_ros/pose_conversion.h"

namespace viewpoint_selection {

using retrieval_core::CellState;
using retrieval_core::VoxelSet;

using retrieval_ros::positiveParam;
using retrieval_ros::toPointMsg;

ViewpointSelectionServer::ViewpointSelectionServer(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  SelectorParams p;
  p.sampler.candidates = positiveParam(pnh_, "candidates", p.sampler.candidates);
  p.sampler.max_attempts = positiveParam(pnh_, "max_attempts", p.sampler.max_attempts);
  p.sampler.threads = positiveParam(pnh_, "threads", p.sampler.threads);
  pnh_.param("collision_margin", p.sampler.collision_margin, p.sampler.collision_margin);
  p.ray_cols = positiveParam(pnh_, "ray_cols", p.ray_cols);
  p.ray_rows = positiveParam(pnh_, "ray_rows", p.ray_rows);
  const int seed = retrieval_ros::paramAtLeast(pnh_, "seed", static_cast<int>(p.seed), 0);
  p.seed = static_cast<uint64_t>(seed);
  p.min_frontier_cluster = static_cast<size_t>(
      retrieval_ros::paramAtLeast(pnh_, "min_frontier_cluster", static_cast<int>(p.min_frontier_cluster), 1));
  resolution_ = positiveParam(pnh_, "resolution", resolution_);
  const double scale = positiveParam(pnh_, "camera_resolution_scale", 0.25);
  pnh_.param("world_frame", world_frame_, world_frame_);
  // Throws with the offending parameter named (SelectorParams::validate).
  selector_ = std::make_unique<ViewpointSelector>(model_, retrieval_core::CameraIntrinsics::wristCamera(scale), p);

  cabinet_sub_ = nh_.subscribe("cabinet", 1, &ViewpointSelectionServer::cabinetCallback, this);
  octomap_sub_ = nh_.subscribe("octomap_binary", 1, &ViewpointSelectionServer::octomapCallback, this);
  joint_sub_ = nh_.subscribe("joint_states", 10, &ViewpointSelectionServer::jointStateCallback, this);
  marker_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  select_srv_ = pnh_.advertiseService("select_viewpoint", &ViewpointSelectionServer::selectService, this);
  ROS_INFO("viewpoint_selection: %d candidates, %dx%d rays, seed %d; waiting for /cabinet and /octomap_binary",
           p.sampler.candidates, p.ray_cols, p.ray_rows, seed);
}

void ViewpointSelectionServer::cabinetCallback(const retrieval_msgs::Cabinet::ConstPtr& msg) {
  if (const std::string bad = retrieval_ros::checkCabinetMsg(*msg); !bad.empty()) {
    ROS_ERROR("viewpoint_selection: /cabinet refused: %s", bad.c_str());
    return;
  }
  const retrieval_core::Cabinet c = retrieval_ros::fromCabinetMsg(*msg);
  std::lock_guard<std::mutex> lock(mutex_);
  cabinet_ = c;
  cabinet_frame_ = retrieval_ros::cabinetFrame(*msg);
  have_cabinet_ = true;
  map_dirty_ = octomap_ != nullptr;
}

void ViewpointSelectionServer::octomapCallback(const retrieval_msgs::Octomap::ConstPtr& msg) {
  // Conversion is deferred to the next request: maps may arrive faster than views are asked for.
  std::lock_guard<std::mutex> lock(mutex_);
  octomap_ = msg;
  map_dirty_ = true;
}

void ViewpointSelectionServer::jointStateCallback(const sensor_msgs::JointState::ConstPtr& msg) {
  retrieval_core::JointVector q;
  if (!retrieval_core::UR5eModel::jointsFromNamed(msg->name, msg->position, &q)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  joints_ = q;
  have_joints_ = true;
}

bool ViewpointSelectionServer::refreshMap(std::string* error) {
  if (!octomap_) {
    *error = "no map received yet on " + octomap_sub_.getTopic();
    return false;
  }
  if (!have_cabinet_) {
    *error = "no cabinet received yet on " + cabinet_sub_.getTopic();
    return false;
  }
  if (!map_dirty_) return true;
  retrieval_ros::MapFrames frames;
  frames.cabinet = cabinet_;
  frames.cabinet_frame = cabinet_frame_;
  frames.world_frame = world_frame_;
  auto map = std::make_unique<retrieval_core::WorldModel>();
  if (!retrieval_ros::worldModelFromOctomapMsg(*octomap_, frames, resolution_, map.get(), error)) return false;
  map_ = std::move(map);
  map_dirty_ = false;
  return true;
}

bool ViewpointSelectionServer::buildRegion(const retrieval_msgs::SelectViewpoint::Request& req, VoxelSet* region,
                                           std::string* error) const {
  if (req.box_min.size() != req.box_max.size()) {
    *error = "box_min and box_max must pair up (" + std::to_string(req.box_min.size()) + " vs " +
             std::to_string(req.box_max.size()) + ")";
    return false;
  }
  const auto& g = map_->grid();
  std::vector<uint32_t> cells;
  for (size_t b = 0; b < req.box_min.size(); ++b) {
    const Eigen::Vector3d lo(req.box_min[b].x, req.box_min[b].y, req.box_min[b].z);
    const Eigen::Vector3d hi(req.box_max[b].x, req.box_max[b].y, req.box_max[b].z);
    if (!lo.allFinite() || !hi.allFinite() || (lo.array() > hi.array()).any()) {
      *error = "box " + std::to_string(b) + ": min must be <= max and finite";
      return false;
    }
    const Eigen::Vector3i a = g.cellOf(lo).cwiseMax(Eigen::Vector3i::Zero());
    const Eigen::Vector3i z = g.cellOf(hi).cwiseMin(Eigen::Vector3i(g.nx - 1, g.ny - 1, g.nz - 1));
    for (int k = a.z(); k <= z.z(); ++k)
      for (int j = a.y(); j <= z.y(); ++j)
        for (int i = a.x(); i <= z.x(); ++i) {
          const Eigen::Vector3d c = g.centre(i, j, k);
          if ((c.array() >= lo.array()).all() && (c.array() <= hi.array()).all()) cells.push_back(g.linear(i, j, k));
        }
  }
  for (size_t n = 0; n < req.cell_centres.size(); ++n) {
    const Eigen::Vector3d p(req.cell_centres[n].x, req.cell_centres[n].y, req.cell_centres[n].z);
    const Eigen::Vector3i c = g.cellOf(p);
    if (!p.allFinite() || !g.inside(c)) {
      *error = "cell_centres[" + std::to_string(n) + "] lies outside the cabinet grid";
      return false;
    }
    cells.push_back(g.linear(c));
  }
  if (cells.empty()) {
    *error = "region mode needs a non-empty region (boxes inside the cabinet or cell centres)";
    return false;
  }
  *region = VoxelSet(std::move(cells));
  return true;
}

bool ViewpointSelectionServer::selectService(retrieval_msgs::SelectViewpoint::Request& req,
                                             retrieval_msgs::SelectViewpoint::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.success = false;
  if (req.mode != "coverage" && req.mode != "region") {
    res.message = "mode must be 'coverage' or 'region' (got '" + req.mode + "')";
    return true;
  }
  if (!refreshMap(&res.message)) return true;
  const retrieval_core::JointVector seed = have_joints_ ? joints_ : model_.homeConfiguration();
  Selection s;
  if (req.mode == "coverage") {
    s = selector_->selectCoverage(*map_, seed);
  } else {
    VoxelSet region;
    if (!buildRegion(req, &region, &res.message)) return true;
    s = selector_->selectRegion(*map_, region, seed);
  }
  publishMarkers(s, req.mode);
  res.candidates = static_cast<uint32_t>(s.candidates.size());
  res.message = s.message + (have_joints_ ? "" : " (no /joint_states yet: IK seeded at the home configuration)");
  if (!s.ok) return true;
  res.success = true;
  res.predicted_gain = s.best.gain;
  res.focus = toPointMsg(s.best.focus);
  res.camera_pose.header.stamp = ros::Time::now();
  res.camera_pose.header.frame_id = world_frame_;
  res.camera_pose.pose = retrieval_ros::toPoseMsg(s.best.camera_in_base);
  res.joint_solution.header.stamp = res.camera_pose.header.stamp;
  for (int j = 0; j < retrieval_core::kNumJoints; ++j) {
    res.joint_solution.name.push_back(retrieval_core::UR5eModel::jointNames()[j]);
    res.joint_solution.position.push_back(s.best.joints[j]);
  }
  return true;
}

void ViewpointSelectionServer::publishMarkers(const Selection& s, const std::string& mode) {
  using retrieval_ros::MarkerData;
  std::vector<MarkerData> markers;
  for (size_t i = 0; i < s.frontiers.size(); ++i)
    markers.push_back(retrieval_ros::cellCubes("frontiers", static_cast<int>(i), map_->grid(), s.frontiers[i].cells,
                                               retrieval_ros::distinctColour(i, 0.8f)));
  std::vector<Eigen::Vector3d> candidates;
  for (const Viewpoint& v : s.candidates) candidates.push_back(v.camera_in_cabinet.translation());
  if (!candidates.empty())
    markers.push_back(retrieval_ros::pointList("candidates", 0, retrieval_ros::MarkerType::kSphereList, candidates, 0.01,
                                               {0.0f, 0.8f, 0.8f, 0.6f}));
  if (s.ok) {
    const Eigen::Vector3d o = s.best.camera_in_cabinet.translation();
    markers.push_back(retrieval_ros::arrowMarker("viewpoint_" + mode, 0, o, o + 0.15 * s.best.camera_in_cabinet.linear().col(2),
                                                 {0.01, 0.02, 0.0}, {1.0f, 0.0f, 0.0f, 1.0f}));
  }
  marker_pub_.publish(
      boost::make_shared<visualization_msgs::MarkerArray>(retrieval_ros::toMarkerArray(markers, cabinet_frame_, ros::Time::now())));
}

}  // namespace viewpoint_selection
