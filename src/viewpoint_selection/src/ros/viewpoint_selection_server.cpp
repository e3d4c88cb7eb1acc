#include "viewpoint_selection_server.h"

#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <cstdio>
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
  p.refine_best = retrieval_ros::paramAtLeast(pnh_, "refine_best", p.refine_best, 0);
  p.refine_samples = retrieval_ros::paramAtLeast(pnh_, "refine_samples", p.refine_samples, 0);
  p.refine_sigma = retrieval_ros::paramAtLeast(pnh_, "refine_sigma", p.refine_sigma, 0.0);
  p.refused_radius = retrieval_ros::paramAtLeast(pnh_, "refused_radius", p.refused_radius, 0.0);
  p.ray_cols = positiveParam(pnh_, "ray_cols", p.ray_cols);
  p.ray_rows = positiveParam(pnh_, "ray_rows", p.ray_rows);
  const int seed = retrieval_ros::paramAtLeast(pnh_, "seed", static_cast<int>(p.seed), 0);
  p.seed = static_cast<uint64_t>(seed);
  p.min_frontier_cluster = static_cast<size_t>(
      retrieval_ros::paramAtLeast(pnh_, "min_frontier_cluster", static_cast<int>(p.min_frontier_cluster), 1));
  resolution_ = positiveParam(pnh_, "resolution", resolution_);
  map_wait_ = positiveParam(pnh_, "map_wait", map_wait_);
  const double scale = positiveParam(pnh_, "camera_resolution_scale", 0.25);
  pnh_.param("world_frame", world_frame_, world_frame_);
  // Throws with the offending parameter named (SelectorParams::validate).
  selector_ = std::make_unique<ViewpointSelector>(model_, retrieval_core::CameraIntrinsics::wristCamera(scale), p);

  cabinet_sub_ = nh_.subscribe("cabinet", 1, &ViewpointSelectionServer::cabinetCallback, this);
  octomap_sub_ = nh_.subscribe("octomap_binary", 1, &ViewpointSelectionServer::octomapCallback, this);
  joint_sub_ = nh_.subscribe("joint_states", 10, &ViewpointSelectionServer::jointStateCallback, this);
  marker_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("markers", 1, true);
  select_srv_ = pnh_.advertiseService("select_viewpoint", &ViewpointSelectionServer::selectService, this);
  ROS_INFO("viewpoint_selection: %s ready: %d candidates, %dx%d rays, seed %d", select_srv_.getService().c_str(),
           p.sampler.candidates, p.ray_cols, p.ray_rows, seed);
  wait_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), &ViewpointSelectionServer::waitTimer, this);
}

void ViewpointSelectionServer::waitTimer(const ros::WallTimerEvent&) {
  std::string missing;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!have_cabinet_)
      missing += cabinet_sub_.getTopic() + " (the driver: rosrun ur5e_bullet_sim ur5e_bullet_sim_node)";
    if (!octomap_)
      missing += (missing.empty() ? "" : ", ") + octomap_sub_.getTopic() +
                 " (map fusion: rosrun octomap_fusion octomap_fusion_node)";
    if (!have_joints_) missing += (missing.empty() ? "" : ", ") + joint_sub_.getTopic() + " (the driver)";
  }
  if (missing.empty()) {
    ROS_INFO("viewpoint_selection: have the cabinet, a map and joint states");
    wait_timer_.stop();
    return;
  }
  ROS_INFO_THROTTLE(5.0, "viewpoint_selection: waiting for %s", missing.c_str());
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
  ++cabinets_;
  map_dirty_ = octomap_ != nullptr;
  map_cv_.notify_all();
}

void ViewpointSelectionServer::octomapCallback(const retrieval_msgs::Octomap::ConstPtr& msg) {
  retrieval_core::Cabinet cabinet;
  std::string cabinet_frame;
  uint64_t cabinets = 0;
  bool convert = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    octomap_ = msg;
    map_dirty_ = true;
    convert = converting_ = have_cabinet_;
    cabinet = cabinet_;
    cabinet_frame = cabinet_frame_;
    cabinets = cabinets_;
  }
  // Converted on arrival, outside the lock (a request may be served meanwhile): a client that
  // decides on this map (the retrieval server) reads it at the same time, so its request finds the
  // map ready. Without a cabinet yet, or on a conversion error, the next request converts (and
  // reports the error).
  std::unique_ptr<retrieval_core::WorldModel> map;
  std::string error;
  if (convert) map = convertMap(*msg, cabinet, cabinet_frame, &error);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    converting_ = false;
    if (map && octomap_ == msg && cabinets == cabinets_) {
      map_ = std::move(map);
      map_dirty_ = false;
    }
  }
  map_cv_.notify_all();
}

void ViewpointSelectionServer::jointStateCallback(const sensor_msgs::JointState::ConstPtr& msg) {
  retrieval_core::JointVector q;
  if (!retrieval_core::UR5eModel::jointsFromNamed(msg->name, msg->position, &q)) return;
  std::lock_guard<std::mutex> lock(mutex_);
  joints_ = q;
  have_joints_ = true;
}

bool ViewpointSelectionServer::waitForMap(std::unique_lock<std::mutex>& lock, const ros::Time& stamp,
                                          std::string* error) {
  const auto newest = [&] { return octomap_ ? octomap_->header.stamp : ros::Time(); };
  // The cabinet too: a restarted nodelet may get the latched map before the latched /cabinet.
  const bool arrived = map_cv_.wait_for(lock, std::chrono::duration<double>(map_wait_), [&] {
    return !ros::ok() || (newest() >= stamp && !converting_ && have_cabinet_);
  });
  if (arrived && newest() == stamp) return true;
  char buf[160];
  if (!have_cabinet_)
    std::snprintf(buf, sizeof(buf), "no cabinet on %s within %.1f s", cabinet_sub_.getTopic().c_str(), map_wait_);
  else if (newest() > stamp)
    std::snprintf(buf, sizeof(buf), "the map stamped %.6f was replaced by a newer one (%.6f)", stamp.toSec(),
                  newest().toSec());
  else
    std::snprintf(buf, sizeof(buf), "no map stamped %.6f on %s within %.1f s (newest: %.6f)", stamp.toSec(),
                  octomap_sub_.getTopic().c_str(), map_wait_, newest().toSec());
  *error = buf;
  return false;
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
  auto map = convertMap(*octomap_, cabinet_, cabinet_frame_, error);
  if (!map) return false;
  map_ = std::move(map);
  map_dirty_ = false;
  return true;
}

std::unique_ptr<retrieval_core::WorldModel> ViewpointSelectionServer::convertMap(const retrieval_msgs::Octomap& msg,
                                                                                 const retrieval_core::Cabinet& cabinet,
                                                                                 const std::string& cabinet_frame,
                                                                                 std::string* error) const {
  retrieval_ros::MapFrames frames;
  frames.cabinet = cabinet;
  frames.cabinet_frame = cabinet_frame;
  frames.world_frame = world_frame_;
  auto map = std::make_unique<retrieval_core::WorldModel>();
  if (!retrieval_ros::worldModelFromOctomapMsg(msg, frames, resolution_, map.get(), error)) return nullptr;
  return map;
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
  std::unique_lock<std::mutex> lock(mutex_);
  res.success = false;
  if (req.mode != "coverage" && req.mode != "region") {
    res.message = "mode must be 'coverage' or 'region' (got '" + req.mode + "')";
    return true;
  }
  retrieval_core::JointVector seed = have_joints_ ? joints_ : model_.homeConfiguration();
  const bool given_joints = !req.current_joints.name.empty();
  if (given_joints &&
      !retrieval_core::UR5eModel::jointsFromNamed(req.current_joints.name, req.current_joints.position, &seed)) {
    res.message = "current_joints must hold a finite position for each UR5e joint by name";
    return true;
  }
  if (!req.map_stamp.isZero() && !waitForMap(lock, req.map_stamp, &res.message)) return true;
  if (!refreshMap(&res.message)) return true;
  std::vector<Eigen::Vector3d> refused;
  for (size_t n = 0; n < req.refused_cameras.size(); ++n) {
    refused.emplace_back(req.refused_cameras[n].x, req.refused_cameras[n].y, req.refused_cameras[n].z);
    if (!refused.back().allFinite()) {
      res.message = "refused_cameras[" + std::to_string(n) + "] is not finite";
      return true;
    }
  }
  if (req.seed > 0) selector_->reseed(req.seed);
  selector_->setRefused(std::move(refused));
  VoxelSet region;
  if (req.mode == "region" && !buildRegion(req, &region, &res.message)) return true;
  const ros::WallTime start = ros::WallTime::now();
  const Selection s =
      req.mode == "coverage" ? selector_->selectCoverage(*map_, seed) : selector_->selectRegion(*map_, region, seed);
  res.selection_time = (ros::WallTime::now() - start).toSec();
  publishMarkers(s, req.mode);
  res.candidates = static_cast<uint32_t>(s.candidates.size());
  res.message =
      s.message + (have_joints_ || given_joints ? "" : " (no /joint_states yet: IK seeded at the home configuration)");
  if (!s.ok) return true;
  res.success = true;
  res.predicted_gain = s.best.gain;
  res.focus = toPointMsg(s.best.focus);
  res.camera_pose.header.stamp = ros::Time::now();
  res.camera_pose.header.frame_id = world_frame_;
  res.camera_pose.pose = retrieval_ros::toPoseMsg(s.best.camera_in_base);
  res.camera_in_cabinet = retrieval_ros::toPoseMsg(s.best.camera_in_cabinet);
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
