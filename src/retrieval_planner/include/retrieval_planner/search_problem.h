// The rearrangement problem every planner searches, built once from the map and f_orp's output.
// A state is where each object stands: its original pose or a slot of a placement lattice on the
// cabinet floor, plus the grasp it is held by (an object keeps the grasp it was picked with, so
// its place motion and a later re-pick use the same straight insertion). At its original pose an
// object is picked by its first collision-free grasp unless another object stands in that pick's
// swept volume; then by the first of a few alternative picks (other approach directions, computed
// when first needed) that the state leaves free, so two objects whose first picks sweep each other
// are no dead end. A slot is a lattice position and one of two orientations: the object set down
// as it stood, or turned about the vertical so that the grasp it is carried by approaches straight
// in (the approach the arm reaches farthest with; the wrist turns it in the transit outside). Everything the search
// asks ("which objects are in V_target", "is this object's pick free", "can it stand here") is a
// scan of cached 2-D footprints against ColumnMaps; the only geometry is the lazily computed,
// cached straight insertion + swept volume of each (object, slot, grasp).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "retrieval_core/random.h"
#include "retrieval_core/world_model.h"
#include "retrieval_planner/reachability.h"

namespace retrieval_planner {

using retrieval_core::Pose2D;

struct SearchOptions {
  double lattice_step = 0.02;    // spacing of candidate placements (m)
  double place_margin = 0.01;    // clearance of a placed footprint from objects, obstacles and walls
  int max_dependency_depth = 4;  // blockers of blockers ... followed this deep
  // Also offer each position turned so that the grasp an object is carried by approaches straight
  // in (off: objects are set down as they stood, e.g. for a wrist that must not turn what it holds).
  bool turned_places = true;
  // Sweeps shared with the other planning of a run (none: every sweep is made afresh).
  std::shared_ptr<SweepCache> sweep_cache;
};

struct ObjectSlot {
  int slot = -1;   // -1: the object's pose in the map; otherwise a lattice slot (position * 2 + turned)
  // Index into the object's grasps. At the original pose: -1 in a state (the pick is chosen per
  // state, pickSlot), or the grasp of an alternative pick (a Move's `from`).
  int grasp = -1;
  bool operator==(const ObjectSlot& o) const { return slot == o.slot && grasp == o.grasp; }
  bool operator<(const ObjectSlot& o) const { return slot != o.slot ? slot < o.slot : grasp < o.grasp; }
};
using SearchState = std::vector<ObjectSlot>;  // one per WorldModel object

struct Move {
  int object = -1;
  ObjectSlot from, to;
  double distance = 0.0;  // Euclidean pick-to-place distance of the object's centre
};

class SearchProblem {
 public:
  enum class Region { kOutsideTarget, kAnywhere };

  SearchProblem(const retrieval_core::UR5eModel& robot, const retrieval_core::WorldModel& map,
                const ReachabilityResult& reach, const GraspGenerator& grasps, const SearchOptions& options = {});

  size_t numObjects() const { return models_.size(); }
  int target() const { return target_; }
  const retrieval_core::WorldModel& map() const { return map_; }
  const ReachabilityResult& reachability() const { return reach_; }
  const SearchOptions& options() const { return options_; }
  const retrieval_core::SceneObject& model(int obj) const { return models_[obj]; }
  int numSlots() const { return static_cast<int>(lattice_.size()) * kTurns; }

  SearchState initial() const { return SearchState(models_.size()); }
  Pose2D pose(int obj, const ObjectSlot& s) const;
  retrieval_core::SceneObject modelAt(int obj, const ObjectSlot& s) const;

  // Non-target objects meeting V_target.
  std::vector<int> inTarget(const SearchState& s) const;
  bool terminal(const SearchState& s) const { return inTarget(s).empty(); }

  // The pick motion of an object at `s` (nullptr: no collision-free, fully observed one); at the
  // original pose with grasp -1 the first pick, with a grasp the pick by that grasp.
  const GraspMotion* pickMotion(int obj, const ObjectSlot& s) const;
  // How obj is picked in state `state`: where it stands, or at its original pose the first of its
  // picks that no other object blocks (the first pick when all are blocked).
  ObjectSlot pickSlot(const SearchState& state, int obj) const;
  int pickGrasp(const SearchState& state, int obj) const;
  // Objects in the way of the pick (not the target: every motion of the search is planned clear of
  // it); `has_motion` false when there is no pick.
  std::vector<int> pickBlockers(const SearchState& s, int obj, bool* has_motion) const;
  bool accessible(const SearchState& s, int obj) const;

  // The objects worth moving now: those in V_target whose pick is free, and, following the
  // dependency, the free blockers of those whose pick is blocked. `keep_clear` receives every
  // object whose pick still matters (their swept volumes are kept free by normal placements);
  // `unreachable` the objects of V_target that have no pick motion at all.
  std::vector<int> candidates(const SearchState& s, std::vector<int>* keep_clear = nullptr,
                              std::vector<int>* unreachable = nullptr) const;

  // Is slot `slot` a feasible place for `obj` in state `s`: footprint inside the cabinet and clear
  // (by the margin) of static obstacles, unobserved cells and the other objects; in the region; off
  // the picks of `keep_clear`; and its place motion (insertion carrying it) free of the others.
  // With `check_motion` false only the footprint tests run (no geometry call).
  bool placementFeasible(const SearchState& s, int obj, int slot, Region region,
                         const std::vector<int>& keep_clear, bool check_motion = true) const;
  // Up to `count` feasible slots, closest first, one orientation per position (as it stood if
  // that is feasible); with `rng`, the first 3*count feasible ones are
  // shuffled before `count` are kept (the authors' diversification). Stops when the budget ends.
  std::vector<int> closestPlacements(const SearchState& s, int obj, size_t count, Region region,
                                     const std::vector<int>& keep_clear, const Budget& budget,
                                     retrieval_core::Random* rng = nullptr) const;
  // All lattice slots, nearest to the object's current pose first.
  const std::vector<int>& slotsByDistance(int obj, const ObjectSlot& from) const;

  Move move(const SearchState& s, int obj, int slot) const;
  SearchState apply(const SearchState& s, const Move& m) const;

  // Footprint columns (exact cells, or grown by the margin) and the height in cells.
  const std::vector<uint32_t>& footprint(int obj, const ObjectSlot& s, bool grown) const;
  int heightCells(int obj, bool grown) const;
  bool footprintInTarget(int obj, const ObjectSlot& s) const;
  // Does the footprint of obj at s meet the (grid) cell set given as a ColumnMap.
  const ColumnMap& staticColumns() const { return static_cols_; }
  const ColumnMap& targetColumns() const { return target_cols_; }

  size_t motionsComputed() const { return motions_computed_; }
  // The budget lazily computed motions honour (between grasps; an interrupted computation is not
  // cached). Set through BudgetScope by the planners.
  const Budget* budget() const { return budget_; }
  void setBudget(const Budget* budget) const { budget_ = budget; }
  const SweptVolumeBuilder& sweeper() const { return sweeper_; }
  const MotionPlanner& motionPlanner() const { return *planner_; }
  // f_orp's target path is free of unobserved cells and of occupied cells no object explains.
  bool targetPathValid() const { return target_path_valid_; }

 private:
  static constexpr int kTurns = 2;  // orientations per lattice position: as it stood, turned
  struct MotionEntry {
    std::optional<GraspMotion> motion;
    int grasp = -1;
    ColumnMap columns;
  };
  const MotionEntry& entry(int obj, const ObjectSlot& s) const;
  bool pickBlocked(const SearchState& state, int obj, const ObjectSlot& pick) const;
  // `other`, standing at `at`, is in the way of obj's motion `pick`.
  bool blocksPick(int obj, const MotionEntry& pick, int other, const ObjectSlot& at) const;
  // Once their columns meet, is `other` standing at `at` in the way of `motion`? At its original
  // pose only when the motion really comes within blocking_clearance of it (CollisionWorld::
  // pathClearOf, cached): it stands where it was seen. Placed, always: a release may land up to a
  // centimetre off, which the cells' padding covers.
  bool inTheWay(const GraspMotion& motion, int other, const ObjectSlot& at) const;
  // The yaw obj is turned to at a turned slot when carried by `grasp`; nullopt when that grasp
  // cannot turn it (a top grasp) or it would hardly turn (then the unturned slot is the same place).
  std::optional<double> turnedYaw(int obj, int grasp) const;
  // The next alternative pick of obj at its original pose (its grasp, -1 when none is left).
  int nextAlternative(int obj) const;
  bool objectsOverlap(int a, const ObjectSlot& sa, int b, const ObjectSlot& sb) const;

  const retrieval_core::WorldModel& map_;
  ReachabilityResult reach_;
  SearchOptions options_;
  int target_ = -1;
  bool target_path_valid_ = false;
  std::vector<retrieval_core::SceneObject> models_;
  // Per object: grasp frames in the object frame (sampled ones, then the seated grasps of picks).
  mutable std::vector<std::vector<Eigen::Isometry3d>> grasps_;
  std::vector<int> sampled_grasps_;  // per object: how many of grasps_ are the generator's
  // Per object: the alternative picks found (grasps), and the next sampled grasp to try.
  mutable std::vector<std::vector<int>> alternatives_;
  mutable std::vector<int> next_try_;
  mutable std::vector<std::vector<Eigen::Isometry3d>> tried_grasps_;  // grasps tried (cabinet frame), the first pick's first
  std::vector<Eigen::Vector2d> lattice_;
  SweptVolumeBuilder sweeper_;
  std::unique_ptr<CollisionWorld> world_;  // static obstacles + walls + the target (grown); other objects off (columns handle them)
  std::unique_ptr<MotionPlanner> planner_;
  ColumnMap static_cols_, target_cols_;
  mutable std::map<std::pair<int, ObjectSlot>, MotionEntry> motions_;
  mutable std::map<std::tuple<int, int, int, bool>, std::vector<uint32_t>> footprints_;  // obj, slot, grasp, grown
  mutable std::map<std::tuple<int, int, int>, std::vector<int>> by_distance_;             // obj, from slot, grasp
  mutable std::map<std::pair<const GraspMotion*, int>, bool> meets_;  // (motion, other at its original pose)
  mutable size_t motions_computed_ = 0;
  mutable const Budget* budget_ = nullptr;
};

// Makes a problem's lazy geometry honour `budget` for the scope's lifetime (restores the previous).
class BudgetScope {
 public:
  BudgetScope(const SearchProblem& problem, const Budget& budget) : problem_(problem), previous_(problem.budget()) {
    problem_.setBudget(&budget);
  }
  ~BudgetScope() { problem_.setBudget(previous_); }
  BudgetScope(const BudgetScope&) = delete;
  BudgetScope& operator=(const BudgetScope&) = delete;

 private:
  const SearchProblem& problem_;
  const Budget* previous_;
};

}  // namespace retrieval_planner
