// The paper and authors styles (scene_generator.h): "an arbitrary target object surrounded by
// randomly placed five to eight non-target objects" (paper §IV), any class, any yaw.
#include <algorithm>
#include <cmath>
#include <map>

#include "generator_common.h"

namespace retrieval_core {
namespace generator {

namespace {

// Objects stand within this distance (centre to centre) of the target: packed around it.
constexpr double kPackRadius = 0.22;
// The authors' layout: centres this far apart, and this far from the target.
constexpr double kAuthorsSpacing = 0.16, kAuthorsTargetSpacing = 0.20;
// How much wider than the hand's corridor the arm's swept volume may be (the planner grows fixed
// obstacles by about this much: two 1 cm cells and the hand's clearance).
constexpr double kArmSweepMargin = 0.025;

SceneObject uniformObject(Random& rng, const ObjectClass& cls, double x, double y) {
  return makeObject(cls, x, y, rng.uniform(-M_PI, M_PI));
}

double centreDistance(const SceneObject& a, const SceneObject& b) {
  return std::hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y);
}

// The authors' spacing rule for `o` among `placed` (the target first).
bool spacedOut(const std::vector<SceneObject>& placed, const SceneObject& o) {
  for (size_t i = 0; i < placed.size(); ++i)
    if (centreDistance(placed[i], o) < (i == 0 ? kAuthorsTargetSpacing : kAuthorsSpacing)) return false;
  return true;
}

}  // namespace

bool attemptPaper(Random& rng, const Cabinet& cabinet, int others, bool spaced, std::vector<SceneObject>& objects,
                  int& target_index) {
  objects.clear();
  const ReachabilityParams grasps = styleGraspParams(SceneStyle::kPaper);
  // 1. The target anywhere on the floor where some grasp of the set retrieves it alone.
  SceneObject target;
  bool placed = false;
  for (int i = 0; i < kPoseTries && !placed; ++i) {
    // y, x, class, then the yaw: one draw a statement (see "Draw order" in generator_common.h).
    const double y = rng.uniform(-0.5 * cabinet.width, 0.5 * cabinet.width);
    const double x = rng.uniform(0.0, cabinet.depth);
    const ObjectClass& cls = randomClass(rng, SceneStyle::kPaper);
    target = uniformObject(rng, cls, x, y);
    placed = insideFloor(cabinet, target) && retrievableAlone(cabinet, target, grasps);
  }
  if (!placed) return false;
  target.target = true;

  // 2. The others packed around it: uniform in a disc about the target, uniform yaws. The count is
  //    drawn even when it is given, so that a given count changes nothing else of the scene; more
  //    than eight get a wider disc (no denser than eight in the paper's). Spaced: uniform on the
  //    floor instead, by the authors' spacing rule.
  int n_others = rng.uniformInt(5, 8);
  if (others >= 0) n_others = others;
  const double pack_radius = kPackRadius * std::sqrt(std::max(1.0, n_others / 8.0));
  std::vector<SceneObject> all{target};
  for (int k = 0; k < n_others; ++k) {
    bool ok = false;
    for (int i = 0; i < kPoseTries && !ok; ++i) {
      double x, y;
      if (spaced) {
        y = rng.uniform(-0.5 * cabinet.width, 0.5 * cabinet.width);
        x = rng.uniform(0.0, cabinet.depth);
      } else {
        const double rho = pack_radius * std::sqrt(rng.uniform(0.0, 1.0)), phi = rng.uniform(-M_PI, M_PI);
        x = target.pose.x + rho * std::cos(phi), y = target.pose.y + rho * std::sin(phi);
      }
      const SceneObject o = uniformObject(rng, randomClass(rng, SceneStyle::kPaper), x, y);
      if (!fits(all, cabinet, o) || (spaced && !spacedOut(all, o))) continue;
      all.push_back(o);
      ok = true;
    }
    if (!ok) return false;
  }

  // 3. No grasp of the target is free: something has to move. And some followable reach is blocked
  //    only by objects that can be picked with the target standing (it never moves), and keeps clear
  //    of the ones that cannot, so the scene is not hopeless from the start.
  BlockingTracker tracker(cabinet, target, SceneStyle::kPaper);
  for (size_t i = 1; i < all.size(); ++i) tracker.add(all[i]);
  if (tracker.firstFree() != tracker.size()) return false;
  const ReachabilityParams loose = blockingCheckParams(SceneStyle::kPaper);
  // What a pick must keep clear of: the target and the objects the jaws hold in no direction, grown
  // as the planner grows what never moves.
  std::vector<SceneObject> fixed{grownBy(target, kArmSweepMargin)};
  for (size_t i = 1; i < all.size(); ++i)
    if (sampleGrasps(all[i], grasps.grasps).empty()) fixed.push_back(grownBy(all[i], kArmSweepMargin));
  std::map<size_t, bool> pickable;
  auto pickableBesideTarget = [&](size_t i) {
    auto it = pickable.find(i);
    if (it == pickable.end()) it = pickable.emplace(i, retrievableBeside(cabinet, all[i], fixed, grasps)).first;
    return it->second;
  };
  // The promised reach keeps the arm clear of what never moves.
  ReachabilityParams loose_beside = loose;
  loose_beside.obstacles.assign(fixed.begin() + 1, fixed.end());
  bool solvable = false;
  for (size_t g = 0; g < tracker.size() && !solvable; ++g) {
    const auto& waypoints = tracker.reach(g).waypoints;
    if (!reachFollowable(model(), cabinet, target, waypoints, loose_beside)) continue;
    solvable = true;
    // Near the reach (the arm's volume is wider than the hand's corridor) counts as in it.
    for (size_t i = 1; i < all.size() && solvable; ++i)
      if (reachCorridorHits(cabinet, waypoints, grownBy(all[i], kArmSweepMargin))) solvable = pickableBesideTarget(i);
  }
  if (!solvable) return false;

  // 4. Order (the target is not always first) and names.
  target_index = rng.uniformInt(0, n_others);
  objects.assign(all.begin() + 1, all.end());
  objects.insert(objects.begin() + target_index, target);
  for (size_t i = 0; i < objects.size(); ++i) objects[i].name = objects[i].cls + "_" + std::to_string(i);
  return true;
}

}  // namespace generator
}  // namespace retrieval_core
