// f_orp (paper Eq. 4): the target's reach-and-retrieve path and swept volume V_target (the grasp
// with the smallest one), the objects O that meet V_target, their pick paths and swept volumes V^i,
// and which cells of each swept volume are still unobserved (the input of SAS). Objects that cannot
// be picked are planned around as fixed obstacles; when nothing works, the failure says why in
// words a user can act on (reach_diagnosis.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "retrieval_core/world_model.h"
#include "retrieval_planner/grasp_generator.h"
#include "retrieval_planner/motion_planner.h"
#include "retrieval_planner/reach_diagnosis.h"
#include "retrieval_planner/swept_volume.h"

namespace retrieval_planner {

// A reach to a grasp and the retreat carrying the object back out along the same path.
struct GraspMotion {
  int object = -1;                       // index into WorldModel::objects
  Eigen::Isometry3d grasp_in_cabinet = Eigen::Isometry3d::Identity();
  HeldObject held;                       // the object as carried with this grasp
  JointPath reach;                       // pre-grasp ... grasp; the retreat is its reverse, carrying `held`
  VoxelSet swept;                        // robot along the reach + robot and object along the retreat
  VoxelSet unobserved;                   // cells of `swept` that are unknown space (WorldModel::unknownSpaceMask)
  bool straight = true;                  // false when RRTConnect planned the reach (not a Cartesian one)
};

// How f_orp chooses among an object's grasps.
struct GraspChoice {
  int kept = 6;               // the first this many grasps with a Cartesian reach are swept; the smallest wins
  bool ompl_fallback = true;  // RRTConnect when no Cartesian reach works ...
  int rrt_runs = 6;           // ... at most this many runs over the grasps whose end configuration is free
};

struct ReachabilityOptions {
  // The paper plans the target path "without considering other objects"; the blocking objects are
  // what the rearrangement is for.
  bool ignore_movable_for_target = true;
  // False: paths may cross unobserved cells (they are what SAS will look at); the search treats
  // any still-unobserved swept cell as blocked.
  bool unobserved_blocks_paths = false;
  GraspChoice choice;
  MotionPlannerOptions motion;
  // Sweeps shared with the other planning of a run (none: every sweep is made afresh).
  std::shared_ptr<SweepCache> sweep_cache;
};

struct ReachabilityResult {
  bool ok = false;
  ReachFailure failure = ReachFailure::kNone;  // why not, when !ok ...
  std::string message;                   // ... in words, with the numbers
  GraspMotion target;
  std::vector<int> blocking;             // O: indices into WorldModel::objects meeting V_target
  std::vector<std::optional<GraspMotion>> picks;  // per blocking object (each has one when ok)
  // Objects that met an earlier target path and have no pick motion: fixed obstacles the target
  // path was planned around (and why each cannot be picked).
  std::vector<int> unpickable;
  std::vector<std::string> unpickable_why;
};

// One grasp's motion: the Cartesian reaches first (MotionPlanner::reach), RRTConnect from the
// first waypoint outside the opening otherwise. `world`
// must have the object itself (and whatever should be ignored) disabled. With `seat` the grasp may
// sit back along its approach until the hand clears the object (MotionPlanner::seatGrasp);
// without, it is used as given (a carried object keeps the grasp it was picked with).
std::optional<GraspMotion> planGraspMotion(const MotionPlanner& planner, const SweptVolumeBuilder& sweeper,
                                           const retrieval_core::WorldModel& map, int object_index,
                                           const retrieval_core::SceneObject& object,
                                           const Eigen::Isometry3d& grasp_in_cabinet, bool ompl_fallback,
                                           const Budget& budget, bool seat = true);

// The grasp's path only (seated when `seat`; no sweep): Cartesian reach, RRTConnect when
// `ompl_fallback` (one run per free entry outside the opening, while `rrt_runs_left`, when given,
// counted down, stays positive). sweepGraspMotion adds the swept volume and its unobserved cells.
std::optional<GraspMotion> planGraspPath(const MotionPlanner& planner, int object_index,
                                         const retrieval_core::SceneObject& object,
                                         const Eigen::Isometry3d& grasp_in_cabinet, bool ompl_fallback,
                                         const Budget& budget, bool seat, int* rrt_runs_left = nullptr);
bool sweepGraspMotion(const MotionPlanner& planner, const SweptVolumeBuilder& sweeper,
                      const retrieval_core::WorldModel& map, const Budget& budget, GraspMotion* motion);

// The paper's choice (§III-B.1): among the object's grasps with a motion (GraspChoice), the one
// with the smallest swept volume.
std::optional<GraspMotion> bestGraspMotion(const MotionPlanner& planner, const SweptVolumeBuilder& sweeper,
                                           const GraspGenerator& grasps, const retrieval_core::WorldModel& map,
                                           int object_index, const GraspChoice& choice, const Budget& budget);

ReachabilityResult planReachability(const retrieval_core::UR5eModel& robot, const retrieval_core::WorldModel& map,
                                    const GraspGenerator& grasps, const ReachabilityOptions& options,
                                    const Budget& budget);

// Index of the target in map.objects (model.target), -1 when none or several are flagged.
int targetIndex(const retrieval_core::WorldModel& map);

// Does `motion` meet `object`: its cells meet the motion's swept volume, and the robot along the
// motion or the object carried back out comes within the planner's blocking_clearance of it.
bool motionMeets(const MotionPlanner& planner, const retrieval_core::WorldModel& map, const GraspMotion& motion,
                 const retrieval_core::SceneObject& object);
// The objects of the map (indices, motion.object excluded) the motion meets.
std::vector<int> objectsMet(const MotionPlanner& planner, const retrieval_core::WorldModel& map, const GraspMotion& motion);

}  // namespace retrieval_planner
