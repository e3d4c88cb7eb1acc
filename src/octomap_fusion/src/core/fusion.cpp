#include "octomap_fusion/fusion.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace octomap_fusion {

using retrieval_core::CellState;

std::string validate(const FusionParams& p) {
  std::ostringstream e;
  const auto prob = [](double v) { return std::isfinite(v) && v > 0.0 && v < 1.0; };
  if (!(std::isfinite(p.resolution) && p.resolution >= 0.002 && p.resolution <= 0.2))
    e << "resolution must lie in [0.002, 0.2] m (got " << p.resolution << "); ";
  const auto& o = p.occupancy;
  if (!prob(o.prob_hit) || o.prob_hit <= 0.5) e << "sensor_model/hit must lie in (0.5, 1) (got " << o.prob_hit << "); ";
  if (!prob(o.prob_miss) || o.prob_miss >= 0.5) e << "sensor_model/miss must lie in (0, 0.5) (got " << o.prob_miss << "); ";
  if (!prob(o.clamping_thres_min) || !prob(o.clamping_thres_max) || o.clamping_thres_min >= o.clamping_thres_max)
    e << "need 0 < sensor_model/min < sensor_model/max < 1 (got " << o.clamping_thres_min << ", "
      << o.clamping_thres_max << "); ";
  if (!prob(o.occupancy_thres) || o.occupancy_thres < o.clamping_thres_min || o.occupancy_thres > o.clamping_thres_max)
    e << "occupancy_thres must lie between the clamping thresholds (got " << o.occupancy_thres << "); ";
  const auto& f = p.filter;
  if (!(std::isfinite(f.min_range) && f.min_range >= 0.0)) e << "min_range must be >= 0 (got " << f.min_range << "); ";
  if (!std::isfinite(f.max_range) || (f.max_range > 0.0 && f.max_range <= f.min_range))
    e << "max_range must be <= 0 (unlimited) or above min_range (got " << f.max_range << "); ";
  if (!(std::isfinite(f.crop_margin) && f.crop_margin >= 0.0)) e << "crop_margin must be >= 0; ";
  if (!(std::isfinite(f.voxel_leaf) && f.voxel_leaf >= 0.0)) e << "voxel_leaf must be >= 0 (0 = off); ";
  if (!(std::isfinite(f.surface_tolerance) && f.surface_tolerance >= 0.0 && f.surface_tolerance < p.resolution))
    e << "surface_tolerance must lie in [0, resolution); ";
  if (p.insert.dedupe_subdivision < 0 || p.insert.dedupe_subdivision > 8) e << "dedupe_subdivision must lie in [0, 8]; ";
  if (p.insert.threads < 1 || p.insert.threads > 16) e << "insert threads must lie in [1, 16]; ";
  const auto& t = p.tracker;
  if (!(t.target_seen_fraction >= 0.0 && t.target_seen_fraction <= 1.0)) e << "target_seen_fraction must lie in [0, 1]; ";
  if (!(t.point_lattice > 0.0 && t.point_lattice <= 0.05)) e << "point_lattice must lie in (0, 0.05] m; ";
  if (t.min_points < 1) e << "min_points must be >= 1; ";
  if (t.max_tracks < 1 || t.max_tracks > 100000) e << "max_tracks must lie in [1, 100000]; ";
  if (!(t.min_box_extent >= 0.0 && t.min_box_extent <= 0.2)) e << "min_box_extent must lie in [0, 0.2] m (0 = no prior); ";
  if (!(t.max_box_depth >= t.min_box_extent && t.max_box_depth <= 0.5))
    e << "max_box_depth must lie in [min_box_extent, 0.5] m; ";
  if (!(t.clustering.tolerance > 0.0)) e << "cluster tolerance must be > 0; ";
  if (t.clustering.min_points < 1 || t.clustering.max_points < t.clustering.min_points)
    e << "need 1 <= cluster min_points <= max_points; ";
  if (!(t.label_vote.cell >= 0.0 && t.label_vote.cell <= 0.05)) e << "label_vote cell must lie in [0, 0.05] m (0 = no vote); ";
  return e.str();
}

namespace {
const retrieval_core::Cabinet& checked(const retrieval_core::Cabinet& c, const FusionParams& p) {
  const std::string err = validate(p);
  if (!err.empty()) throw std::invalid_argument("octomap_fusion: " + err);
  for (double v : {c.depth, c.width, c.height})
    if (!(std::isfinite(v) && v >= 2 * p.resolution && v <= 5.0))
      throw std::invalid_argument("octomap_fusion: cabinet sizes must lie in [2 cells, 5 m]");
  if (!std::isfinite(c.x + c.y + c.z + c.yaw)) throw std::invalid_argument("octomap_fusion: cabinet pose not finite");
  return c;
}
}  // namespace

Fusion::Fusion(const retrieval_core::Cabinet& cabinet, const FusionParams& params)
    : params_(params), map_(checked(cabinet, params), params.resolution, params.occupancy), tracker_(params.tracker) {}

InsertReport Fusion::insert(const retrieval_core::LabelledCloud& cloud, const Eigen::Isometry3d& sensor_in_cabinet) {
  InsertReport r;
  if (!sensor_in_cabinet.matrix().allFinite()) {
    r.error = "sensor pose is not finite";
    return r;
  }
  if (!cloud.labels.empty() && cloud.labels.size() != cloud.points.size()) {
    r.error = "labels (" + std::to_string(cloud.labels.size()) + ") and points (" +
              std::to_string(cloud.points.size()) + ") differ in number";
    return r;
  }
  if (cloud.points.empty()) {
    r.error = "empty cloud";
    return r;
  }
  FilteredCloud rays = filterCloud(cloud, sensor_in_cabinet, map_.cabinet(), params_.filter, &r.filter);
  // An object in the gripper is seen where it is carried: its returns clear the space in front of
  // it but mark nothing occupied, or the carrying path would leave ghosts.
  if (rays.has_labels)
    for (size_t i = 0; i < rays.ends.size(); ++i)
      if (rays.hit[i] && rays.labels[i] != 0 && tracker_.held(static_cast<int>(rays.labels[i]))) rays.hit[i] = 0;
  if (rays.ends.empty()) {
    r.error = "no usable point (all non-finite, out of range or away from the cabinet)";
    return r;
  }
  r.rays = inserter_.insert(rays, map_, params_.insert);
  tracker_.update(rays, &map_);
  refreshObjects();
  ++scans_;
  r.accepted = true;
  return r;
}

std::vector<uint32_t> Fusion::objectFootprintCells(int label, double margin) const {
  std::vector<uint32_t> cells;
  if (const auto* e = tracker_.find(label)) cells = map_.objectCells(e->model, margin).cells();
  if (const auto* pts = tracker_.points(label))
    for (const auto& p : *pts) {
      const Eigen::Vector3i c = map_.grid().cellOf(p.cast<double>());
      if (map_.grid().inside(c)) cells.push_back(map_.grid().linear(c));
    }
  return cells;
}

bool Fusion::objectPicked(int label, std::string* error) {
  if (!tracker_.find(label)) {
    if (error) *error = "no object with label " + std::to_string(label) + " has been seen";
    return false;
  }
  if (tracker_.held(label)) {
    if (error) *error = "object " + std::to_string(label) + " is already held";
    return false;
  }
  // Its cells become unknown (not free: the picked object may have hidden something behind it).
  // Grown by a cell: the fit may be off by part of one.
  for (uint32_t c : objectFootprintCells(label, map_.grid().resolution)) map_.setState(c, CellState::kUnobserved);
  tracker_.picked(label);
  refreshObjects();
  return true;
}

bool Fusion::objectPlaced(int label, const retrieval_core::Pose2D& pose, std::string* error) {
  const auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!tracker_.find(label)) return fail("no object with label " + std::to_string(label) + " has been seen");
  if (!tracker_.held(label)) return fail("object " + std::to_string(label) + " was not picked");
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) return fail("pose is not finite");
  if (!map_.cabinet().containsInner(Eigen::Vector3d(pose.x, pose.y, 0.0)))
    return fail("pose lies outside the cabinet");
  tracker_.placed(label, pose);
  for (uint32_t c : objectFootprintCells(label, 0.0)) map_.setState(c, CellState::kOccupied);
  refreshObjects();
  return true;
}

void Fusion::reset() {
  map_.clear();
  tracker_.clear();
  scans_ = 0;
}

}  // namespace octomap_fusion
