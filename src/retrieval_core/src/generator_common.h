// What both scene generator styles share (scene_generator.h); private to the generator sources.
#pragma once

#include <cmath>
#include <vector>

#include "retrieval_core/random.h"
#include "retrieval_core/reach_corridor.h"
#include "retrieval_core/scene_generator.h"

namespace retrieval_core {
namespace generator {

// Draw order: every random draw is a statement of its own, never two in one call's arguments. The
// order in which a call's arguments are evaluated is unspecified (GCC goes right to left, clang
// left to right), and a seed must give the same scene whatever the compiler. Where draws once sat
// in one call, they are now written in the order GCC drew them, so scenes are what they were.
constexpr int kPoseTries = 200;
constexpr double kObjectClearance = 0.0125;  // per object: 2.5 cm between neighbours, room for a finger
constexpr double kWallMargin = 0.005;

inline double roundTo(double v, double unit) { return std::round(v / unit) * unit; }

const UR5eModel& model();

// The footprint stands inside the floor, kWallMargin off the walls.
bool insideFloor(const Cabinet& c, const SceneObject& o);
// Inside the floor and kObjectClearance off every placed object.
bool fits(const std::vector<SceneObject>& placed, const Cabinet& c, const SceneObject& o);
SceneObject makeObject(const ObjectClass& cls, double x, double y, double yaw);
const ObjectClass& randomClass(Random& rng, SceneStyle style);
// Some grasp of `params` reaches `o` standing alone in the cabinet.
bool retrievableAlone(const Cabinet& cabinet, const SceneObject& o, const ReachabilityParams& params);
// Some grasp of `params` reaches `o` with only `obstacles` beside it, the arm clear of each along
// the whole reach.
bool retrievableBeside(const Cabinet& cabinet, const SceneObject& o, const std::vector<SceneObject>& obstacles,
                       const ReachabilityParams& params);

// The target's reaches (blockingCheckParams) and, lazily, which of them the arm can follow and
// which are blocked by the objects added so far.
class BlockingTracker {
 public:
  BlockingTracker(const Cabinet& cabinet, const SceneObject& target, SceneStyle style);
  void add(const SceneObject& o);
  // Index of the first reach that is followable and not yet blocked, or size() when none is.
  size_t firstFree();
  size_t size() const { return reaches_.size(); }
  const ReachableGrasp& reach(size_t i) const { return reaches_[i]; }

 private:
  const Cabinet& cabinet_;
  const SceneObject& target_;
  ReachabilityParams params_;
  std::vector<ReachableGrasp> reaches_;
  std::vector<bool> blocked_;
  std::vector<int> followable_;  // -1 not yet known
};

// One attempt of a style; false when this attempt's random choices cannot satisfy the constraints.
bool attemptEasy(Random& rng, const Cabinet& cabinet, std::vector<SceneObject>& objects, int& target_index);
// others: how many non-target objects (-1: the paper's five to eight). spaced: the authors' layout
// (anywhere on the floor, kAuthorsSpacing apart) instead of packed round the target.
bool attemptPaper(Random& rng, const Cabinet& cabinet, int others, bool spaced, std::vector<SceneObject>& objects,
                  int& target_index);

}  // namespace generator
}  // namespace retrieval_core
