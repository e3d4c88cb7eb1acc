// Reach corridors: does the hand, moved along a reach's TCP waypoints (reach_path.h), meet an
// object? Only the shapes fixed to tool0 (gripper, camera, wrist 3) are swept, as the forearm's path
// depends on the IK branch: a hit is a hit for every branch. The scene generator uses it to promise
// that no grasp of the target is free without moving something.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "retrieval_core/reachability.h"
#include "retrieval_core/scene.h"

namespace retrieval_core {

// The hand swept along `waypoints` (cabinet frame TCP poses, at most 2 cm apart when checked)
// meets `object` (taken as boxes inside it, so that a hit is certain).
bool reachCorridorHits(const Cabinet& cabinet, const std::vector<Eigen::Isometry3d>& waypoints,
                       const SceneObject& object);

// Every (grasp, reach) pair of `object` by `params` as waypoints only (grasps used as sampled,
// the reach options of reach_path.h), before any IK: what the corridor checks run over.
std::vector<ReachableGrasp> reachCandidates(const Cabinet& cabinet, const SceneObject& object,
                                            const ReachabilityParams& params);

}  // namespace retrieval_core
