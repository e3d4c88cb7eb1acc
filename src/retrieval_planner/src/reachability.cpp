#include "retrieval_planner/reachability.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "retrieval_planner/reach_diagnosis.h"

namespace retrieval_planner {

using retrieval_core::CellState;
using retrieval_core::WorldModel;

int targetIndex(const WorldModel& map) {
  int found = -1;
  for (size_t i = 0; i < map.objects.size(); ++i)
    if (map.objects[i].model.target) {
      if (found >= 0) return -1;
      found = static_cast<int>(i);
    }
  return found;
}

bool motionMeets(const MotionPlanner& planner, const WorldModel& map, const GraspMotion& motion,
                 const retrieval_core::SceneObject& object) {
  const MotionPlannerOptions& o = planner.options();
  return map.objectCells(object).intersects(motion.swept) &&
         !planner.world().pathClearOf(motion.reach, &motion.held, object, o.blocking_clearance, o.blocking_step);
}

std::vector<int> objectsMet(const MotionPlanner& planner, const WorldModel& map, const GraspMotion& motion) {
  std::vector<int> out;
  for (size_t i = 0; i < map.objects.size(); ++i)
    if (static_cast<int>(i) != motion.object && motionMeets(planner, map, motion, map.objects[i].model))
      out.push_back(static_cast<int>(i));
  return out;
}

namespace {

// `volume` with every cell beside one of its cells in the same layer (8-neighbourhood) added: the
// placement test is per floor column.
VoxelSet grownByOneCell(const VoxelSet& volume, const retrieval_core::CabinetGrid& grid) {
  if (volume.empty()) return volume;
  // Marks over the index range the grown set can reach, then a scan: in index order, no sort.
  const uint32_t row = static_cast<uint32_t>(grid.nx);
  const uint32_t lo = volume.cells().front() >= row + 1 ? volume.cells().front() - row - 1 : 0;
  const uint32_t hi = std::min<uint32_t>(volume.cells().back() + row + 1, static_cast<uint32_t>(grid.size()) - 1);
  std::vector<uint8_t> marks(hi - lo + 1, 0);
  for (uint32_t cell : volume.cells()) {
    const Eigen::Vector3i c = grid.cell(cell);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const Eigen::Vector3i n = c + Eigen::Vector3i(di, dj, 0);
        if (grid.inside(n)) marks[grid.linear(n) - lo] = 1;
      }
  }
  std::vector<uint32_t> out;
  out.reserve(volume.size() * 2);
  for (uint32_t i = 0; i < marks.size(); ++i)
    if (marks[i]) out.push_back(lo + i);
  return VoxelSet(std::move(out));
}

}  // namespace

std::optional<GraspMotion> planGraspPath(const MotionPlanner& planner, int object_index,
                                         const retrieval_core::SceneObject& object, const Eigen::Isometry3d& nominal,
                                         bool ompl_fallback, const Budget& budget, bool seat, int* rrt_runs_left) {
  const JointVector home = planner.world().robot().homeConfiguration();
  const auto seated = seat ? planner.seatGrasp(nominal, object) : std::optional<Eigen::Isometry3d>(nominal);
  if (!seated) return std::nullopt;
  const Eigen::Isometry3d grasp = *seated;
  GraspMotion m;
  m.object = object_index;
  m.grasp_in_cabinet = grasp;
  m.held.model = object;
  m.held.object_in_grasp = grasp.inverse() * object.poseInCabinet();
  // The reach is checked carrying the object: the retreat is the same path backwards.
  auto path = planner.reach(grasp, object, &m.held, home, &budget, true);
  if (path) {
    m.reach = std::move(*path);
    return m;
  }
  if (!ompl_fallback || budget.stopRequested()) return std::nullopt;
  // RRTConnect from outside the opening to the bent reach's pre-grasp (clear of the object, which
  // the robot must not cut into on the way), then the Cartesian approach along the grasp axis.
  const auto shapes = planner.reachWaypoints(grasp, object, &m.held);
  if (shapes.empty() || shapes.back().size() < 3) return std::nullopt;
  const std::vector<Eigen::Isometry3d>& bent = shapes.back();
  const auto approach = planner.follow({bent[bent.size() - 2], bent.back()}, &m.held, home, &budget, &object);
  if (!approach) return std::nullopt;
  for (const JointVector& entry : planner.graspIK(bent.front(), home)) {
    if (budget.stopRequested()) return std::nullopt;
    if (!planner.world().valid(entry, &m.held)) continue;
    if (rrt_runs_left != nullptr && (*rrt_runs_left)-- <= 0) return std::nullopt;
    auto found = planner.plan(entry, approach->front(), &m.held, budget, &object);
    if (!found) continue;
    m.reach = std::move(*found);
    m.reach.insert(m.reach.end(), approach->begin() + 1, approach->end());
    m.straight = false;
    return m;
  }
  return std::nullopt;
}

bool sweepGraspMotion(const MotionPlanner& planner, const SweptVolumeBuilder& sweeper, const WorldModel& map,
                      const Budget& budget, GraspMotion* m) {
  // Robot along the reach and robot + object along the retreat: the same path, so one sweep carrying.
  bool complete = true;
  m->swept = sweeper.sweep(m->reach, &m->held, &budget, &complete);
  if (!complete) return false;
  // The sweep marks cells whose centres lie within half a cell of the moving shapes, and an object
  // meets a volume through its cells' centres, so an object the path grazes by a few millimetres
  // can slip between the two (the simulator takes 1 mm). The volume is one cell wider sideways, so
  // that objects placed outside it (a per-column test) keep a cell away from the exact path; an
  // object standing where the robot still comes within object_clearance joins it with its cells.
  m->swept = grownByOneCell(m->swept, map.grid());
  for (size_t i = 0; i < map.objects.size(); ++i) {
    if (static_cast<int>(i) == m->object) continue;
    const retrieval_core::SceneObject& other = map.objects[i].model;
    const VoxelSet cells = map.objectCells(other);
    if (!cells.intersects(m->swept) &&
        !planner.world().pathClearOf(m->reach, nullptr, other, planner.options().object_clearance,
                                     planner.options().check_step))
      m->swept = m->swept.unionWith(cells);
  }
  std::vector<uint32_t> unknown;
  for (uint32_t cell : m->swept.cells())
    if (planner.world().unknownSpace(cell)) unknown.push_back(cell);
  m->unobserved = VoxelSet(std::move(unknown));
  return true;
}

std::optional<GraspMotion> planGraspMotion(const MotionPlanner& planner, const SweptVolumeBuilder& sweeper,
                                           const WorldModel& map, int object_index,
                                           const retrieval_core::SceneObject& object,
                                           const Eigen::Isometry3d& nominal, bool ompl_fallback, const Budget& budget,
                                           bool seat) {
  auto m = planGraspPath(planner, object_index, object, nominal, ompl_fallback, budget, seat);
  if (!m || !sweepGraspMotion(planner, sweeper, map, budget, &*m)) return std::nullopt;
  return m;
}

std::optional<GraspMotion> bestGraspMotion(const MotionPlanner& planner, const SweptVolumeBuilder& sweeper,
                                           const GraspGenerator& grasps, const WorldModel& map, int object_index,
                                           const GraspChoice& choice, const Budget& budget) {
  const auto& object = map.objects[object_index].model;
  const auto candidates = grasps.grasps(object);
  // Cartesian reaches first, in the grasp set's order: cheap, deterministic, and what the scene
  // generator promises. Of the first `choice.kept` that work the smallest swept volume wins (the
  // authors keep 5); RRTConnect (up to max_time each) only when no reach works, for the first
  // grasps whose end configuration is free, `choice.rrt_runs` RRTConnect runs in all (the cheap
  // checks before a run, the approach and the entry outside the opening, rule out most grasps).
  std::vector<GraspMotion> kept;
  for (const auto& g : candidates) {
    if (budget.stopRequested() || static_cast<int>(kept.size()) >= choice.kept) break;
    auto m = planGraspPath(planner, object_index, object, g.grasp_in_cabinet, false, budget, true);
    if (m) kept.push_back(std::move(*m));
  }
  if (kept.empty() && choice.ompl_fallback) {
    int runs_left = choice.rrt_runs;
    for (const auto& g : candidates) {
      if (budget.stopRequested() || runs_left <= 0) break;
      const auto seated = planner.seatGrasp(g.grasp_in_cabinet, object);
      if (!seated) continue;
      HeldObject held{object, seated->inverse() * object.poseInCabinet()};
      bool free_end = false;
      for (const JointVector& q : planner.graspIK(*seated, planner.world().robot().homeConfiguration()))
        free_end = free_end || (planner.world().valid(q, &held) &&
                                planner.world().robotClearOf(q, object, planner.options().object_clearance));
      if (!free_end) continue;
      auto m = planGraspPath(planner, object_index, object, *seated, true, budget, false, &runs_left);
      if (m) {
        kept.push_back(std::move(*m));
        break;
      }
    }
  }
  if (kept.empty()) return std::nullopt;
  // Ranked by the swept volume on a grid of twice the cell size (an eighth of the cells, a fraction
  // of the sweep's cost); only the smallest is swept at the map's resolution.
  size_t best = 0;
  if (kept.size() > 1) {
    const SweptVolumeBuilder coarse(planner.world().robot(), map.cabinet(),
                                    retrieval_core::CabinetGrid::forCabinet(map.cabinet(), 2.0 * map.grid().resolution),
                                    sweeper.cache());
    size_t best_size = SIZE_MAX;
    for (size_t k = 0; k < kept.size() && !budget.stopRequested(); ++k) {
      const size_t size = coarse.sweep(kept[k].reach, &kept[k].held, &budget).size();
      if (size < best_size) best = k, best_size = size;
    }
  }
  if (!sweepGraspMotion(planner, sweeper, map, budget, &kept[best])) return std::nullopt;
  return std::move(kept[best]);
}

ReachabilityResult planReachability(const retrieval_core::UR5eModel& robot, const WorldModel& map,
                                    const GraspGenerator& grasps, const ReachabilityOptions& options,
                                    const Budget& budget) {
  ReachabilityResult r;
  const int target = targetIndex(map);
  if (target < 0) {
    r.failure = ReachFailure::kNoTarget;
    r.message = "the world model flags no target object, or more than one";
    return r;
  }
  CollisionWorldOptions wopt;
  wopt.unobserved_is_obstacle = options.unobserved_blocks_paths;
  CollisionWorld world(robot, map, wopt);
  MotionPlanner planner(world, options.motion);
  SweptVolumeBuilder sweeper(robot, map.cabinet(), map.grid(), options.sweep_cache);
  auto name = [&](int i) { return map.objects[i].model.name; };
  auto stopped = [&](const std::string& what) {
    r.failure = ReachFailure::kStopped;
    r.message = "stopped before " + what;
    return r;
  };

  std::map<int, std::optional<GraspMotion>> picks;
  // The target's path, and the picks of the objects in its swept volume. A blocker that has no
  // pick motion can never leave: it becomes a fixed obstacle, the target's path is planned again
  // around it (another grasp, another way in) and so are the picks, until every blocker can be
  // picked.
  std::vector<retrieval_core::SceneObject> models;
  for (const auto& e : map.objects) models.push_back(e.model);
  // What never moves (the unpickable objects for every path, the ungraspable ones for the picks)
  // is grown by the clearance that decides whether a path meets an object (motionMeets), plus 4 mm
  // for what the robot moves between two of the planner's validity checks, so that a path planned
  // around it is clear of it.
  const double margin = options.motion.blocking_clearance + 0.004;
  // Objects the jaws fit around in no direction never move either: the blockers' picks keep clear
  // of them too (the target's path meets them only as blockers without a pick).
  std::vector<int> ungraspable;
  for (size_t i = 0; i < models.size(); ++i)
    if (static_cast<int>(i) != target && grasps.grasps(models[i]).empty()) ungraspable.push_back(static_cast<int>(i));
  // The blockers' picks keep clear of the target grown by target_clearance, as the search's motions
  // (search_problem.h): it stands still until they are done.
  auto fixWorld = [&](const std::vector<int>& also_fixed, bool with_target) {
    std::vector<retrieval_core::SceneObject> shapes = models;
    std::vector<int> fixed = r.unpickable;
    fixed.insert(fixed.end(), also_fixed.begin(), also_fixed.end());
    for (int u : fixed) shapes[u] = retrieval_core::grownBy(models[u], margin);
    if (with_target) shapes[target] = retrieval_core::grownBy(models[target], options.motion.target_clearance);
    world.setObjects(shapes);
    world.setAllEnabled(false);
    for (int u : fixed) world.setEnabled(u, true);
    if (with_target) world.setEnabled(target, true);
  };
  for (;;) {
    fixWorld({}, false);
    if (!options.ignore_movable_for_target) world.setAllEnabled(true);
    for (int u : r.unpickable) world.setEnabled(u, true);
    world.setEnabled(target, false);
    auto t = bestGraspMotion(planner, sweeper, grasps, map, target, options.choice, budget);
    if (!t) {
      if (budget.stopRequested()) return stopped("a target path was found");
      if (r.unpickable.empty()) {
        const ReachDiagnosis d = diagnoseNoMotion(planner, grasps, map.objects[target].model, name(target));
        r.failure = d.failure;
        r.message = d.message;
      } else {
        r.failure = ReachFailure::kBlockedByUnpickable;
        r.message = "every path to " + name(target) + " meets an object that cannot be picked:";
        for (size_t k = 0; k < r.unpickable.size(); ++k) r.message += " " + r.unpickable_why[k] + ";";
        r.message.pop_back();
      }
      return r;
    }
    r.target = std::move(*t);
    r.blocking = objectsMet(planner, map, r.target);
    // A blocker's pick keeps clear of the target and ignores the other movable objects (their
    // blocking is the search's dependency). When its volume still meets what never moves (the
    // unpickable, the ungraspable), it is planned again around those, grown.
    r.picks.clear();
    std::vector<int> unpickable;
    const std::vector<int>& pick_fixed = ungraspable;
    for (int b : r.blocking) {
      auto known = picks.find(b);  // a pick does not depend on the target's path: plan it once
      if (known == picks.end()) {
        fixWorld({}, true);  // first the target alone
        for (int u : r.unpickable) world.setEnabled(u, false);
        auto pick = bestGraspMotion(planner, sweeper, grasps, map, b, options.choice, budget);
        auto meetsFixed = [&](const GraspMotion& m) {
          const std::vector<int> in = objectsMet(planner, map, m);
          for (int i : in)
            if (std::find(pick_fixed.begin(), pick_fixed.end(), i) != pick_fixed.end() ||
                std::find(r.unpickable.begin(), r.unpickable.end(), i) != r.unpickable.end())
              return true;
          return false;
        };
        if (pick && meetsFixed(*pick) && !budget.stopRequested()) {
          fixWorld(pick_fixed, true);
          pick = bestGraspMotion(planner, sweeper, grasps, map, b, options.choice, budget);
        }
        if (budget.stopRequested()) return stopped("every blocker's pick was planned");
        known = picks.emplace(b, std::move(pick)).first;
      }
      r.picks.push_back(known->second);
      if (!known->second) unpickable.push_back(b);
    }
    if (unpickable.empty()) break;
    for (int u : unpickable) {
      if (std::find(r.unpickable.begin(), r.unpickable.end(), u) != r.unpickable.end()) {
        // Planned around, it still meets the path's volume: no path keeps clear of it.
        r.failure = ReachFailure::kBlockedByUnpickable;
        r.message = "every path to " + name(target) + " passes too close to an object that cannot be picked: " +
                    r.unpickable_why[std::find(r.unpickable.begin(), r.unpickable.end(), u) - r.unpickable.begin()];
        return r;
      }
      fixWorld(pick_fixed, true);  // as its pick was planned (u itself not yet fixed)
      r.unpickable_why.push_back(diagnoseNoMotion(planner, grasps, map.objects[u].model, name(u)).message);
      r.unpickable.push_back(u);
    }
    picks.clear();  // the picks planned so far may pass through what is now fixed
  }
  world.setObjects(models);
  r.ok = true;
  return r;
}

}  // namespace retrieval_planner
