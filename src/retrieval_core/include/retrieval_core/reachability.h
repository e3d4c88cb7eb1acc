// Can the UR5e grasp an object through the cabinet opening and carry it out, the way
// retrieval_planner plans it? The grasp first sits back along its approach until the hand clears
// the object while the jaws still hold it (seatGrasp); then one of the reach shapes of
// reach_path.h is followed with every link clearing the cabinet walls and, when `carry`, the object
// carried back out along the same path clearing them as well; at the grasp the hand keeps clear of
// the object. The steps and tolerances are the planner's; the geometry is this library's own
// (arm_clearance.h), grown by wall_clearance and with a cylinder checked as its bounding box, so
// that it is never looser than the planner's FCL check. Other objects are not obstacles here: the
// scene generator checks them separately (reach corridors).
#pragma once

#include <optional>
#include <vector>

#include "retrieval_core/arm_clearance.h"
#include "retrieval_core/grasp_set.h"
#include "retrieval_core/reach_path.h"
#include "retrieval_core/ur5e_model.h"

namespace retrieval_core {

struct ReachabilityParams {
  GraspSetParams grasps;
  double wall_clearance = 0.005;   // every link shape (and the carried object) this far from the walls
  // The planner's rules (retrieval_planner MotionPlannerOptions and CollisionWorld defaults; a test
  // there checks that they agree).
  ReachPathParams path;
  double carry_margin = 0.01;      // carrying, the first waypoint moves out by the footprint radius + this
  bool carry = true;               // the object carried back out along the path must clear the walls
  double carry_lift = 0.0008;      // the carried object is checked this much above where it stood
  bool seat = true;                // the hand clear of the object at the grasp (seated while the jaws hold)
  double object_clearance = 0.003; // that far from the object
  double seat_step = 0.005;        // seating moves back along the approach in these steps
  CartesianFollowParams follow;
  // Objects every configuration of the reach keeps object_clearance from (the arm's link shapes;
  // cylinders as their bounding boxes). None by default: the object stands alone.
  std::vector<SceneObject> obstacles;
};

struct ReachableGrasp {
  GraspCandidate grasp;            // grasp_in_cabinet: the seated grasp
  std::vector<Eigen::Isometry3d> waypoints;  // the reach followed, first outside the opening, last = the grasp
  JointVector q_grasp = JointVector::Zero();
  JointVector q_entry = JointVector::Zero();
};

// The grasp moved back along its approach in seat_step steps, as long as the jaws still hold the
// object (gripper.h), until some IK solution (seeded at home) keeps every link shape
// object_clearance clear of `object`; nullopt when none does. The planner seats with this function.
std::optional<Eigen::Isometry3d> seatGrasp(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                                           const Eigen::Isometry3d& grasp_in_cabinet, const ReachabilityParams& params);

// The robot at q keeps `clearance` from `object` (a cylinder taken as its bounding box, square to
// `yaw` in the cabinet frame).
bool armClearsObject(const UR5eModel& model, const Cabinet& cabinet, const JointVector& q, const SceneObject& object,
                     double yaw, double clearance);

// One reach (waypoints from reachWaypointOptions, the last one the grasp, used as it is) followed
// with the walls, the carried object and the hand's clearance of the object checked as below.
bool reachFollowable(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                     const std::vector<Eigen::Isometry3d>& waypoints, const ReachabilityParams& params,
                     ReachableGrasp* out = nullptr);

// One grasp of `object` (grasp frame in the cabinet frame): reachable as described above (seated
// when params.seat)? Fills `out` (with the seated grasp and the reach followed).
bool graspReachable(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                    const Eigen::Isometry3d& grasp_in_cabinet, const ReachabilityParams& params,
                    ReachableGrasp* out = nullptr);

// The reachable grasps of `object` standing alone in `cabinet`, in sampleGrasps order. With
// first_only the search stops at the first one.
std::vector<ReachableGrasp> reachableGrasps(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                                            const ReachabilityParams& params, bool first_only = false);

// Some grasp of scene.objects[index], standing alone in the cabinet, is reachable (false for a bad
// index). (No defaulted params argument: GCC 12 warns falsely about defaulted temporaries holding
// vectors.)
bool reachableAlone(const Scene& scene, int index, const ReachabilityParams& params, ReachableGrasp* grasp = nullptr);
bool reachableAlone(const Scene& scene, int index);

}  // namespace retrieval_core
