#include "retrieval_core/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "retrieval_core/random.h"
#include "retrieval_core/scene_file.h"

namespace retrieval_core {

namespace {

constexpr int kMaxAttempts = 500;
constexpr int kPoseTries = 200;
constexpr double kObjectClearance = 0.0125;  // per object: 2.5 cm between neighbours, room for a finger
constexpr double kWallMargin = 0.005;
constexpr double kSweepStep = 0.02;          // shorter than every swept shape along the approach

double roundTo(double v, double unit) { return std::round(v / unit) * unit; }

const UR5eModel& model() {
  static const UR5eModel m;
  return m;
}

// The object as boxes that lie inside it (a cylinder as two inscribed squares, 45 deg apart), so
// that meeting one of them means meeting the object.
std::vector<OrientedBox> innerBoxes(const Cabinet& cabinet, const SceneObject& o) {
  const Eigen::Isometry3d centre =
      cabinet.pose() * o.poseInCabinet() * Eigen::Translation3d(0.0, 0.0, 0.5 * o.height());
  if (o.shape == ShapeType::kBox) return {OrientedBox{o.name, centre, o.size}};
  const double side = std::sqrt(2.0) * o.radius();
  const Eigen::Vector3d size(side, side, o.height());
  return {OrientedBox{o.name, centre, size},
          OrientedBox{o.name, centre * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()), size}};
}

// The collision shapes fixed to tool0 (gripper, camera, wrist 3 capsule) and a sphere holding
// them all (centre in tool0), for a cheap first test at each sweep step.
struct ToolShapes {
  std::vector<size_t> index;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

ToolShapes toolShapes() {
  ToolShapes t;
  const auto& shapes = model().collisionShapes();
  for (size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].frame == kNumJoints) t.index.push_back(i), t.centre += shapes[i].local.translation();
  t.centre /= static_cast<double>(t.index.size());
  for (size_t i : t.index) {
    const LinkShape& s = shapes[i];
    const double extent = s.type == LinkShape::Type::kBox ? 0.5 * s.box_size.norm() : 0.5 * s.length + s.radius;
    t.radius = std::max(t.radius, (s.local.translation() - t.centre).norm() + extent);
  }
  return t;
}

bool corridorHitsObject(const Cabinet& cabinet, const ReachableGrasp& g, const SceneObject& o) {
  static const ToolShapes tool = toolShapes();
  const auto& shapes = model().collisionShapes();
  const std::vector<OrientedBox> boxes = innerBoxes(cabinet, o);
  const Eigen::Vector3d object_centre = boxes.front().pose.translation();
  const double reach = tool.radius + 0.5 * Eigen::Vector3d(2 * o.footprintRadius(), 0.0, o.height()).norm();
  const Eigen::Isometry3d grasp = cabinet.pose() * g.grasp.grasp_in_cabinet;
  const Eigen::Isometry3d pre = cabinet.pose() * g.pregrasp_in_cabinet;
  const double length = (grasp.translation() - pre.translation()).norm();
  const Eigen::Isometry3d grasp_to_tool0 = model().tool0ToGrasp().inverse();
  // The tool's bounding sphere moves on a straight segment: skip objects far from all of it.
  const Eigen::Vector3d a = grasp * grasp_to_tool0 * tool.centre, d = pre.translation() - grasp.translation();
  const double t = std::clamp((object_centre - a).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
  if ((a + t * d - object_centre).norm() > reach) return false;
  const int steps = static_cast<int>(std::ceil(length / kSweepStep));
  for (int k = 0; k <= steps; ++k) {
    Eigen::Isometry3d tcp = grasp;
    tcp.translation() -= std::min(length, k * kSweepStep) * grasp.linear().col(2);
    const Eigen::Isometry3d tool0 = tcp * grasp_to_tool0;
    if ((tool0 * tool.centre - object_centre).norm() > reach) continue;
    for (size_t i : tool.index) {
      const LinkShape& s = shapes[i];
      const Eigen::Isometry3d pose = tool0 * s.local;
      for (const OrientedBox& box : boxes) {
        if (s.type == LinkShape::Type::kBox) {
          if (!boxesClear(OrientedBox{s.link, pose, s.box_size}, box)) return true;
        } else {
          const Eigen::Vector3d half = pose.linear().col(2) * (0.5 * s.length);
          if (!capsuleClearsBox(pose.translation() - half, pose.translation() + half, s.radius, box)) return true;
        }
      }
    }
  }
  return false;
}

// Every grasp of the blocking check as frames only (grasp and pre-grasp); IK is run lazily, for
// the few whose corridor is free.
std::vector<ReachableGrasp> corridorCandidates(const SceneObject& target, const ReachabilityParams& p) {
  std::vector<ReachableGrasp> out;
  for (const GraspCandidate& c : sampleSideGrasps(target, p.grasps)) {
    for (double roll : p.rolls) {
      ReachableGrasp g;
      g.grasp = c;
      g.roll = roll;
      g.grasp.grasp_in_cabinet = c.grasp_in_cabinet * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ());
      g.pregrasp_in_cabinet = g.grasp.grasp_in_cabinet;
      g.pregrasp_in_cabinet.translation() -=
          pregraspDistance(g.grasp.grasp_in_cabinet, p.pregrasp_margin) * g.grasp.grasp_in_cabinet.linear().col(2);
      out.push_back(g);
    }
  }
  return out;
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
  o.pose = {roundTo(x, 0.001), roundTo(y, 0.001), roundTo(yaw, 0.001)};
  return o;
}

const ObjectClass& randomClass(Random& rng) {
  const auto& classes = generatorObjectClasses();
  return classes[rng.uniformInt(0, static_cast<int>(classes.size()) - 1)];
}

// A yaw that turns a face the jaws fit across towards the opening, within the default grasp cone
// (for a box, approaching along its x axis grips across y and vice versa); cylinders: any yaw.
double randomYaw(Random& rng, const ObjectClass& cls) {
  if (cls.shape != ShapeType::kBox) return rng.uniform(-M_PI, M_PI);
  const SideGraspParams grasp;
  std::vector<double> bases;  // object yaws putting a graspable approach axis along +x
  for (int k = 0; k < 4; ++k) {
    const double across = k % 2 == 0 ? cls.size.y() : cls.size.x();
    if (across + 2.0 * grasp.clearance <= grasp.max_opening) bases.push_back(-k * M_PI / 2);
  }
  if (bases.empty()) return rng.uniform(-M_PI, M_PI);  // no class is like this (ClassesFitTheGripper)
  const double base = bases[rng.uniformInt(0, static_cast<int>(bases.size()) - 1)];
  return std::remainder(base + rng.uniform(-grasp.max_yaw, grasp.max_yaw), 2.0 * M_PI);
}

SceneObject randomPose(Random& rng, const Cabinet& c, const ObjectClass& cls) {
  const double r = 0.5 * std::hypot(cls.size.x(), cls.size.y()) + kWallMargin;
  return makeObject(cls, rng.uniform(r, c.depth - r), rng.uniform(-0.5 * c.width + r, 0.5 * c.width - r),
                    randomYaw(rng, cls));
}

// Some side grasp reaches the object standing alone in the cabinet: every object can be picked
// once whatever is in front of it has gone, so the retrieval is solvable.
bool pickableAlone(const Cabinet& cabinet, const SceneObject& o) {
  Scene alone;
  alone.cabinet = cabinet;
  alone.objects = {o};
  return sideGraspReachable(alone, 0);
}

// One attempt; false when this attempt's random choices cannot satisfy the constraints.
bool attempt(Random& rng, const Cabinet& cabinet, std::vector<SceneObject>& objects, int& target_index) {
  objects.clear();
  const ReachabilityParams dense = blockingCheckParams();
  // 1. The target, where a side grasp reaches it.
  SceneObject target;
  bool placed = false;
  for (int i = 0; i < kPoseTries && !placed; ++i) {
    target = randomPose(rng, cabinet, randomClass(rng));
    placed = pickableAlone(cabinet, target);
  }
  if (!placed) return false;
  target.target = true;
  const std::vector<ReachableGrasp> grasps = corridorCandidates(target, dense);
  std::vector<SceneObject> others;
  std::vector<bool> blocked(grasps.size(), false);
  std::vector<int> reachable(grasps.size(), -1);  // -1 not yet known
  const int n_others = rng.uniformInt(5, 8);
  auto add = [&](const SceneObject& o) {
    others.push_back(o);
    for (size_t g = 0; g < grasps.size(); ++g)
      if (!blocked[g] && reachable[g] != 0) blocked[g] = corridorHitsObject(cabinet, grasps[g], o);
  };
  // The first grasp that is reachable and not yet blocked, or grasps.size().
  auto firstFree = [&]() {
    for (size_t g = 0; g < grasps.size(); ++g) {
      if (blocked[g] || reachable[g] == 0) continue;
      if (reachable[g] < 0)
        reachable[g] = graspReachable(model(), cabinet, target, grasps[g].grasp.grasp_in_cabinet, dense);
      if (reachable[g]) return g;
    }
    return grasps.size();
  };

  // 2. Blockers: while some grasp's corridor is free, put an object into it, between the opening
  //    and the target.
  for (;;) {
    const size_t free = firstFree();
    if (free == grasps.size()) break;
    if (static_cast<int>(others.size()) >= n_others) return false;
    const ReachableGrasp& g = grasps[free];
    const Eigen::Vector3d approach = g.grasp.grasp_in_cabinet.linear().col(2);
    const Eigen::Vector2d dir = Eigen::Vector2d(approach.x(), approach.y()).normalized();
    const Eigen::Vector2d tcp = g.grasp.grasp_in_cabinet.translation().head<2>();
    bool ok = false;
    for (int i = 0; i < kPoseTries && !ok; ++i) {
      const ObjectClass& cls = randomClass(rng);
      const double r = 0.5 * std::hypot(cls.size.x(), cls.size.y());
      const double s_min = target.footprintRadius() + r + 2 * kObjectClearance;
      const double s_max = tcp.x() / std::max(dir.x(), 1e-6) - r;  // stay behind the opening
      if (s_max <= s_min) continue;
      const double s = rng.uniform(s_min, s_max), lateral = rng.uniform(-0.02, 0.02);
      const Eigen::Vector2d p = tcp - s * dir + lateral * Eigen::Vector2d(-dir.y(), dir.x());
      SceneObject o = makeObject(cls, p.x(), p.y(), randomYaw(rng, cls));
      std::vector<SceneObject> all = others;
      all.push_back(target);
      if (!fits(all, cabinet, o) || !corridorHitsObject(cabinet, g, o) || !pickableAlone(cabinet, o)) continue;
      add(o);
      ok = true;
    }
    if (!ok) return false;
  }
  // 3. The rest anywhere.
  while (static_cast<int>(others.size()) < n_others) {
    bool ok = false;
    for (int i = 0; i < kPoseTries && !ok; ++i) {
      SceneObject o = randomPose(rng, cabinet, randomClass(rng));
      std::vector<SceneObject> all = others;
      all.push_back(target);
      if (!fits(all, cabinet, o) || !pickableAlone(cabinet, o)) continue;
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

}  // namespace

const std::vector<ObjectClass>& generatorObjectClasses() {
  // YCB-like sizes (m); each narrow side + 2 x 5 mm jaw clearance fits the 0.085 m stroke. No
  // cracker box (0.16 m) or banana (0.18 m): the only sides the jaws fit across leave them that
  // deep along the approach (half of it beyond 8 cm) that the palm, 5 cm behind the TCP, meets them
  // unless the grasp sits back further than the planner and the simulator accept (2.5 cm / 3 cm
  // off the object's axis).
  static const std::vector<ObjectClass> classes = {
      {"soup_can", ShapeType::kCylinder, {0.068, 0.068, 0.10}},
      {"chips_can", ShapeType::kCylinder, {0.074, 0.074, 0.25}},
      {"apple", ShapeType::kCylinder, {0.074, 0.074, 0.075}},
      {"orange", ShapeType::kCylinder, {0.07, 0.07, 0.07}},
      {"mustard_bottle", ShapeType::kBox, {0.095, 0.06, 0.19}},
      {"sugar_box", ShapeType::kBox, {0.09, 0.045, 0.175}},
      {"bleach_cleanser", ShapeType::kBox, {0.10, 0.065, 0.25}},
      {"potted_meat_can", ShapeType::kBox, {0.10, 0.05, 0.08}},
      {"pudding_box", ShapeType::kBox, {0.11, 0.035, 0.09}},
      {"gelatin_box", ShapeType::kBox, {0.085, 0.03, 0.07}},
  };
  return classes;
}

ReachabilityParams blockingCheckParams() {
  ReachabilityParams p;
  p.grasps.yaw_steps = 33;
  p.grasps.tilt_steps = 7;
  p.grasps.height_fractions = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  // Thousands of grasps: a cheaper and looser reachability (no seating, nothing carried, coarser
  // insertion steps) counts more of them reachable, and so asks for more of them to be blocked.
  p.seat = false;
  p.carry = false;
  p.insertion_step = 0.04;
  p.max_joint_step = 0.5;
  return p;
}

std::vector<int> insertionCorridorHits(const Scene& scene, int target_index, const ReachableGrasp& grasp) {
  std::vector<int> hits;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (static_cast<int>(i) == target_index) continue;
    if (corridorHitsObject(scene.cabinet, grasp, scene.objects[i])) hits.push_back(static_cast<int>(i));
  }
  return hits;
}

bool targetDirectlyRetrievable(const Scene& scene, ReachableGrasp* free_grasp) {
  const int t = scene.targetIndex();
  if (t < 0) return false;
  const ReachabilityParams params = blockingCheckParams();
  for (ReachableGrasp& g : corridorCandidates(scene.objects[t], params)) {
    bool hit = false;
    for (size_t i = 0; i < scene.objects.size() && !hit; ++i)
      hit = static_cast<int>(i) != t && corridorHitsObject(scene.cabinet, g, scene.objects[i]);
    if (hit) continue;
    if (graspReachable(model(), scene.cabinet, scene.objects[t], g.grasp.grasp_in_cabinet, params, &g)) {
      if (free_grasp) *free_grasp = g;
      return true;
    }
  }
  return false;
}

Scene generateScene(uint64_t seed, SceneSize size, GeneratorStats* stats) {
  Random rng(seed);
  Scene scene;
  const bool large = size == SceneSize::kLarge;
  scene.name = std::string(large ? "large_" : "small_") + std::to_string(seed);
  Cabinet c;
  c.height = large ? 0.55 : 0.40;
  c.depth = roundTo(large ? rng.uniform(0.7, 0.9) : rng.uniform(0.5, 0.7), 0.001);
  c.width = roundTo(large ? rng.uniform(1.0, 1.2) : rng.uniform(0.8, 1.0), 0.001);
  c.wall_thickness = 0.03;
  scene.cabinet = defaultCabinetPlacement(c);
  for (int n = 1; n <= kMaxAttempts; ++n) {
    Random attempt_rng = rng.fork();
    int target_index = -1;
    if (!attempt(attempt_rng, scene.cabinet, scene.objects, target_index)) continue;
    // Check the finished scene as a whole, independently of how it was built.
    try {
      validateScene(scene);
    } catch (const SceneError&) {
      continue;
    }
    // Every blocking-check grasp was found blocked while the objects went in, on their final poses.
    if (!sideGraspReachable(scene, target_index)) continue;
    if (stats) stats->attempts = n;
    return scene;
  }
  throw std::runtime_error("generateScene: no valid scene for seed " + std::to_string(seed) + " after " +
                           std::to_string(kMaxAttempts) + " attempts");
}

}  // namespace retrieval_core
