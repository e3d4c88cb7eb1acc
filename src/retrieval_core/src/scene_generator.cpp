#include "retrieval_core/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "generator_common.h"
#include "retrieval_core/scene_file.h"

namespace retrieval_core {

namespace generator {

const UR5eModel& model() {
  static const UR5eModel m;
  return m;
}

bool insideFloor(const Cabinet& c, const SceneObject& o) {
  const double r = o.footprintRadius() + kWallMargin;
  return o.pose.x - r >= 0.0 && o.pose.x + r <= c.depth && std::abs(o.pose.y) + r <= 0.5 * c.width;
}

bool fits(const std::vector<SceneObject>& placed, const Cabinet& c, const SceneObject& o) {
  if (!insideFloor(c, o)) return false;
  for (const SceneObject& p : placed)
    if (footprintsOverlap(p, o, kObjectClearance)) return false;
  return true;
}

SceneObject makeObject(const ObjectClass& cls, double x, double y, double yaw) {
  SceneObject o;
  o.cls = cls.name;
  o.name = cls.name;  // final names are given once the order is fixed
  o.shape = cls.shape;
  o.size = cls.size;
  o.pose = {roundTo(x, 0.001), roundTo(y, 0.001), roundTo(std::remainder(yaw, 2.0 * M_PI), 0.001)};
  return o;
}

const ObjectClass& randomClass(Random& rng, SceneStyle style) {
  const auto& classes = generatorObjectClasses(style);
  return classes[rng.uniformInt(0, static_cast<int>(classes.size()) - 1)];
}

bool retrievableAlone(const Cabinet& cabinet, const SceneObject& o, const ReachabilityParams& params) {
  Scene alone;
  alone.cabinet = cabinet;
  alone.objects = {o};
  return reachableAlone(alone, 0, params);
}

bool retrievableBeside(const Cabinet& cabinet, const SceneObject& o, const std::vector<SceneObject>& obstacles,
                       const ReachabilityParams& params) {
  ReachabilityParams beside = params;
  beside.obstacles = obstacles;
  return !reachableGrasps(model(), cabinet, o, beside, true).empty();
}

BlockingTracker::BlockingTracker(const Cabinet& cabinet, const SceneObject& target, SceneStyle style)
    : cabinet_(cabinet), target_(target), params_(blockingCheckParams(style)) {
  reaches_ = reachCandidates(cabinet, target, params_);
  blocked_.assign(reaches_.size(), false);
  followable_.assign(reaches_.size(), -1);
}

void BlockingTracker::add(const SceneObject& o) {
  for (size_t g = 0; g < reaches_.size(); ++g)
    if (!blocked_[g] && followable_[g] != 0) blocked_[g] = reachCorridorHits(cabinet_, reaches_[g].waypoints, o);
}

size_t BlockingTracker::firstFree() {
  for (size_t g = 0; g < reaches_.size(); ++g) {
    if (blocked_[g] || followable_[g] == 0) continue;
    if (followable_[g] < 0) followable_[g] = reachFollowable(model(), cabinet_, target_, reaches_[g].waypoints, params_);
    if (followable_[g]) return g;
  }
  return reaches_.size();
}

}  // namespace generator

const char* sceneStyleName(SceneStyle style) {
  switch (style) {
    case SceneStyle::kEasy: return "easy";
    case SceneStyle::kAuthors: return "authors";
    case SceneStyle::kPaper: break;
  }
  return "paper";
}

bool parseSceneStyle(const std::string& name, SceneStyle* style) {
  if (name == "paper") *style = SceneStyle::kPaper;
  else if (name == "easy") *style = SceneStyle::kEasy;
  else if (name == "authors") *style = SceneStyle::kAuthors;
  else return false;
  return true;
}

const std::vector<ObjectClass>& generatorObjectClasses(SceneStyle style) {
  // YCB-like sizes (m). The first ten fit the jaws (Gripper2F85::maxWidth) across some side.
  static const std::vector<ObjectClass> easy = {
      {"soup_can", ShapeType::kCylinder, {0.068, 0.068, 0.10}},
      {"chips_can", ShapeType::kCylinder, {0.076, 0.076, 0.25}},
      {"apple", ShapeType::kCylinder, {0.074, 0.074, 0.075}},
      {"orange", ShapeType::kCylinder, {0.07, 0.07, 0.07}},
      {"mustard_bottle", ShapeType::kBox, {0.095, 0.06, 0.19}},
      {"sugar_box", ShapeType::kBox, {0.09, 0.045, 0.175}},
      {"bleach_cleanser", ShapeType::kBox, {0.10, 0.065, 0.25}},
      {"potted_meat_can", ShapeType::kBox, {0.10, 0.05, 0.08}},
      {"pudding_box", ShapeType::kBox, {0.11, 0.035, 0.09}},
      {"gelatin_box", ShapeType::kBox, {0.085, 0.03, 0.07}},
  };
  // The paper's: also the long cracker box and banana (gripped across their narrow side near an
  // end), and wide ones no parallel gripper of this stroke holds (obstacles that cannot be moved).
  static const std::vector<ObjectClass> paper = [] {
    std::vector<ObjectClass> all = easy;
    all.push_back({"cracker_box", ShapeType::kBox, {0.16, 0.06, 0.21}});
    all.push_back({"banana", ShapeType::kBox, {0.19, 0.04, 0.04}});
    all.push_back({"master_chef_can", ShapeType::kCylinder, {0.102, 0.102, 0.14}});
    all.push_back({"tuna_fish_can", ShapeType::kCylinder, {0.086, 0.086, 0.033}});
    all.push_back({"mug", ShapeType::kCylinder, {0.09, 0.09, 0.08}});
    all.push_back({"bowl", ShapeType::kCylinder, {0.16, 0.16, 0.055}});
    return all;
  }();
  return style == SceneStyle::kEasy ? easy : paper;
}

ReachabilityParams styleGraspParams(SceneStyle style) {
  ReachabilityParams p;
  if (style == SceneStyle::kEasy) {  // a subset of the planner's set
    p.grasps.max_yaw = 45.0 * M_PI / 180.0;
    p.grasps.pitches = {0.0, 20.0 * M_PI / 180.0};
    p.grasps.top = false;
    p.grasps.height_fractions = {0.5};
  }
  return p;
}

ReachabilityParams blockingCheckParams(SceneStyle style) {
  ReachabilityParams p = styleGraspParams(style);
  if (style == SceneStyle::kEasy) {
    p.grasps.yaw_step = 2.5 * M_PI / 180.0;
    p.grasps.pitches.clear();
    for (int k = 0; k <= 8; ++k) p.grasps.pitches.push_back(k * 2.5 * M_PI / 180.0);
    p.grasps.height_fractions = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  }
  // A cheaper and looser reachability (no seating, nothing carried, coarser steps) counts more
  // grasps reachable, and so asks for more of them to be blocked.
  p.seat = false;
  p.carry = false;
  p.follow.step = 0.04;
  p.follow.max_joint_jump = 0.5;
  return p;
}

std::vector<int> reachCorridorHits(const Scene& scene, int target_index, const ReachableGrasp& grasp) {
  std::vector<int> hits;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (static_cast<int>(i) == target_index) continue;
    if (reachCorridorHits(scene.cabinet, grasp.waypoints, scene.objects[i])) hits.push_back(static_cast<int>(i));
  }
  return hits;
}

bool targetDirectlyRetrievable(const Scene& scene, SceneStyle style, ReachableGrasp* free_grasp) {
  const int t = scene.targetIndex();
  if (t < 0) return false;
  generator::BlockingTracker tracker(scene.cabinet, scene.objects[t], style);
  for (size_t i = 0; i < scene.objects.size(); ++i)
    if (static_cast<int>(i) != t) tracker.add(scene.objects[i]);
  const size_t free = tracker.firstFree();
  if (free == tracker.size()) return false;
  if (free_grasp) *free_grasp = tracker.reach(free);
  return true;
}

Scene generateScene(uint64_t seed, SceneSize size, SceneStyle style, GeneratorStats* stats) {
  return generateScene(seed, size, style, 0, stats);
}

Scene generateScene(uint64_t seed, SceneSize size, SceneStyle style, int objects, GeneratorStats* stats) {
  if (objects != 0 && (style == SceneStyle::kEasy || objects < kMinSceneObjects || objects > kMaxSceneObjects))
    throw std::invalid_argument("generateScene: a count of objects is for the paper and authors styles, from " +
                                std::to_string(kMinSceneObjects) + " to " + std::to_string(kMaxSceneObjects) +
                                " (got " + std::to_string(objects) + ")");
  constexpr int kMaxAttempts = 500;
  Random rng(seed);
  Scene scene;
  const bool large = size == SceneSize::kLarge;
  scene.name = std::string(style == SceneStyle::kPaper ? "" : std::string(sceneStyleName(style)) + "_") +
               (large ? "large_" : "small_") +
               std::to_string(seed) + (objects != 0 ? "_n" + std::to_string(objects) : "");
  Cabinet c;
  c.height = large ? 0.55 : 0.40;
  c.depth = generator::roundTo(large ? rng.uniform(0.7, 0.9) : rng.uniform(0.5, 0.7), 0.001);
  c.width = generator::roundTo(large ? rng.uniform(1.0, 1.2) : rng.uniform(0.8, 1.0), 0.001);
  c.wall_thickness = 0.03;
  scene.cabinet = defaultCabinetPlacement(c);
  for (int n = 1; n <= kMaxAttempts; ++n) {
    Random attempt_rng = rng.fork();
    int target_index = -1;
    const bool ok = style == SceneStyle::kEasy
                        ? generator::attemptEasy(attempt_rng, scene.cabinet, scene.objects, target_index)
                        : generator::attemptPaper(attempt_rng, scene.cabinet, objects != 0 ? objects - 1 : -1,
                                                  style == SceneStyle::kAuthors, scene.objects, target_index);
    if (!ok) continue;
    // Check the finished scene as a whole, independently of how it was built.
    try {
      validateScene(scene);
    } catch (const SceneError&) {
      continue;
    }
    if (stats) stats->attempts = n;
    return scene;
  }
  throw std::runtime_error("generateScene: no valid " + std::string(sceneStyleName(style)) + " scene for seed " +
                           std::to_string(seed) + " after " + std::to_string(kMaxAttempts) + " attempts");
}

}  // namespace retrieval_core
