// The fusion core in one object, ROS-free: a labelled cloud and its sensor pose in, the world model
// (three-state grid + objects) out. The node, the nodelet and the in-process pipeline all use this.
#pragma once

#include <map>
#include <string>

#include "octomap_fusion/cloud_filter.h"
#include "octomap_fusion/object_tracker.h"
#include "octomap_fusion/ray_inserter.h"
#include "retrieval_core/labelled_cloud.h"
#include "retrieval_core/world_model.h"

namespace octomap_fusion {

struct FusionParams {
  double resolution = 0.01;
  retrieval_core::OccupancyParams occupancy;
  FilterParams filter;
  InsertParams insert;
  TrackerParams tracker;
};

// Empty when the parameters make sense, else what is wrong with them.
std::string validate(const FusionParams& params);

struct InsertReport {
  bool accepted = false;
  std::string error;  // why a scan was refused (the map is then unchanged)
  FilterStats filter;
  InsertStats rays;
};

class Fusion {
 public:
  // Throws std::invalid_argument when validate(params) or the cabinet's size is not sane.
  Fusion(const retrieval_core::Cabinet& cabinet, const FusionParams& params);

  // `cloud.points` in the sensor frame, `sensor_in_cabinet` the sensor pose in the cabinet frame.
  // `cloud.labels` empty means the cloud has no labels (objects found by clustering).
  InsertReport insert(const retrieval_core::LabelledCloud& cloud, const Eigen::Isometry3d& sensor_in_cabinet);
  // The same with the sensor pose the cloud carries (`sensor_in_base`) and the cabinet's pose.
  InsertReport insert(const retrieval_core::LabelledCloud& cloud) {
    return insert(cloud, map_.cabinet().pose().inverse() * cloud.sensor_in_base);
  }

  // Rearrangement. On failure `error` says why and nothing changes.
  bool objectPicked(int label, std::string* error = nullptr);
  bool objectPlaced(int label, const retrieval_core::Pose2D& pose, std::string* error = nullptr);

  void reset();  // everything unobserved, no objects
  void setLabelTable(const std::map<uint32_t, LabelInfo>& table) { tracker_.setLabelTable(table); refreshObjects(); }
  void setClassShapes(const std::map<std::string, retrieval_core::ShapeType>& shapes) { tracker_.setClassShapes(shapes); }
  void setTarget(const std::string& name_or_class) { tracker_.setTarget(name_or_class); refreshObjects(); }

  const retrieval_core::WorldModel& map() const { return map_; }
  const ObjectTracker& tracker() const { return tracker_; }
  const FusionParams& params() const { return params_; }
  size_t scans() const { return scans_; }

 private:
  void refreshObjects() {
    map_.objects = tracker_.estimates();
    map_.glimpses = tracker_.glimpses();
  }
  // Cells of an object's fitted model, grown by `margin`, plus the cells holding its points.
  std::vector<uint32_t> objectFootprintCells(int label, double margin) const;

  FusionParams params_;
  retrieval_core::WorldModel map_;
  RayInserter inserter_;
  ObjectTracker tracker_;
  size_t scans_ = 0;
};

}  // namespace octomap_fusion
