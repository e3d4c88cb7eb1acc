// Seeded scene generator (paper §IV): a small or large cabinet at the default placement, one target
// and 5-8 other YCB-like objects standing upright, no overlaps, the target retrievable and every
// reachable grasp of it blocked by at least one other object, so that the target cannot be
// retrieved without moving something. Three styles:
//  - paper (the benchmark default): the paper's distribution. Every object at a uniformly random
//    yaw, of any class (a cracker box and a banana among them, some too wide for the jaws: those
//    are obstacles that cannot be moved); the target anywhere on the floor where some grasp of the
//    full grasp set (grasp_set.h) retrieves it alone; the other objects packed around it.
//  - authors: the paper style laid out by the rules of the authors' published code (their scenes,
//    REFERENCE_NOTES.md): the other objects anywhere on the floor, at least 0.16 m apart and 0.20 m
//    from the target (centre to centre). Sparser than paper's packing, so fewer objects hide others.
//  - easy: the project's first generator. Only classes the jaws fit across, box yaws turning a face
//    the jaws fit towards the opening, every object pickable alone by a narrow cone of level side
//    grasps, the blockers placed in that cone's insertion corridors.
// Uses retrieval_core::Random only and rounds every value to 1 mm / 1 mrad: the same seed gives the
// same scene on every machine.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "retrieval_core/reachability.h"
#include "retrieval_core/scene.h"

namespace retrieval_core {

enum class SceneSize { kSmall, kLarge };
enum class SceneStyle { kPaper, kEasy, kAuthors };
const char* sceneStyleName(SceneStyle style);  // "paper", "easy", "authors"
bool parseSceneStyle(const std::string& name, SceneStyle* style);

struct ObjectClass {
  std::string name;
  ShapeType shape;
  Eigen::Vector3d size;  // box: extents; cylinder: (2r, 2r, h)
};

// The classes a style draws from. easy: only classes the jaws fit across some side; paper and
// authors: all of them, including ones too wide to be picked.
const std::vector<ObjectClass>& generatorObjectClasses(SceneStyle style);

struct GeneratorStats {
  int attempts = 0;  // whole-scene attempts until every constraint held
};

// Throws std::runtime_error when no valid scene was found (not observed with these classes).
Scene generateScene(uint64_t seed, SceneSize size, SceneStyle style, GeneratorStats* stats = nullptr);
// The same with `objects` objects, the target included (paper and authors only; 0: the style's 6-9), for
// the benchmark's scale sweep. The seed's cabinet is the same as without it. Throws
// std::invalid_argument outside [kMinSceneObjects, kMaxSceneObjects].
constexpr int kMinSceneObjects = 2, kMaxSceneObjects = 16;
Scene generateScene(uint64_t seed, SceneSize size, SceneStyle style, int objects, GeneratorStats* stats = nullptr);

// The grasps each style promises the target is retrievable by (and blocked for): paper = the full
// grasp set (the planner's; authors too), easy = its level and 20 deg grasps within 45 deg of straight in.
ReachabilityParams styleGraspParams(SceneStyle style);
// The blocking check of a style: its grasp set, sampled densely for easy (2.5 deg yaw and pitch
// steps, heights every 10 %), with a looser reachability test (no seating, nothing carried, 4 cm
// steps), so that more grasps count as reachable and each of them has to be blocked.
ReachabilityParams blockingCheckParams(SceneStyle style);

// Indices of the objects (other than `target_index`) the hand meets along the reach of `grasp`.
std::vector<int> reachCorridorHits(const Scene& scene, int target_index, const ReachableGrasp& grasp);

// True when the target has a reachable grasp (blockingCheckParams(style)) whose reach corridor is
// free: then it could be retrieved without moving anything. `free_grasp` receives it.
bool targetDirectlyRetrievable(const Scene& scene, SceneStyle style, ReachableGrasp* free_grasp = nullptr);

}  // namespace retrieval_core
