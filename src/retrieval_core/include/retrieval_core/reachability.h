// Can the UR5e side-grasp an object through the cabinet opening, the way retrieval_planner's
// straight insertion does it (MotionPlanner::straightInsertion)? The grasp first sits back along
// its approach until the hand clears the object (seatGrasp); then, from a pre-grasp in front of the
// opening, an IK branch follows the straight line in to the grasp (IK every insertion_step, no
// joint jumps, the joint segments between samples checked too) with every link clearing the
// cabinet walls and, when `carry`, the object carried back out along that line clearing them as
// well; at the grasp the hand keeps clear of the object. The steps and tolerances are the
// planner's; the geometry is this library's own (arm_clearance.h), grown by wall_clearance and
// with a cylinder checked as its bounding box, so that it is never looser than the planner's FCL
// check. Other objects are not obstacles here: the scene generator checks them separately
// (insertion corridors).
#pragma once

#include <optional>
#include <vector>

#include "retrieval_core/arm_clearance.h"
#include "retrieval_core/side_grasps.h"
#include "retrieval_core/ur5e_model.h"

namespace retrieval_core {

struct ReachabilityParams {
  SideGraspParams grasps;
  std::vector<double> rolls{0.0, M_PI};  // about the approach: camera above / below the gripper
  double wall_clearance = 0.005;         // every link shape (and the carried object) this far from the walls
  double pregrasp_margin = 0.02;         // insertion corridors: fingertips this far in front of the opening
  // The planner's rules (retrieval_planner MotionPlannerOptions and CollisionWorld defaults; a test
  // there checks that they agree).
  double pregrasp_outside = 0.03;        // the pre-grasp TCP this far in front of the opening (cabinet x) ...
  double carry_margin = 0.01;            // ... plus the object's footprint radius and this when `carry`
  bool carry = true;                     // the object carried back out along the line must clear the walls
  double carry_lift = 0.0008;            // the carried object is checked this much above where it stood
  bool seat = true;                      // the hand clear of the object at the grasp (seated up to max_seat_back)
  double object_clearance = 0.003;       // that far from the object
  double max_seat_back = 0.025;          // the grasp may sit back along its approach this much
  double seat_step = 0.005;
  double insertion_step = 0.01;          // m between IK samples along the insertion
  double max_joint_step = 0.25;          // rad between samples: more means another IK branch
  double check_step = 0.02;              // rad between checked configurations on each joint segment
};

struct ReachableGrasp {
  GraspCandidate grasp;                  // grasp_in_cabinet includes the roll
  double roll = 0.0;
  Eigen::Isometry3d pregrasp_in_cabinet = Eigen::Isometry3d::Identity();
  JointVector q_grasp = JointVector::Zero();
  JointVector q_pregrasp = JointVector::Zero();
};

// Distance along the approach from the grasp back to the pre-grasp (fingertips outside the opening).
double pregraspDistance(const Eigen::Isometry3d& grasp_in_cabinet, double margin);

// The pre-grasp of the planner's straight insertion (cabinet frame): the TCP moved back along the
// approach until it stands `outside` in front of the opening.
Eigen::Isometry3d insertionPregrasp(const Eigen::Isometry3d& grasp_in_cabinet, double outside);

// The grasp moved back along its approach in seat_step steps (at most max_seat_back) until some IK
// solution (seeded at home) keeps every link shape object_clearance clear of `object`; nullopt when
// none does. The planner seats its grasps with this same function.
std::optional<Eigen::Isometry3d> seatGrasp(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                                           const Eigen::Isometry3d& grasp_in_cabinet, const ReachabilityParams& params);

// The robot at q keeps `clearance` from `object` (a cylinder taken as its bounding box, square to
// `yaw` in the cabinet frame).
bool armClearsObject(const UR5eModel& model, const Cabinet& cabinet, const JointVector& q, const SceneObject& object,
                     double yaw, double clearance);

// One grasp of `object` (grasp frame in the cabinet frame): reachable as described above (seated
// when params.seat)? Fills `out` (with the seated grasp).
bool graspReachable(const UR5eModel& model, const Cabinet& cabinet, const SceneObject& object,
                    const Eigen::Isometry3d& grasp_in_cabinet, const ReachabilityParams& params,
                    ReachableGrasp* out = nullptr);

// The reachable side grasps of `object` standing in `cabinet`, in sampleSideGrasps order (each
// candidate once per roll). With first_only the search stops at the first one.
std::vector<ReachableGrasp> reachableSideGrasps(const UR5eModel& model, const Cabinet& cabinet,
                                                const SceneObject& object, const ReachabilityParams& params,
                                                bool first_only = false);

// Some side grasp of scene.objects[index] is reachable (false for a bad index). (No defaulted
// params argument: GCC 12 warns falsely about defaulted temporaries holding vectors.)
bool sideGraspReachable(const Scene& scene, int index, const ReachabilityParams& params,
                        ReachableGrasp* grasp = nullptr);
bool sideGraspReachable(const Scene& scene, int index);

}  // namespace retrieval_core
