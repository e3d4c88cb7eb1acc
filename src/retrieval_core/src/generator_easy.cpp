// The easy style (scene_generator.h): the project's first generator.
#include <algorithm>
#include <cmath>

#include "generator_common.h"
#include "retrieval_core/gripper.h"

namespace retrieval_core {
namespace generator {

namespace {

// A yaw that turns a face the jaws fit across towards the opening, within the style's grasp cone
// (for a box, approaching along its x axis grips across y and vice versa); cylinders: any yaw.
double easyYaw(Random& rng, const ObjectClass& cls) {
  if (cls.shape != ShapeType::kBox) return rng.uniform(-M_PI, M_PI);
  const double cone = styleGraspParams(SceneStyle::kEasy).grasps.max_yaw;
  std::vector<double> bases;  // object yaws putting a graspable approach axis along +x
  for (int k = 0; k < 4; ++k) {
    const double across = k % 2 == 0 ? cls.size.y() : cls.size.x();
    if (across <= Gripper2F85::maxWidth()) bases.push_back(-k * M_PI / 2);
  }
  if (bases.empty()) return rng.uniform(-M_PI, M_PI);  // no easy class is like this (ClassesFitTheGripper)
  const double base = bases[rng.uniformInt(0, static_cast<int>(bases.size()) - 1)];
  return std::remainder(base + rng.uniform(-cone, cone), 2.0 * M_PI);
}

SceneObject easyPose(Random& rng, const Cabinet& c, const ObjectClass& cls) {
  const double r = 0.5 * std::hypot(cls.size.x(), cls.size.y()) + kWallMargin;
  // Yaw, y, x: one draw a statement (see "Draw order" in generator_common.h).
  const double yaw = easyYaw(rng, cls);
  const double y = rng.uniform(-0.5 * c.width + r, 0.5 * c.width - r);
  const double x = rng.uniform(r, c.depth - r);
  return makeObject(cls, x, y, yaw);
}

}  // namespace

bool attemptEasy(Random& rng, const Cabinet& cabinet, std::vector<SceneObject>& objects, int& target_index) {
  objects.clear();
  const ReachabilityParams grasps = styleGraspParams(SceneStyle::kEasy);
  auto pickable = [&](const SceneObject& o) { return retrievableAlone(cabinet, o, grasps); };
  // 1. The target, where a grasp of the style reaches it.
  SceneObject target;
  bool placed = false;
  for (int i = 0; i < kPoseTries && !placed; ++i) {
    target = easyPose(rng, cabinet, randomClass(rng, SceneStyle::kEasy));
    placed = pickable(target);
  }
  if (!placed) return false;
  target.target = true;
  BlockingTracker tracker(cabinet, target, SceneStyle::kEasy);
  std::vector<SceneObject> others;
  const int n_others = rng.uniformInt(5, 8);
  auto add = [&](const SceneObject& o) {
    others.push_back(o);
    tracker.add(o);
  };
  // 2. Blockers: while some reach is free, put an object into it, between the opening and the target.
  for (;;) {
    const size_t free = tracker.firstFree();
    if (free == tracker.size()) break;
    if (static_cast<int>(others.size()) >= n_others) return false;
    const ReachableGrasp& g = tracker.reach(free);
    const Eigen::Vector3d approach = g.grasp.grasp_in_cabinet.linear().col(2);
    const Eigen::Vector2d dir = Eigen::Vector2d(approach.x(), approach.y()).normalized();
    const Eigen::Vector2d tcp = g.grasp.grasp_in_cabinet.translation().head<2>();
    bool ok = false;
    for (int i = 0; i < kPoseTries && !ok; ++i) {
      const ObjectClass& cls = randomClass(rng, SceneStyle::kEasy);
      const double r = 0.5 * std::hypot(cls.size.x(), cls.size.y());
      const double s_min = target.footprintRadius() + r + 2 * kObjectClearance;
      const double s_max = tcp.x() / std::max(dir.x(), 1e-6) - r;  // stay behind the opening
      if (s_max <= s_min) continue;
      const double s = rng.uniform(s_min, s_max), lateral = rng.uniform(-0.02, 0.02);
      const Eigen::Vector2d p = tcp - s * dir + lateral * Eigen::Vector2d(-dir.y(), dir.x());
      SceneObject o = makeObject(cls, p.x(), p.y(), easyYaw(rng, cls));
      std::vector<SceneObject> all = others;
      all.push_back(target);
      if (!fits(all, cabinet, o) || !reachCorridorHits(cabinet, g.waypoints, o) || !pickable(o)) continue;
      add(o);
      ok = true;
    }
    if (!ok) return false;
  }
  // 3. The rest anywhere.
  while (static_cast<int>(others.size()) < n_others) {
    bool ok = false;
    for (int i = 0; i < kPoseTries && !ok; ++i) {
      SceneObject o = easyPose(rng, cabinet, randomClass(rng, SceneStyle::kEasy));
      std::vector<SceneObject> all = others;
      all.push_back(target);
      if (!fits(all, cabinet, o) || !pickable(o)) continue;
      add(o);
      ok = true;
    }
    if (!ok) return false;
  }
  // 4. Order (the target is not always first) and names.
  target_index = rng.uniformInt(0, n_others);
  objects = others;
  objects.insert(objects.begin() + target_index, target);
  for (size_t i = 0; i < objects.size(); ++i) objects[i].name = objects[i].cls + "_" + std::to_string(i);
  return true;
}

}  // namespace generator
}  // namespace retrieval_core
