// Putting down the object the gripper holds after an executed retrieval, ROS-free, over the robot
// ports: at a floor pose the caller gives, or at the free spot nearest to where it was taken from
// (that spot first: the object just left it, so its cells are known free). A place is a transit
// carrying the object to the first waypoint outside the opening, the reach (MotionPlanner::reach) to the
// floor pose, the release (the map follows: objectPlaced at the pose the arm reports) and the
// reach reversed back out. Nothing moves before the whole motion is planned; a refused pose says why.
#pragma once

#include <optional>
#include <string>

#include "retrieval_core/robot_ports.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_planner/cancel.h"
#include "retrieval_planner/collision_world.h"
#include "retrieval_planner/motion_planner.h"
#include "retrieval_planner/pipeline.h"

namespace retrieval_planner {

// What the gripper holds: the object's perception label, its fitted model (pose: where it stood),
// its pose in the grasp frame, and the reach the arm took to it (pre-grasp ... grasp; its cells,
// robot and object, are known free: the arm passed there).
struct HeldItem {
  int label = 0;
  HeldObject object;
  JointPath reach;
};

// The target of a successful plan, as the gripper holds it once the plan has been executed: the
// grasp is the one at the end of the target's reach. nullopt when the plan did not succeed.
std::optional<HeldItem> heldAfterRetrieval(const retrieval_core::UR5eModel& robot, const PipelineResult& result);

struct PlaceRequest {
  bool at_pose = false;         // place at `pose`, else at the free spot nearest to where the object was taken from
  retrieval_core::Pose2D pose;  // cabinet frame (x, y of the object's centre, yaw)
  double time_limit = 30.0;     // s of planning, over every candidate spot
  double clearance = 0.01;      // m a placed footprint keeps from other objects and the walls
  double lattice_step = 0.02;   // m between the free spots tried
  int max_spots = 40;           // free spots whose motion is planned at most
  MotionPlannerOptions motion;
};

struct PlaceResult {
  bool success = false;
  std::string message;            // why not, or where it went
  retrieval_core::Pose2D placed;  // where the arm reports the object standing
  int spots_tried = 0;            // candidate spots whose motion was planned
};

PlaceResult placeHeldObject(const retrieval_core::UR5eModel& robot, const HeldItem& held, const PlaceRequest& request,
                            retrieval_core::ArmBackend& arm, retrieval_core::PerceptionBackend& perception,
                            const CancelToken* cancel = nullptr);

}  // namespace retrieval_planner
