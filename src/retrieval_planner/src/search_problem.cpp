#include "retrieval_planner/search_problem.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace retrieval_planner {

using retrieval_core::CellState;
using retrieval_core::SceneObject;

SearchProblem::SearchProblem(const retrieval_core::UR5eModel& robot, const retrieval_core::WorldModel& map,
                             const ReachabilityResult& reach, const GraspGenerator& grasps, const SearchOptions& options)
    : map_(map), reach_(reach), options_(options), sweeper_(robot, map.cabinet(), map.grid(), options.sweep_cache) {
  if (options_.lattice_step <= 0.0 || options_.place_margin < 0.0)
    throw std::invalid_argument("SearchProblem: lattice_step must be > 0 and place_margin >= 0");
  target_ = targetIndex(map);
  for (const auto& e : map.objects) models_.push_back(e.model);
  for (const auto& m : models_) {
    std::vector<Eigen::Isometry3d> rel;
    for (const auto& g : grasps.grasps(m)) rel.push_back(m.poseInCabinet().inverse() * g.grasp_in_cabinet);
    sampled_grasps_.push_back(static_cast<int>(rel.size()));
    grasps_.push_back(std::move(rel));
  }
  alternatives_.resize(models_.size());
  next_try_.assign(models_.size(), 0);
  tried_grasps_.resize(models_.size());
  const auto& c = map.cabinet();
  const double step = options_.lattice_step;
  for (double x = 0.5 * step; x < c.depth; x += step)
    for (double y = -0.5 * c.width + 0.5 * step; y < 0.5 * c.width; y += step) lattice_.emplace_back(x, y);

  CollisionWorldOptions wopt;
  wopt.unobserved_is_obstacle = true;
  world_ = std::make_unique<CollisionWorld>(robot, map, wopt);
  planner_ = std::make_unique<MotionPlanner>(*world_);
  // Every motion the search plans keeps clear of the target, the one object that never moves
  // before the retrieval; the others block through their columns (pickBlockers).
  world_->setAllEnabled(false);
  target_path_valid_ = reach_.ok && world_->pathValid(reach_.target.reach, &reach_.target.held);
  if (target_ >= 0) {
    std::vector<SceneObject> shapes = models_;
    shapes[target_] = retrieval_core::grownBy(models_[target_], planner_->options().target_clearance);
    world_->setObjects(shapes);  // all enabled again
    world_->setAllEnabled(false);
    world_->setEnabled(target_, true);
  }

  // Static obstacles for placements: unknown space and occupied cells no object explains (as the
  // collision world).
  const auto& grid = map.grid();
  const std::vector<uint8_t> belongs = map.objectMask(wopt.object_cell_margin);
  std::vector<uint32_t> obstacles;
  for (uint32_t cell = 0; cell < grid.size(); ++cell)
    if (world_->unknownSpace(cell) || (map.state(cell) == CellState::kOccupied && !belongs[cell])) obstacles.push_back(cell);
  static_cols_ = ColumnMap(VoxelSet(std::move(obstacles)), grid);
  if (reach_.ok) target_cols_ = ColumnMap(reach_.target.swept, grid);

  // f_orp's picks serve the original poses of the blocking objects (if they are still valid with
  // unobserved cells as obstacles).
  for (size_t b = 0; b < reach_.blocking.size() && b < reach_.picks.size(); ++b) {
    const auto& pick = reach_.picks[b];
    const int obj = reach_.blocking[b];
    if (!pick) continue;
    MotionEntry e;
    if (world_->pathValid(pick->reach, &pick->held)) {
      e.motion = *pick;
      e.columns = ColumnMap(pick->swept, grid);
      grasps_[obj].push_back(models_[obj].poseInCabinet().inverse() * pick->grasp_in_cabinet);
      e.grasp = static_cast<int>(grasps_[obj].size()) - 1;
      motions_[{obj, ObjectSlot{}}] = std::move(e);
    }
  }
}

std::optional<double> SearchProblem::turnedYaw(int obj, int grasp) const {
  if (grasp < 0 || grasp >= static_cast<int>(grasps_[obj].size())) return std::nullopt;
  const Eigen::Vector3d approach = grasps_[obj][grasp].linear().col(2);  // in the object frame
  if (approach.head<2>().norm() < 0.5) return std::nullopt;             // within 30 degrees of vertical
  // Heading of the approach in the cabinet = object yaw + its heading in the object frame: zero
  // (straight in, along the cabinet's x axis) for this yaw.
  const double yaw = -std::atan2(approach.y(), approach.x());
  const double turn = std::remainder(yaw - models_[obj].pose.yaw, 2.0 * M_PI);
  if (std::abs(turn) < 10.0 * M_PI / 180.0) return std::nullopt;
  return yaw;
}

Pose2D SearchProblem::pose(int obj, const ObjectSlot& s) const {
  if (s.slot < 0) return models_[obj].pose;
  const Eigen::Vector2d& p = lattice_[s.slot / kTurns];
  double yaw = models_[obj].pose.yaw;
  if (s.slot % kTurns == 1)
    if (const auto turned = turnedYaw(obj, s.grasp)) yaw = *turned;
  return Pose2D{p.x(), p.y(), yaw};
}

SceneObject SearchProblem::modelAt(int obj, const ObjectSlot& s) const {
  SceneObject m = models_[obj];
  m.pose = pose(obj, s);
  return m;
}

int SearchProblem::heightCells(int obj, bool grown) const {
  const double h = models_[obj].height() + (grown ? options_.place_margin : 0.0);
  return static_cast<int>(std::floor(h / map_.grid().resolution + 0.5));
}

const std::vector<uint32_t>& SearchProblem::footprint(int obj, const ObjectSlot& s, bool grown) const {
  const bool turned = s.slot >= 0 && s.slot % kTurns == 1;
  const auto key = std::make_tuple(obj, s.slot, turned ? s.grasp : -1, grown);
  auto it = footprints_.find(key);
  if (it != footprints_.end()) return it->second;
  const auto& g = map_.grid();
  const SceneObject m = modelAt(obj, s);
  const double margin = grown ? options_.place_margin : 0.0;
  const double r = m.footprintRadius() + margin;
  std::vector<uint32_t> cols;
  const Eigen::Vector3i lo = g.cellOf(Eigen::Vector3d(m.pose.x - r, m.pose.y - r, 0.0));
  const Eigen::Vector3i hi = g.cellOf(Eigen::Vector3d(m.pose.x + r, m.pose.y + r, 0.0));
  for (int j = std::max(0, lo.y()); j <= std::min(g.ny - 1, hi.y()); ++j)
    for (int i = std::max(0, lo.x()); i <= std::min(g.nx - 1, hi.x()); ++i) {
      const Eigen::Vector3d c = g.centre(i, j, 0);
      if (m.footprintContains(c.x(), c.y(), margin)) cols.push_back(static_cast<uint32_t>(j * g.nx + i));
    }
  return footprints_.emplace(key, std::move(cols)).first->second;
}

bool SearchProblem::footprintInTarget(int obj, const ObjectSlot& s) const {
  return target_cols_.blocks(footprint(obj, s, false), heightCells(obj, false)) && inTheWay(reach_.target, obj, s);
}

std::vector<int> SearchProblem::inTarget(const SearchState& s) const {
  std::vector<int> out;
  for (size_t i = 0; i < models_.size(); ++i)
    if (static_cast<int>(i) != target_ && footprintInTarget(static_cast<int>(i), s[i])) out.push_back(static_cast<int>(i));
  return out;
}

const SearchProblem::MotionEntry& SearchProblem::entry(int obj, const ObjectSlot& s) const {
  const auto key = std::make_pair(obj, s);
  auto it = motions_.find(key);
  if (it != motions_.end()) return it->second;
  MotionEntry e;
  const SceneObject m = modelAt(obj, s);
  const Budget unlimited;
  const Budget& budget = budget_ != nullptr ? *budget_ : unlimited;
  // The original pose may use any grasp (first that works, straightest first) or the one asked
  // for (an alternative pick); a lattice slot uses the grasp the object is carried with.
  std::vector<int> order;
  if (s.slot < 0 && s.grasp < 0) {
    order.resize(grasps_[obj].size());
    std::iota(order.begin(), order.end(), 0);
  } else if (s.grasp >= 0 && s.grasp < static_cast<int>(grasps_[obj].size())) {
    order.push_back(s.grasp);
  }
  for (int g : order) {
    if (budget_ != nullptr && budget_->stopRequested()) {
      static const MotionEntry interrupted;
      return interrupted;
    }
    ++motions_computed_;
    auto motion = planGraspMotion(*planner_, sweeper_, map_, obj, m, m.poseInCabinet() * grasps_[obj][g], false, budget,
                                  s.slot < 0);
    if (!motion && budget.stopRequested()) {  // cut short: not a verdict, do not cache
      static const MotionEntry interrupted;
      return interrupted;
    }
    if (motion) {
      e.columns = ColumnMap(motion->swept, map_.grid());
      e.grasp = g;
      if (s.slot < 0) {  // carried from here on with the seated grasp
        grasps_[obj].push_back(m.poseInCabinet().inverse() * motion->grasp_in_cabinet);
        e.grasp = static_cast<int>(grasps_[obj].size()) - 1;
      }
      e.motion = std::move(motion);
      break;
    }
  }
  return motions_.emplace(key, std::move(e)).first->second;
}

const GraspMotion* SearchProblem::pickMotion(int obj, const ObjectSlot& s) const {
  const MotionEntry& e = entry(obj, s);
  return e.motion ? &*e.motion : nullptr;
}

bool SearchProblem::pickBlocked(const SearchState& state, int obj, const ObjectSlot& pick) const {
  const MotionEntry& e = entry(obj, pick);
  if (!e.motion) return false;
  for (size_t j = 0; j < models_.size(); ++j)
    if (blocksPick(obj, e, static_cast<int>(j), state[j])) return true;
  return false;
}

bool SearchProblem::blocksPick(int obj, const MotionEntry& pick, int other, const ObjectSlot& at) const {
  // The target is in the collision world the motion was planned in.
  return other != obj && other != target_ && pick.columns.blocks(footprint(other, at, false), heightCells(other, false)) &&
         inTheWay(*pick.motion, other, at);
}

bool SearchProblem::inTheWay(const GraspMotion& motion, int other, const ObjectSlot& at) const {
  if (at.slot >= 0) return true;
  const auto key = std::make_pair(&motion, other);
  auto it = meets_.find(key);
  if (it != meets_.end()) return it->second;
  const MotionPlannerOptions& o = planner_->options();
  const bool meets = !world_->pathClearOf(motion.reach, &motion.held, models_[other], o.blocking_clearance, o.blocking_step);
  return meets_.emplace(key, meets).first->second;
}

int SearchProblem::nextAlternative(int obj) const {
  // A few picks whose approaches or closing directions differ by 20 degrees or more, or whose
  // grasp points differ by 1.5 cm or more, from the first pick's and from each other's
  // (near-identical grasps sweep near-identical volumes; grasps from above differ only in how the
  // jaws close; a lower grasp may pass under what a higher one meets): at most 8 alternatives kept
  // and 36 grasps tried.
  constexpr size_t kMaxAlternatives = 8, kMaxTried = 36;
  constexpr double kMinOffset = 0.015;
  const double min_angle_cos = std::cos(20.0 * M_PI / 180.0);
  const MotionEntry& first = entry(obj, ObjectSlot{});
  if (!first.motion) return -1;
  const Eigen::Isometry3d object = models_[obj].poseInCabinet();
  std::vector<Eigen::Isometry3d>& tried = tried_grasps_[obj];
  if (tried.empty()) tried.push_back(object * grasps_[obj][first.grasp]);
  while (alternatives_[obj].size() < kMaxAlternatives && tried.size() < kMaxTried &&
         next_try_[obj] < sampled_grasps_[obj]) {
    const int g = next_try_[obj];
    const Eigen::Isometry3d grasp = object * grasps_[obj][g];
    // z: the approach; y: the closing direction, either way (the jaws are symmetric).
    const bool similar = std::any_of(tried.begin(), tried.end(), [&](const Eigen::Isometry3d& t) {
      return t.linear().col(2).dot(grasp.linear().col(2)) > min_angle_cos &&
             std::abs(t.linear().col(1).dot(grasp.linear().col(1))) > min_angle_cos &&
             (t.translation() - grasp.translation()).norm() < kMinOffset;
    });
    if (similar) {
      ++next_try_[obj];
      continue;
    }
    const MotionEntry& e = entry(obj, ObjectSlot{-1, g});
    if (budget_ != nullptr && budget_->stopRequested()) return -1;  // cut short: g is tried again next time
    ++next_try_[obj];
    tried.push_back(grasp);
    if (e.motion) {
      alternatives_[obj].push_back(g);
      return g;
    }
  }
  return -1;
}

ObjectSlot SearchProblem::pickSlot(const SearchState& state, int obj) const {
  const ObjectSlot& here = state[obj];
  if (here.slot >= 0 || here.grasp >= 0 || !pickBlocked(state, obj, here)) return here;
  for (size_t i = 0; i < alternatives_[obj].size() || nextAlternative(obj) >= 0; ++i) {
    const ObjectSlot alternative{-1, alternatives_[obj][i]};
    if (!pickBlocked(state, obj, alternative)) return alternative;
  }
  return here;
}

int SearchProblem::pickGrasp(const SearchState& state, int obj) const { return entry(obj, pickSlot(state, obj)).grasp; }

bool SearchProblem::objectsOverlap(int a, const ObjectSlot& sa, int b, const ObjectSlot& sb) const {
  return retrieval_core::footprintsOverlap(modelAt(a, sa), modelAt(b, sb), 0.5 * options_.place_margin);
}

std::vector<int> SearchProblem::pickBlockers(const SearchState& s, int obj, bool* has_motion) const {
  const MotionEntry& e = entry(obj, pickSlot(s, obj));
  if (has_motion) *has_motion = e.motion.has_value();
  std::vector<int> out;
  if (!e.motion) return out;
  for (size_t j = 0; j < models_.size(); ++j)
    if (blocksPick(obj, e, static_cast<int>(j), s[j])) out.push_back(static_cast<int>(j));
  return out;
}

bool SearchProblem::accessible(const SearchState& s, int obj) const {
  bool has = false;
  const auto b = pickBlockers(s, obj, &has);
  return has && b.empty();
}

std::vector<int> SearchProblem::candidates(const SearchState& s, std::vector<int>* keep_clear,
                                           std::vector<int>* unreachable) const {
  std::vector<int> out, frontier = inTarget(s);
  std::vector<uint8_t> seen(models_.size(), 0);
  for (int o : frontier) seen[o] = 1;
  for (int depth = 0; depth <= options_.max_dependency_depth && !frontier.empty(); ++depth) {
    std::vector<int> next;
    for (int o : frontier) {
      bool has = false;
      const auto blockers = pickBlockers(s, o, &has);
      if (!has) {
        if (unreachable && depth == 0) unreachable->push_back(o);
        continue;
      }
      if (blockers.empty()) {
        out.push_back(o);
        continue;
      }
      for (int b : blockers)
        if (b != target_ && !seen[b]) {
          seen[b] = 1;
          next.push_back(b);
        }
    }
    frontier = std::move(next);
  }
  if (keep_clear) {
    keep_clear->clear();
    for (size_t i = 0; i < seen.size(); ++i)
      if (seen[i]) keep_clear->push_back(static_cast<int>(i));
  }
  return out;
}

bool SearchProblem::placementFeasible(const SearchState& s, int obj, int slot, Region region,
                                      const std::vector<int>& keep_clear, bool check_motion) const {
  if (slot < 0 || slot >= numSlots() || obj == target_) return false;
  const int g = pickGrasp(s, obj);
  if (g < 0) return false;
  const ObjectSlot to{slot, g};
  if (to == s[obj]) return false;
  if (slot % kTurns == 1 && (!options_.turned_places || !turnedYaw(obj, g))) return false;
  const auto& c = map_.cabinet();
  const double r = models_[obj].footprintRadius() + options_.place_margin;
  const Eigen::Vector2d& p = lattice_[slot / kTurns];
  if (p.x() - r < 0.0 || p.x() + r > c.depth || std::abs(p.y()) + r > 0.5 * c.width) return false;
  if (static_cols_.blocks(footprint(obj, to, true), heightCells(obj, true))) return false;
  if (region == Region::kOutsideTarget && footprintInTarget(obj, to)) return false;
  for (size_t j = 0; j < models_.size(); ++j)
    if (static_cast<int>(j) != obj && objectsOverlap(obj, to, static_cast<int>(j), s[j])) return false;
  const auto& fp = footprint(obj, to, false);
  for (int k : keep_clear) {
    if (k == obj) continue;
    const MotionEntry& ek = entry(k, pickSlot(s, k));
    if (ek.motion && ek.columns.blocks(fp, heightCells(obj, false))) return false;
  }
  if (!check_motion) return true;
  const MotionEntry& e = entry(obj, to);
  if (!e.motion) return false;
  for (size_t j = 0; j < models_.size(); ++j)
    if (static_cast<int>(j) != obj &&
        e.columns.blocks(footprint(static_cast<int>(j), s[j], false), heightCells(static_cast<int>(j), false)) &&
        inTheWay(*e.motion, static_cast<int>(j), s[j]))
      return false;
  return true;
}

const std::vector<int>& SearchProblem::slotsByDistance(int obj, const ObjectSlot& from) const {
  const auto key = std::make_tuple(obj, from.slot, from.grasp);
  auto it = by_distance_.find(key);
  if (it != by_distance_.end()) return it->second;
  const Pose2D p = pose(obj, from);
  std::vector<int> order(numSlots());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> d(order.size());
  for (size_t i = 0; i < d.size(); ++i) {
    const Eigen::Vector2d& q = lattice_[i / kTurns];
    d[i] = std::hypot(q.x() - p.x, q.y() - p.y);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d[a] < d[b]; });
  return by_distance_.emplace(key, std::move(order)).first->second;
}

std::vector<int> SearchProblem::closestPlacements(const SearchState& s, int obj, size_t count, Region region,
                                                  const std::vector<int>& keep_clear, const Budget& budget,
                                                  retrieval_core::Random* rng) const {
  std::vector<int> found;
  const size_t want = rng ? 3 * count : count;
  for (int slot : slotsByDistance(obj, s[obj])) {  // a position's orientations come together, unturned first
    if (found.size() >= want || budget.stopRequested()) break;
    if (!found.empty() && found.back() / kTurns == slot / kTurns) continue;  // that place is taken
    if (placementFeasible(s, obj, slot, region, keep_clear)) found.push_back(slot);
  }
  if (rng && found.size() > count) {
    for (size_t i = found.size() - 1; i > 0; --i) std::swap(found[i], found[rng->uniformInt(0, static_cast<int>(i))]);
    found.resize(count);
  }
  return found;
}

Move SearchProblem::move(const SearchState& s, int obj, int slot) const {
  Move m;
  m.object = obj;
  m.from = pickSlot(s, obj);
  m.to = ObjectSlot{slot, entry(obj, m.from).grasp};
  const Pose2D a = pose(obj, m.from), b = pose(obj, m.to);
  m.distance = std::hypot(b.x - a.x, b.y - a.y);
  return m;
}

SearchState SearchProblem::apply(const SearchState& s, const Move& m) const {
  SearchState out = s;
  out[m.object] = m.to;
  return out;
}

}  // namespace retrieval_planner
