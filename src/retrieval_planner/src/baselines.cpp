#include "retrieval_planner/baselines.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace retrieval_planner {

using Region = SearchProblem::Region;

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"or_mcts", "ss_mcts", "tsad", "wtl", "oracle"};
  return names;
}

std::unique_ptr<RetrievalPlanner> makePlanner(const std::string& name, bool with_paths, size_t max_tree_nodes) {
  MctsOptions mcts;
  mcts.with_paths = with_paths;
  mcts.max_nodes = max_tree_nodes;
  if (name == "or_mcts") return makeOrMcts(mcts);
  if (name == "ss_mcts") return makeSsMcts(mcts);
  if (name == "tsad") return std::make_unique<Tsad>(mcts);
  if (name == "wtl") {
    Wtl::Options o;
    o.with_paths = with_paths;
    return std::make_unique<Wtl>(o);
  }
  if (name == "oracle") {
    Oracle::Options o;
    o.with_paths = with_paths;
    return std::make_unique<Oracle>(o);
  }
  return nullptr;
}

std::unique_ptr<RetrievalPlanner> makeOrMcts(MctsOptions options) {
  options.inside_target_rule = true;
  return std::make_unique<OrMcts>(options, "or_mcts");
}

std::unique_ptr<RetrievalPlanner> makeSsMcts(MctsOptions options) {
  options.inside_target_rule = false;
  options.placements_per_object = std::max<size_t>(options.placements_per_object, 2);
  return std::make_unique<OrMcts>(options, "ss_mcts");
}

namespace {

PlanResult startResult(const std::string& name, const SearchProblem& problem) {
  PlanResult r;
  r.planner = name;
  r.reason = precheck(problem, &r.message);
  return r;
}

FailureReason stopReason(const Budget& budget) {
  return budget.cancelled() ? FailureReason::kCancelled : FailureReason::kTimeOut;
}

}  // namespace

// ---------------------------------------------------------------- TSAD
Tsad::Tsad(MctsOptions options) : options_(options) {
  options_.random_placements = true;
  options_.inside_target_rule = false;
}

PlanResult Tsad::plan(const SearchProblem& problem, const Budget& budget, uint64_t seed) {
  const BudgetScope scope(problem, budget);
  PlanResult result = startResult(name(), problem);
  if (result.reason == FailureReason::kNone) {
    OrMcts level(options_, "tsad_level");
    SearchState s = problem.initial();
    std::vector<Move> all;
    int in = static_cast<int>(problem.inTarget(s).size());
    uint64_t level_seed = seed;
    while (in > 0) {
      std::vector<Move> moves;
      const FailureReason r = level.search(problem, s, in - 1, budget, level_seed++, &moves);
      result.nodes_expanded += level.nodesExpanded();
      if (r != FailureReason::kNone) {
        result.reason = r;
        result.message = std::string("level ") + std::to_string(all.size()) + " ended: " + failureName(r);
        break;
      }
      for (const Move& m : moves) {
        s = problem.apply(s, m);
        all.push_back(m);
      }
      in = static_cast<int>(problem.inTarget(s).size());
    }
    if (in == 0) finishPlan(problem, all, budget, options_.with_paths, &result);
  }
  result.planning_time = budget.elapsed();
  return result;
}

// ---------------------------------------------------------------- WTL
PlanResult Wtl::plan(const SearchProblem& problem, const Budget& budget, uint64_t seed) {
  const BudgetScope scope(problem, budget);
  PlanResult result = startResult(name(), problem);
  retrieval_core::Random rng(seed);
  const auto& grid = problem.map().grid();
  const size_t ncols = static_cast<size_t>(grid.nx) * grid.ny;
  SearchState s = problem.initial();
  std::vector<Move> moves;
  std::set<SearchState> seen{s};
  int tallest = 0;
  for (size_t i = 0; i < problem.numObjects(); ++i) tallest = std::max(tallest, problem.heightCells(static_cast<int>(i), true));
  while (result.reason == FailureReason::kNone && !problem.terminal(s)) {
    if (budget.stopRequested()) {
      result.reason = stopReason(budget);
      break;
    }
    if (static_cast<int>(moves.size()) >= options_.max_steps) {
      result.reason = FailureReason::kNoFreeSpace;
      result.message = "step limit: the greedy moves do not clear V_target";
      break;
    }
    std::vector<int> keep_clear;
    const std::vector<int> cands = problem.candidates(s, &keep_clear);
    // Valid floor: observed free of static obstacles, outside V_target, off the picks still
    // needed, not under an object.
    std::vector<uint8_t> valid(ncols, 1);
    for (uint32_t c = 0; c < ncols; ++c)
      if (problem.staticColumns().lowest(c) < tallest || problem.targetColumns().lowest(c) < tallest) valid[c] = 0;
    for (size_t j = 0; j < problem.numObjects(); ++j)
      for (uint32_t c : problem.footprint(static_cast<int>(j), s[j], true)) valid[c] = 0;
    for (int k : keep_clear)
      if (const GraspMotion* m = problem.pickMotion(k, problem.pickSlot(s, k))) {
        const ColumnMap cols(m->swept, grid);
        for (uint32_t c = 0; c < ncols; ++c)
          if (cols.lowest(c) < tallest) valid[c] = 0;
      }
    bool have = false;
    Move best;
    double best_cost = 0.0, best_dist = 0.0;
    for (int c : cands) {
      for (int slot : problem.closestPlacements(s, c, options_.places_per_object, Region::kOutsideTarget, keep_clear, budget)) {
        ++result.nodes_expanded;
        const Move m = problem.move(s, c, slot);
        if (seen.count(problem.apply(s, m))) continue;
        double consumed = 0.0;
        for (uint32_t col : problem.footprint(c, m.to, true)) consumed += valid[col];
        if (!have || consumed < best_cost || (consumed == best_cost && m.distance < best_dist)) {
          have = true;
          best = m;
          best_cost = consumed;
          best_dist = m.distance;
        }
      }
    }
    if (!have) {
      // No valid region left: a random movable object to a random feasible place anywhere.
      std::vector<Move> fallback;
      for (int c : cands)
        for (int slot : problem.closestPlacements(s, c, options_.places_per_object, Region::kAnywhere, keep_clear, budget)) {
          const Move m = problem.move(s, c, slot);
          if (!seen.count(problem.apply(s, m))) fallback.push_back(m);
        }
      if (fallback.empty()) {
        result.reason = budget.stopRequested() ? stopReason(budget) : FailureReason::kNoFreeSpace;
        result.message = "no feasible place for any movable object";
        break;
      }
      best = fallback[rng.uniformInt(0, static_cast<int>(fallback.size()) - 1)];
    }
    s = problem.apply(s, best);
    seen.insert(s);
    moves.push_back(best);
  }
  if (result.reason == FailureReason::kNone) finishPlan(problem, moves, budget, options_.with_paths, &result);
  result.planning_time = budget.elapsed();
  return result;
}

// ---------------------------------------------------------------- Oracle
std::vector<Move> Oracle::actions(const SearchProblem& problem, const SearchState& s, size_t places_per_object,
                                  const Budget& budget) {
  std::vector<Move> out;
  std::vector<int> keep_clear;
  const std::vector<int> cands = problem.candidates(s, &keep_clear);
  for (int c : cands) {
    std::vector<int> slots = problem.closestPlacements(s, c, places_per_object, Region::kOutsideTarget, keep_clear, budget);
    for (int slot : problem.closestPlacements(s, c, places_per_object, Region::kOutsideTarget, {}, budget))
      if (std::find(slots.begin(), slots.end(), slot) == slots.end()) slots.push_back(slot);
    // And the closest ones inside V_target (a temporary stop can open another object's pick).
    size_t inside = 0;
    for (int slot : problem.slotsByDistance(c, s[c])) {
      if (inside >= places_per_object || budget.stopRequested()) break;
      if (!problem.placementFeasible(s, c, slot, Region::kAnywhere, keep_clear, false)) continue;
      if (!problem.footprintInTarget(c, problem.move(s, c, slot).to)) continue;
      if (!problem.placementFeasible(s, c, slot, Region::kAnywhere, keep_clear)) continue;
      slots.push_back(slot);
      ++inside;
    }
    for (int slot : slots) out.push_back(problem.move(s, c, slot));
  }
  return out;
}

namespace {

struct OracleSearch {
  OracleSearch(const SearchProblem& p, const Oracle::Options& o, const Budget& b) : problem(p), opt(o), budget(b) {}
  const SearchProblem& problem;
  const Oracle::Options& opt;
  const Budget& budget;
  size_t nodes = 0;
  bool capped = false;
  double best_d = 1e18;
  std::vector<Move> best, path;
  std::map<std::pair<SearchState, int>, std::pair<int, double>> table;  // (state, last object) -> (depth left, distance) explored

  void dfs(const SearchState& s, int left, double d) {
    if (capped || budget.stopRequested()) return;
    const int in = static_cast<int>(problem.inTarget(s).size());
    if (in == 0) {
      if (d < best_d) {
        best_d = d;
        best = path;
      }
      return;
    }
    if (in > left || d >= best_d) return;  // every object in V_target needs a move of its own
    const auto key = std::make_pair(s, path.empty() ? -1 : path.back().object);
    auto it = table.find(key);
    if (it != table.end() && it->second.first >= left && it->second.second <= d) return;
    table[key] = {left, d};
    if (++nodes > opt.node_cap) {
      capped = true;
      return;
    }
    for (const Move& m : Oracle::actions(problem, s, opt.places_per_object, budget)) {
      if (!path.empty() && path.back().object == m.object) continue;  // two moves in a row = one move
      path.push_back(m);
      dfs(problem.apply(s, m), left - 1, d + m.distance);
      path.pop_back();
    }
  }
};

}  // namespace

PlanResult Oracle::plan(const SearchProblem& problem, const Budget& budget, uint64_t /*seed*/) {
  const BudgetScope scope(problem, budget);
  PlanResult result = startResult(name(), problem);
  if (result.reason == FailureReason::kNone) {
    OracleSearch search(problem, options_, budget);
    const int lower = static_cast<int>(problem.inTarget(problem.initial()).size());
    int proven = lower;  // no plan has fewer moves than this
    for (int depth = lower; depth <= lower + options_.extra_depth; ++depth) {
      search.table.clear();
      search.dfs(problem.initial(), depth, 0.0);
      if (!search.best.empty() || lower == 0) break;
      if (search.capped || budget.stopRequested()) break;
      proven = depth + 1;
    }
    result.nodes_expanded = search.nodes;
    if (!search.best.empty() || lower == 0) {
      finishPlan(problem, search.best, budget, options_.with_paths, &result);
      result.lower_bound_only = search.capped;
    } else {
      result.objects_moved = static_cast<size_t>(proven);
      result.lower_bound_only = true;
      result.reason = search.capped ? FailureReason::kTimeOut
                      : budget.stopRequested() ? stopReason(budget)
                                               : FailureReason::kNoFreeSpace;
      result.message = "no plan from its action set within the depth limit; objects_moved is a lower bound";
    }
  }
  result.planning_time = budget.elapsed();
  return result;
}

}  // namespace retrieval_planner
