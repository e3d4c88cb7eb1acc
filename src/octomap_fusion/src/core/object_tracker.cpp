#include "octomap_fusion/object_tracker.h"

#include <cmath>

#include "octomap_fusion/primitive_fit.h"

namespace octomap_fusion {

using retrieval_core::ObjectEstimate;

void ObjectTracker::addPoints(Track& t, const Points& pts) {
  const float inv = static_cast<float>(1.0 / params_.point_lattice);
  for (const auto& p : pts) {
    const auto axis = [inv](float v) { return static_cast<uint64_t>(static_cast<int64_t>(std::floor(v * inv)) + (1 << 20)) & 0x1FFFFF; };
    const uint64_t key = (axis(p.z()) << 42) | (axis(p.y()) << 21) | axis(p.x());
    if (t.lattice.insert(key).second) t.points.push_back(p);
  }
}

void ObjectTracker::addSensor(Track& t, const Eigen::Vector3f& origin) {
  for (const auto& s : t.sensors)
    if ((s - origin).norm() < 0.01f) return;
  t.sensors.push_back(origin);
}

void ObjectTracker::refit(Track& t, const retrieval_core::WorldModel* map) {
  ObjectEstimate& e = t.estimate;
  std::optional<retrieval_core::ShapeType> shape;
  const auto known = shapes_.find(e.model.cls);
  if (known != shapes_.end()) shape = known->second;
  BoxPrior prior;
  prior.sensors = t.sensors;
  prior.min_extent = params_.min_box_extent;
  prior.max_depth = params_.max_box_depth;
  if (map) {
    prior.cell = map->grid().resolution;
    // The object cannot be where the map has seen free space, nor outside the cabinet.
    prior.excluded = [map](const Eigen::Vector3d& p) {
      const Eigen::Vector3i c = map->grid().cellOf(p);
      return !map->grid().inside(c) || map->state(map->grid().linear(c)) == retrieval_core::CellState::kFree;
    };
  }
  const PrimitiveFit fit = fitPrimitive(t.points, shape, &prior);
  e.num_points = t.points.size();
  if (!fit.valid) return;
  t.prior_used = fit.model.shape == retrieval_core::ShapeType::kBox && fit.prior_depth > 0.0;
  // Clusters join by the footprint the points span, not by the guessed depth: an object hidden
  // behind the face must not be swallowed when a later view shows it.
  t.seen = t.prior_used ? fitBox(t.points).model : fit.model;
  e.model.shape = fit.model.shape;
  e.model.size = fit.model.size;
  e.model.pose = fit.model.pose;
  e.seen_fraction = seenFraction(e.model, t.points);
  if (e.model.target && e.seen_fraction >= params_.target_seen_fraction) t.target_reported = true;
}

void ObjectTracker::name(Track& t) const {
  ObjectEstimate& e = t.estimate;
  const auto row = table_.find(static_cast<uint32_t>(e.label));
  e.model.name = row != table_.end() ? row->second.name : "object_" + std::to_string(e.label);
  e.model.cls = row != table_.end() ? row->second.cls : "unknown";
  e.model.target = isTarget(e);
}

void ObjectTracker::setLabelTable(const std::map<uint32_t, LabelInfo>& table) {
  table_ = table;
  for (auto& [label, t] : tracks_)
    if (t.from_label) name(t);
}

void ObjectTracker::setTarget(const std::string& name_or_class) {
  target_ = name_or_class;
  for (auto& [label, t] : tracks_) {
    t.estimate.model.target = isTarget(t.estimate);
    t.target_reported = t.estimate.model.target && t.estimate.seen_fraction >= params_.target_seen_fraction;
  }
}

bool ObjectTracker::isTarget(const ObjectEstimate& e) const {
  return !target_.empty() && (e.model.name == target_ || e.model.cls == target_);
}

void ObjectTracker::update(const FilteredCloud& cloud, const retrieval_core::WorldModel* map) {
  std::unordered_set<int> touched;
  const auto add = [&](Track& t, const Points& pts) {
    addPoints(t, pts);
    addSensor(t, cloud.origin);
    refit(t, map);
    touched.insert(t.estimate.label);
  };
  if (cloud.has_labels) {
    for (const auto& [label, pts] : segmentByLabel(cloud, params_.label_vote)) {
      const bool known = tracks_.count(static_cast<int>(label)) > 0;
      if (label >= static_cast<uint32_t>(kFirstClusterLabel) || (!known && full())) {
        ++untracked_;
        continue;
      }
      Track& t = tracks_[static_cast<int>(label)];
      if (t.held) continue;  // an object in the gripper is not part of the scene
      t.estimate.label = static_cast<int>(label);
      t.from_label = true;
      name(t);
      add(t, pts);
    }
  } else {
    for (const Points& cluster : clusterEuclidean(cloud, params_.clustering)) {
      Eigen::Vector3f mean = Eigen::Vector3f::Zero();
      for (const auto& p : cluster) mean += p;
      mean /= static_cast<float>(cluster.size());
      Track* owner = nullptr;
      for (auto& [label, t] : tracks_)
        if (!t.held && t.seen.footprintContains(mean.x(), mean.y(), params_.association_margin)) {
          owner = &t;
          break;
        }
      if (!owner && full()) {
        ++untracked_;
        continue;
      }
      if (!owner) {
        const int label = next_cluster_label_++;
        owner = &tracks_[label];
        owner->estimate.label = label;
        owner->estimate.model.name = "cluster_" + std::to_string(label);
        owner->estimate.model.cls = "unknown";
      }
      add(*owner, cluster);
    }
  }
  // Free space seen by this scan may cut a guessed depth short, also of objects it did not see.
  if (map)
    for (auto& [label, t] : tracks_)
      if (t.prior_used && !t.held && !touched.count(label)) refit(t, map);
}

bool ObjectTracker::reported(const Track& t) const {
  if (t.held || static_cast<int>(t.points.size()) < params_.min_points) return false;
  return !t.estimate.model.target || t.target_reported;
}

std::vector<ObjectEstimate> ObjectTracker::estimates() const {
  std::vector<ObjectEstimate> out;
  for (const auto& [label, t] : tracks_)
    if (reported(t)) out.push_back(t.estimate);
  return out;
}

std::vector<ObjectEstimate> ObjectTracker::glimpses() const {
  std::vector<ObjectEstimate> out;
  for (const auto& [label, t] : tracks_)
    if (!t.held && t.estimate.model.target && !reported(t) && t.estimate.model.size.minCoeff() > 0.0)
      out.push_back(t.estimate);  // a primitive was fitted to its points
  return out;
}

const ObjectEstimate* ObjectTracker::find(int label) const {
  const auto it = tracks_.find(label);
  return it == tracks_.end() ? nullptr : &it->second.estimate;
}

const Points* ObjectTracker::points(int label) const {
  const auto it = tracks_.find(label);
  return it == tracks_.end() ? nullptr : &it->second.points;
}

bool ObjectTracker::held(int label) const {
  const auto it = tracks_.find(label);
  return it != tracks_.end() && it->second.held;
}

bool ObjectTracker::picked(int label) {
  const auto it = tracks_.find(label);
  if (it == tracks_.end() || it->second.held) return false;
  it->second.held = true;
  return true;
}

bool ObjectTracker::placed(int label, const retrieval_core::Pose2D& pose) {
  const auto it = tracks_.find(label);
  if (it == tracks_.end() || !it->second.held) return false;
  Track& t = it->second;
  const retrieval_core::Pose2D old = t.estimate.model.pose;
  const double dyaw = pose.yaw - old.yaw, c = std::cos(dyaw), s = std::sin(dyaw);
  // Points, the views that saw them and the seen footprint all move with the object.
  const auto move = [&](double x, double y) {
    const double dx = x - old.x, dy = y - old.y;
    return Eigen::Vector2f(static_cast<float>(pose.x + c * dx - s * dy), static_cast<float>(pose.y + s * dx + c * dy));
  };
  Points moved;
  moved.reserve(t.points.size());
  for (const auto& p : t.points) {
    const Eigen::Vector2f q = move(p.x(), p.y());
    moved.emplace_back(q.x(), q.y(), p.z());
  }
  t.points.clear();
  t.lattice.clear();
  addPoints(t, moved);
  for (auto& v : t.sensors) v.head<2>() = move(v.x(), v.y());
  const Eigen::Vector2f seen_at = move(t.seen.pose.x, t.seen.pose.y);
  t.seen.pose = {seen_at.x(), seen_at.y(), t.seen.pose.yaw + dyaw};
  t.estimate.model.pose = pose;
  t.held = false;
  return true;
}

}  // namespace octomap_fusion
