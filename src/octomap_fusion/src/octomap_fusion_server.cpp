#include "octomap_fusion_server.h"

#include <octomap/OcTree.h>
#include <tf2_eigen/tf2_eigen.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cloud_conversion.h"
#include "marker_builder.h"
#include "octomap_fusion/octree_export.h"
#include "retrieval_msgs/DetectedObjectArray.h"
#include "retrieval_msgs/Octomap.h"
#include "retrieval_ros/cabinet_conversion.h"
#include "retrieval_ros/object_conversion.h"
#include "retrieval_ros/octomap_conversion.h"

namespace octomap_fusion {

using retrieval_core::ShapeType;

OctomapFusionServer::OctomapFusionServer(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh), pnh_(private_nh), tf_listener_(tf_buffer_) {
  readParameters();

  octomap_pub_ = nh_.advertise<retrieval_msgs::Octomap>("octomap_binary", 1, true);
  objects_pub_ = nh_.advertise<retrieval_msgs::DetectedObjectArray>("detected_objects", 1, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("octomap/markers", 1, true);
  stats_pub_ = pnh_.advertise<retrieval_msgs::FusionStats>("stats", 1, true);

  cloud_sub_.subscribe(nh_, "camera/depth/points", 2);
  tf_filter_ = std::make_unique<tf2_ros::MessageFilter<sensor_msgs::PointCloud2>>(
      cloud_sub_, tf_buffer_, cabinet_frame_, static_cast<uint32_t>(tf_queue_size_), nh_);
  tf_filter_->registerCallback(&OctomapFusionServer::cloudCallback, this);
  cloud_sub_.registerCallback(&OctomapFusionServer::cloudArrived, this);
  tf_filter_->registerFailureCallback(
      [this](const sensor_msgs::PointCloud2::ConstPtr& msg, tf2_ros::FilterFailureReason reason) { cloudDropped(msg, reason); });
  cabinet_sub_ = nh_.subscribe("cabinet", 1, &OctomapFusionServer::cabinetCallback, this);
  label_sub_ = nh_.subscribe("label_table", 1, &OctomapFusionServer::labelTableCallback, this);

  reset_srv_ = pnh_.advertiseService("reset", &OctomapFusionServer::resetService, this);
  coverage_srv_ = pnh_.advertiseService("coverage", &OctomapFusionServer::coverageService, this);
  picked_srv_ = pnh_.advertiseService("object_picked", &OctomapFusionServer::pickedService, this);
  placed_srv_ = pnh_.advertiseService("object_placed", &OctomapFusionServer::placedService, this);
  target_srv_ = pnh_.advertiseService("set_target", &OctomapFusionServer::targetService, this);
  if (marker_rate_ > 0.0)
    marker_timer_ = nh_.createTimer(ros::Duration(1.0 / marker_rate_), &OctomapFusionServer::markerTimer, this);
  publishStats();
  wait_timer_ = nh_.createWallTimer(ros::WallDuration(0.5), &OctomapFusionServer::waitTimer, this);
  ROS_INFO("octomap_fusion: resolution %.3f m, target '%s'; clouds from %s into frame '%s'", params_.resolution,
           target_.c_str(), cloud_sub_.getTopic().c_str(), cabinet_frame_.c_str());
}

void OctomapFusionServer::readParameters() {
  auto& p = params_;
  pnh_.param("resolution", p.resolution, 0.01);
  pnh_.param("sensor_model/hit", p.occupancy.prob_hit, 0.7);
  pnh_.param("sensor_model/miss", p.occupancy.prob_miss, 0.4);
  pnh_.param("sensor_model/min", p.occupancy.clamping_thres_min, 0.12);
  pnh_.param("sensor_model/max", p.occupancy.clamping_thres_max, 0.97);
  pnh_.param("occupancy_thres", p.occupancy.occupancy_thres, 0.5);
  pnh_.param("sensor_model/min_range", p.filter.min_range, 0.05);
  pnh_.param("sensor_model/max_range", p.filter.max_range, -1.0);
  pnh_.param("filter/crop_margin", p.filter.crop_margin, 0.05);
  pnh_.param("filter/voxel_leaf", p.filter.voxel_leaf, 0.0);
  pnh_.param("filter/surface_tolerance", p.filter.surface_tolerance, 0.004);
  pnh_.param("insert/dedupe_subdivision", p.insert.dedupe_subdivision, 1);
  pnh_.param("insert/threads", p.insert.threads, 1);
  pnh_.param("objects/target_seen_fraction", p.tracker.target_seen_fraction, 0.3);
  pnh_.param("objects/min_points", p.tracker.min_points, 30);
  pnh_.param("objects/point_lattice", p.tracker.point_lattice, 0.002);
  pnh_.param("objects/association_margin", p.tracker.association_margin, 0.02);
  pnh_.param("objects/min_box_extent", p.tracker.min_box_extent, 0.02);
  pnh_.param("objects/max_box_depth", p.tracker.max_box_depth, 0.15);
  pnh_.param("objects/cluster_tolerance", p.tracker.clustering.tolerance, 0.012);
  pnh_.param("objects/cluster_min_points", p.tracker.clustering.min_points, 30);
  pnh_.param("objects/floor_margin", p.tracker.clustering.floor_margin, 0.008);
  pnh_.param("objects/label_vote_cell", p.tracker.label_vote.cell, 0.01);
  pnh_.param("objects/target", target_, std::string());
  pnh_.param("cabinet_frame", cabinet_frame_, std::string("cabinet"));
  pnh_.param("max_cloud_age", max_cloud_age_, 10.0);
  pnh_.param("max_cloud_points", max_cloud_points_, 2000000);
  pnh_.param("objects/max_tracks", p.tracker.max_tracks, 256);
  pnh_.param("tf_queue_size", tf_queue_size_, 5);
  pnh_.param("marker_rate", marker_rate_, 1.0);
  pnh_.param("markers/unobserved_stride", unobserved_stride_, 4);
  pnh_.param("warn_period", warn_period_, 5.0);

  std::string err = validate(p);
  // class -> shape ("cylinder" or "box"), e.g. {soup_can: cylinder, cracker_box: box}
  std::map<std::string, std::string> shapes;
  pnh_.getParam("objects/class_shapes", shapes);
  for (const auto& [cls, shape] : shapes) {
    if (shape == "cylinder") class_shapes_[cls] = ShapeType::kCylinder;
    else if (shape == "box") class_shapes_[cls] = ShapeType::kBox;
    else err += "objects/class_shapes/" + cls + " must be 'cylinder' or 'box' (got '" + shape + "'); ";
  }
  if (!(max_cloud_age_ >= 0.0)) err += "max_cloud_age must be >= 0 (0 = no limit); ";
  if (tf_queue_size_ < 1) err += "tf_queue_size must be >= 1; ";
  if (max_cloud_points_ < 1) err += "max_cloud_points must be >= 1; ";
  if (!(marker_rate_ >= 0.0 && marker_rate_ <= 100.0)) err += "marker_rate must lie in [0, 100] Hz (0 = off); ";
  if (unobserved_stride_ < 1) err += "markers/unobserved_stride must be >= 1; ";
  if (!(warn_period_ >= 0.0)) err += "warn_period must be >= 0; ";
  if (cabinet_frame_.empty()) err += "cabinet_frame must not be empty; ";
  if (!err.empty()) {
    ROS_FATAL("octomap_fusion: refusing to start: %s", err.c_str());
    throw std::invalid_argument("octomap_fusion: " + err);
  }
}

void OctomapFusionServer::refuse(uint64_t& counter, const std::string& why, const ros::Time& stamp) {
  ++counter;
  stats_.last_refusal = why;
  stats_.last_refusal_stamp = stamp;
  const ros::WallTime now = ros::WallTime::now();
  auto it = last_warn_.find(&counter);
  if (it == last_warn_.end() || (now - it->second).toSec() >= warn_period_) {
    ROS_WARN("octomap_fusion: cloud refused (%lu so far for this reason): %s", static_cast<unsigned long>(counter),
             why.c_str());
    last_warn_[&counter] = now;
  }
  publishStats();
}

void OctomapFusionServer::cloudArrived(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  Held& h = held_[{msg->header.stamp, msg->header.frame_id}];
  if (h.count == 0) h.since = ros::WallTime::now();
  if (++h.count == 0) held_.erase({msg->header.stamp, msg->header.frame_id});
}

void OctomapFusionServer::decided(const sensor_msgs::PointCloud2& msg) {
  Held& h = held_[{msg.header.stamp, msg.header.frame_id}];
  if (--h.count == 0) held_.erase({msg.header.stamp, msg.header.frame_id});
}

void OctomapFusionServer::waitTimer(const ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fusion_)
    ROS_INFO_THROTTLE(warn_period_, "octomap_fusion: waiting for %s (the driver publishes it: rosrun ur5e_bullet_sim "
                      "ur5e_bullet_sim_node)", cabinet_sub_.getTopic().c_str());
  const ros::WallTime now = ros::WallTime::now();
  const std::pair<ros::Time, std::string>* oldest = nullptr;
  ros::WallTime since = now;
  for (const auto& [key, h] : held_)
    if (h.count > 0 && h.since < since) {
      oldest = &key;
      since = h.since;
    }
  std::string waiting;
  if (oldest != nullptr && (now - since).toSec() > 0.5) {
    std::string tf_error;
    tf_buffer_.canTransform(cabinet_frame_, oldest->second, oldest->first, &tf_error);
    char stamp[32];
    std::snprintf(stamp, sizeof(stamp), "%.6f", oldest->first.toSec());
    const std::string held = std::to_string(static_cast<int>((now - since).toSec())) + " s";
    waiting = "tf " + oldest->second + " -> " + cabinet_frame_ + " at the cloud's stamp " + stamp + " (held " + held +
              (tf_error.empty() ? "" : ": " + tf_error) + ")";
    ROS_WARN_THROTTLE(warn_period_, "octomap_fusion: waiting for %s", waiting.c_str());
  }
  if (waiting != stats_.waiting_for) {
    stats_.waiting_for = waiting;
    publishStats();
  }
}

void OctomapFusionServer::cloudDropped(const sensor_msgs::PointCloud2::ConstPtr& msg,
                                       tf2_ros::FilterFailureReason reason) {
  std::lock_guard<std::mutex> lock(mutex_);
  decided(*msg);
  ++stats_.clouds_received;
  const std::string& frame = msg->header.frame_id;
  if (reason == tf2_ros::filter_failure_reasons::OutTheBack) {
    refuse(stats_.refused_stale, "stamp older than the tf buffer (frame '" + frame + "')", msg->header.stamp);
  } else if (reason == tf2_ros::filter_failure_reasons::EmptyFrameID) {
    refuse(stats_.refused_unknown_frame, "the cloud has an empty frame_id", msg->header.stamp);
  } else {
    std::string tf_error;
    tf_buffer_.canTransform(cabinet_frame_, frame, msg->header.stamp, &tf_error);
    refuse(stats_.refused_unknown_frame,
           "no transform from '" + frame + "' to '" + cabinet_frame_ + "' at the cloud's stamp before tf_queue_size (" +
               std::to_string(tf_queue_size_) + ") newer clouds came" + (tf_error.empty() ? "" : ": " + tf_error),
           msg->header.stamp);
  }
}

void OctomapFusionServer::cloudCallback(const sensor_msgs::PointCloud2::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  decided(*msg);
  ++stats_.clouds_received;
  const ros::Time stamp = msg->header.stamp;
  if (!fusion_) return refuse(stats_.refused_no_cabinet, "no /cabinet received yet", stamp);
  if (max_cloud_age_ > 0.0 && (ros::Time::now() - stamp).toSec() > max_cloud_age_)
    return refuse(stats_.refused_stale,
                  "stamp " + std::to_string((ros::Time::now() - stamp).toSec()) + " s old (max_cloud_age " +
                      std::to_string(max_cloud_age_) + " s; are the driver's and fusion's clocks the same?)",
                  stamp);
  const uint64_t points = static_cast<uint64_t>(msg->width) * msg->height;
  if (points > static_cast<uint64_t>(max_cloud_points_))
    return refuse(stats_.refused_too_large,
                  std::to_string(points) + " points (max_cloud_points " + std::to_string(max_cloud_points_) + ")",
                  stamp);
  retrieval_core::LabelledCloud cloud;
  std::string why;
  switch (toLabelledCloud(*msg, &cloud, &why)) {
    case CloudProblem::kNone: break;
    case CloudProblem::kEmpty: return refuse(stats_.refused_empty, why, stamp);
    case CloudProblem::kSizeMismatch:
    case CloudProblem::kBigEndian: return refuse(stats_.refused_size_mismatch, why, stamp);
    case CloudProblem::kMissingFields: return refuse(stats_.refused_missing_fields, why, stamp);
    case CloudProblem::kLabelWrongType: return refuse(stats_.refused_label_type, why, stamp);
  }
  Eigen::Isometry3d sensor_in_cabinet;
  try {
    sensor_in_cabinet = tf2::transformToEigen(tf_buffer_.lookupTransform(cabinet_frame_, msg->header.frame_id, stamp));
  } catch (const tf2::TransformException& e) {
    return refuse(stats_.refused_unknown_frame, e.what(), stamp);
  }
  const InsertReport r = fusion_->insert(cloud, sensor_in_cabinet);
  stats_.points_non_finite += r.filter.non_finite;
  if (!r.accepted) {
    if (r.error == "empty cloud") return refuse(stats_.refused_empty, r.error, stamp);
    return refuse(stats_.refused_no_valid_points, r.error, stamp);
  }
  if (r.filter.non_finite > 0)
    ROS_WARN_THROTTLE(warn_period_, "octomap_fusion: %zu NaN/inf points filtered out (%lu so far)", r.filter.non_finite,
                      static_cast<unsigned long>(stats_.points_non_finite));
  ++stats_.clouds_inserted;
  ROS_DEBUG("octomap_fusion: %zu points, %zu rays cast, coverage %.3f", cloud.points.size(), r.rays.cast,
            fusion_->map().coverage());
  publishAll(msg->header.stamp);
}

void OctomapFusionServer::cabinetCallback(const retrieval_msgs::Cabinet::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  // The driver stamps /cabinet at each scene load: only the same message again (a latched repeat on
  // reconnection) keeps the map; a new scene in a cabinet of the same size resets it too.
  const auto same = [](const retrieval_msgs::Cabinet& a, const retrieval_msgs::Cabinet& b) {
    return a.header.stamp == b.header.stamp && a.header.frame_id == b.header.frame_id && a.depth == b.depth && a.width == b.width && a.height == b.height &&
           a.pose.position.x == b.pose.position.x && a.pose.position.y == b.pose.position.y &&
           a.pose.position.z == b.pose.position.z && a.pose.orientation.z == b.pose.orientation.z &&
           a.pose.orientation.w == b.pose.orientation.w;
  };
  if (fusion_ && cabinet_msg_ && same(*msg, *cabinet_msg_)) return;  // a repeat of the latched message
  if (const std::string bad = retrieval_ros::checkCabinetMsg(*msg); !bad.empty()) {
    ROS_ERROR("octomap_fusion: /cabinet refused, map %s: %s", fusion_ ? "kept" : "not created", bad.c_str());
    return;
  }
  const retrieval_core::Cabinet c = retrieval_ros::fromCabinetMsg(*msg);
  try {
    auto fusion = std::make_unique<Fusion>(c, params_);
    fusion_ = std::move(fusion);
  } catch (const std::invalid_argument& e) {
    ROS_ERROR("octomap_fusion: /cabinet refused, map %s: %s", fusion_ ? "kept" : "not created", e.what());
    return;
  }
  cabinet_msg_ = msg;
  if (!msg->header.frame_id.empty() && msg->header.frame_id != cabinet_frame_) {
    cabinet_frame_ = msg->header.frame_id;
    tf_filter_->setTargetFrame(cabinet_frame_);
  }
  fusion_->setClassShapes(class_shapes_);
  fusion_->setTarget(target_);
  fusion_->setLabelTable(label_table_);
  stats_.coverage = 0.0;
  stats_.cabinet_stamp = msg->header.stamp;
  ROS_INFO("octomap_fusion: cabinet %.2f x %.2f x %.2f m in frame '%s': %d x %d x %d cells", c.depth, c.width, c.height,
           cabinet_frame_.c_str(), fusion_->map().grid().nx, fusion_->map().grid().ny, fusion_->map().grid().nz);
  publishAll(ros::Time::now());
}

void OctomapFusionServer::labelTableCallback(const retrieval_msgs::LabelTable::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  label_table_.clear();
  for (const auto& l : msg->labels) label_table_[l.label] = {l.name, l.object_class};
  if (fusion_) {
    fusion_->setLabelTable(label_table_);
    publishAll(ros::Time::now());
  }
}

bool OctomapFusionServer::resetService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time cabinet_stamp = stats_.cabinet_stamp;
  stats_ = retrieval_msgs::FusionStats();
  stats_.cabinet_stamp = cabinet_stamp;  // still the map of that cabinet
  if (!fusion_) {
    res.success = true;
    res.message = "no map yet (waiting for /cabinet); counters reset";
    publishStats();
    return true;
  }
  fusion_->reset();
  res.success = true;
  res.message = "map and objects cleared";
  publishAll(ros::Time::now());
  return true;
}

bool OctomapFusionServer::coverageService(retrieval_msgs::RegionCoverage::Request& req,
                                          retrieval_msgs::RegionCoverage::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fusion_) {
    res.success = false;
    res.message = "no map yet (waiting for /cabinet)";
    return true;
  }
  const auto& map = fusion_->map();
  if (req.whole_cabinet) {
    res.coverage = map.coverage();
    res.cells = map.grid().size();
  } else {
    const Eigen::Vector3d lo(req.min.x, req.min.y, req.min.z), hi(req.max.x, req.max.y, req.max.z);
    if (!lo.allFinite() || !hi.allFinite() || (lo.array() > hi.array()).any()) {
      res.success = false;
      res.message = "box must be finite with min <= max";
      return true;
    }
    res.coverage = map.coverage(lo, hi);
    // Cells whose centres lie in the box (as WorldModel::coverage counts them).
    const auto& g = map.grid();
    uint64_t cells = 1;
    for (int i = 0; i < 3; ++i) {
      const int n = i == 0 ? g.nx : i == 1 ? g.ny : g.nz;
      const int a = std::max(0, static_cast<int>(std::ceil((lo[i] - g.origin[i]) / g.resolution - 0.5)));
      const int b = std::min(n - 1, static_cast<int>(std::floor((hi[i] - g.origin[i]) / g.resolution - 0.5)));
      cells *= b >= a ? static_cast<uint64_t>(b - a + 1) : 0;
    }
    res.cells = cells;
  }
  res.success = true;
  return true;
}

bool OctomapFusionServer::pickedService(retrieval_msgs::ObjectPicked::Request& req,
                                        retrieval_msgs::ObjectPicked::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fusion_) {
    res.success = false;
    res.message = "no map yet (waiting for /cabinet)";
    return true;
  }
  res.success = fusion_->objectPicked(static_cast<int>(req.label), &res.message);
  if (res.success) publishAll(ros::Time::now());
  return true;
}

bool OctomapFusionServer::placedService(retrieval_msgs::ObjectPlaced::Request& req,
                                        retrieval_msgs::ObjectPlaced::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fusion_) {
    res.success = false;
    res.message = "no map yet (waiting for /cabinet)";
    return true;
  }
  res.success = fusion_->objectPlaced(static_cast<int>(req.label), {req.pose.x, req.pose.y, req.pose.theta}, &res.message);
  if (res.success) publishAll(ros::Time::now());
  return true;
}

bool OctomapFusionServer::targetService(retrieval_msgs::SetFusionTarget::Request& req,
                                        retrieval_msgs::SetFusionTarget::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  target_ = req.name_or_class;
  res.success = true;
  res.message = target_.empty() ? "no target" : "target '" + target_ + "'";
  if (fusion_) {
    fusion_->setTarget(target_);
    publishAll(ros::Time::now());
  }
  return true;
}

void OctomapFusionServer::markerTimer(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fusion_ || markers_pub_.getNumSubscribers() == 0) return;
  markers_pub_.publish(boost::make_shared<visualization_msgs::MarkerArray>(
      buildMarkers(fusion_->map(), cabinet_frame_, ros::Time::now(), unobserved_stride_)));
}

void OctomapFusionServer::publishAll(const ros::Time& stamp) {
  const auto& map = fusion_->map();
  auto octo = boost::make_shared<retrieval_msgs::Octomap>(
      retrieval_ros::toOctomapMsg(binaryData(*toOcTree(map)), map.grid().resolution, cabinet_frame_, stamp));
  auto objs = boost::make_shared<retrieval_msgs::DetectedObjectArray>(
      retrieval_ros::toDetectedObjectArray(map.objects, octo->header, map.glimpses));
  octomap_pub_.publish(octo);
  objects_pub_.publish(objs);
  stats_.coverage = map.coverage();
  stats_.objects = static_cast<uint32_t>(map.objects.size());
  publishStats();
}

void OctomapFusionServer::publishStats() {
  auto s = boost::make_shared<retrieval_msgs::FusionStats>(stats_);
  s->header.stamp = ros::Time::now();
  stats_pub_.publish(s);
}

}  // namespace octomap_fusion
