// Objects across views: each object's points (cabinet frame) are accumulated, thinned on a fine
// lattice so repeated views do not pile up, and refitted to a primitive after every scan. Labelled
// clouds are segmented by label; clouds without labels by clustering, each cluster joined to the
// track whose footprint it falls in. Follows rearrangement: a picked object is held (not reported)
// and a placed one moves with its points.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "octomap_fusion/segmentation.h"
#include "retrieval_core/world_model.h"

namespace octomap_fusion {

struct LabelInfo {
  std::string name;
  std::string cls;
};

struct TrackerParams {
  double point_lattice = 0.002;         // m; one stored point per lattice cell per object
  int min_points = 30;                  // an object needs this many points to be reported
  double target_seen_fraction = 0.3;    // the target is reported once this share of it is seen, then kept
  double association_margin = 0.02;     // m; a cluster joins a track whose footprint (grown by this) holds it
  // Boxes seen from one face only (primitive_fit.h BoxPrior): thinner fitted extents are grown
  // behind the face, up to the face's width but at most max_box_depth (min_box_extent 0 = never).
  double min_box_extent = 0.02;         // m
  double max_box_depth = 0.15;          // m
  // At most this many objects are tracked; points of further labels (or clusters) and of camera
  // labels >= kFirstClusterLabel only mark the map (a cloud of random labels cannot exhaust memory).
  int max_tracks = 256;
  ClusterParams clustering;
  LabelVoteParams label_vote;  // labelled clouds: stray labels voted away before they reach a track
};

class ObjectTracker {
 public:
  explicit ObjectTracker(const TrackerParams& params = {}) : params_(params) {}

  // Also renames the objects already tracked by label.
  void setLabelTable(const std::map<uint32_t, LabelInfo>& table);
  // Object classes whose shape is known (e.g. soup_can -> cylinder); others are fitted both ways.
  void setClassShapes(const std::map<std::string, retrieval_core::ShapeType>& shapes) { shapes_ = shapes; }
  // The object sought, by name or class from the label table ("" = none).
  void setTarget(const std::string& name_or_class);

  // Adds one scan's obstacle returns and refits the objects it touched. With `map` (already updated
  // with this scan) box depths guessed by the prior stop short of known-free space and the cabinet's
  // walls; those boxes are refitted after every scan, as free space grows.
  void update(const FilteredCloud& cloud, const retrieval_core::WorldModel* map = nullptr);

  // The objects to report (held objects, thin tracks and a target not yet seen enough left out).
  std::vector<retrieval_core::ObjectEstimate> estimates() const;
  // The target's tracks seen too little to be reported (below target_seen_fraction or min_points):
  // where the next view should look.
  std::vector<retrieval_core::ObjectEstimate> glimpses() const;
  // Every track by label, reported or not.
  const retrieval_core::ObjectEstimate* find(int label) const;
  const Points* points(int label) const;

  // Rearrangement: false (and no change) for an unknown or wrongly held label.
  bool picked(int label);
  bool placed(int label, const retrieval_core::Pose2D& pose);
  bool held(int label) const;

  void clear() { tracks_.clear(); next_cluster_label_ = kFirstClusterLabel; }
  // Labelled segments and clusters not tracked since construction (over max_tracks, or bad labels).
  size_t untracked() const { return untracked_; }

  // Objects found by clustering get labels from here on, clear of any camera label.
  static constexpr int kFirstClusterLabel = 1000000;

 private:
  struct Track {
    retrieval_core::ObjectEstimate estimate;
    Points points;
    std::unordered_set<uint64_t> lattice;  // occupied point lattice cells
    Points sensors;                        // origins of the scans that added points (1 cm apart)
    bool prior_used = false;               // the fitted box's depth is partly the prior's guess
    retrieval_core::SceneObject seen;      // the fit without the prior: what clusters join by
    bool held = false;
    bool from_label = false;  // segmented by the camera's label (else by clustering)
    // The target has been reported: a later fit that covers less of it (a view showed it larger)
    // does not withdraw it, or the planner would lose the object it is retrieving.
    bool target_reported = false;
  };
  void name(Track& track) const;
  void addPoints(Track& track, const Points& pts);
  void addSensor(Track& track, const Eigen::Vector3f& origin);
  void refit(Track& track, const retrieval_core::WorldModel* map);
  bool isTarget(const retrieval_core::ObjectEstimate& e) const;
  bool reported(const Track& track) const;  // among estimates()
  bool full() const { return tracks_.size() >= static_cast<size_t>(params_.max_tracks); }

  TrackerParams params_;
  std::map<uint32_t, LabelInfo> table_;
  std::map<std::string, retrieval_core::ShapeType> shapes_;
  std::string target_;
  std::map<int, Track> tracks_;
  int next_cluster_label_ = kFirstClusterLabel;
  size_t untracked_ = 0;
};

}  // namespace octomap_fusion
