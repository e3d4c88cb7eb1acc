// Seeded scene generator (paper §IV): a small or large cabinet at the default placement, one
// target and 5-8 other YCB-like objects standing upright, no overlaps, the target reachable by a
// side grasp and every reachable grasp of it blocked by at least one other object, so that the
// target cannot be retrieved without moving something. Every object (target or not) has a
// reachable side grasp when standing alone in the cabinet (box yaws turn a face the jaws fit across
// towards the opening), so every object can be picked once the ones in front of it have gone. Uses retrieval_core::Random only and
// rounds every value to 1 mm / 1 mrad: the same seed gives the same scene on every machine.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "retrieval_core/reachability.h"
#include "retrieval_core/scene.h"

namespace retrieval_core {

enum class SceneSize { kSmall, kLarge };

struct ObjectClass {
  std::string name;
  ShapeType shape;
  Eigen::Vector3d size;  // box: extents; cylinder: (2r, 2r, h)
};

// The classes the generator draws from; every one fits the gripper across some side.
const std::vector<ObjectClass>& generatorObjectClasses();

struct GeneratorStats {
  int attempts = 0;  // whole-scene attempts until every constraint held
};

// Throws std::runtime_error when no valid scene was found (never observed with these classes).
Scene generateScene(uint64_t seed, SceneSize size, GeneratorStats* stats = nullptr);

// Grasp sampling used for "every reachable grasp is blocked": denser than the planner's default
// (2.5 deg yaw steps, 2.5 deg tilt steps, heights every 10 % of the object, both rolls), a superset of it,
// with a looser reachability test (no seating, nothing carried, 4 cm insertion steps).
ReachabilityParams blockingCheckParams();

// Indices of the objects (other than `target_index`) met by the gripper, camera and wrist 3
// swept along the straight insertion from the pre-grasp to the grasp. Only these tool-fixed
// shapes are swept, as the forearm's path depends on the IK branch: a hit is a hit for every branch.
std::vector<int> insertionCorridorHits(const Scene& scene, int target_index, const ReachableGrasp& grasp);

// True when the target has a reachable grasp (blockingCheckParams) whose insertion corridor is
// free: then it could be picked without moving anything. `free_grasp` receives it.
bool targetDirectlyRetrievable(const Scene& scene, ReachableGrasp* free_grasp = nullptr);

}  // namespace retrieval_core
