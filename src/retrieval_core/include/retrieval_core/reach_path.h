// The reach to a grasp through the cabinet opening, as a Cartesian TCP path at the grasp's
// orientation, and the rule that turns it into a joint path: IK at every sample, one IK branch
// followed from the first waypoint, every sample and the joint segment between samples tested.
// One rule for the planner (FCL collision world), the scene generator and the reachability survey
// (this library's box geometry): they differ only in the configuration test they pass in.
//
// Two shapes of reach (the retreat carrying the object is the same path backwards):
//  - straight: in along the approach axis from where it leaves the opening (level and slightly
//    pitched grasps that face the opening);
//  - bent: straight into the cabinet (+x) at the height and sideways position of a pre-grasp that
//    stands clear of the object along the approach, then along the approach to the grasp (steep
//    yaws, steep pitches, top grasps, or a straight line that meets a wall).
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <vector>

#include "retrieval_core/scene.h"
#include "retrieval_core/types.h"
#include "retrieval_core/ur5e_model.h"

namespace retrieval_core {

struct ReachPathParams {
  double outside = 0.03;          // the first TCP waypoint this far in front of the opening (cabinet x)
  double approach_clear = 0.02;   // bent reach: at the pre-grasp the fingertips stand this far off the object
};

// TCP waypoints (cabinet frame, all at the grasp's orientation), first = outside the opening, last
// = the grasp. `outside_extra` moves the first waypoint further out (a carried object must leave
// the opening too). The straight reach first when the approach axis leaves through the opening,
// then the bent one.
std::vector<std::vector<Eigen::Isometry3d>> reachWaypointOptions(const Cabinet& cabinet, const SceneObject& object,
                                                                 const Eigen::Isometry3d& grasp_in_cabinet,
                                                                 const ReachPathParams& params, double outside_extra);

struct CartesianFollowParams {
  double step = 0.01;            // m between IK samples along each segment
  double max_joint_jump = 0.25;  // rad between consecutive samples: more means another IK branch
  double check_step = 0.02;      // rad between tested configurations on each joint segment
};

using ConfigurationTest = std::function<bool(const JointVector&)>;

// IK of a grasp-frame pose (cabinet frame) nearest to `seed` first.
std::vector<JointVector> graspIK(const UR5eModel& model, const Cabinet& cabinet, const Eigen::Isometry3d& grasp,
                                 const JointVector& seed);

// The joint path (one configuration per sample, first waypoint ... last) of the first IK branch
// at the first waypoint (nearest `seed` first) along which every sample and every joint segment
// between samples passes `valid`, and whose last configuration passes `accept_end` (when given).
// nullopt when no branch does, or as soon as `stop` (when given) returns true.
std::optional<JointPath> followCartesianPath(const UR5eModel& model, const Cabinet& cabinet,
                                             const std::vector<Eigen::Isometry3d>& waypoints, const JointVector& seed,
                                             const CartesianFollowParams& params, const ConfigurationTest& valid,
                                             const ConfigurationTest& accept_end = {},
                                             const std::function<bool()>& stop = {});

}  // namespace retrieval_core
