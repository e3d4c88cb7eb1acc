#include "retrieval_planner/or_mcts.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace retrieval_planner {

using Region = SearchProblem::Region;

OrMcts::OrMcts(const MctsOptions& options, std::string name) : options_(options), name_(std::move(name)) {}

double OrMcts::reward(double d, int in_target, bool goal_reached) const {
  const double closeness = goal_reached ? 1.0 : 0.5 * (1.0 - static_cast<double>(in_target) / std::max(initial_in_, 1));
  return closeness / (1.0 + d / options_.distance_scale);
}

int OrMcts::addChild(const SearchProblem& problem, int parent, const Move& m) {
  MctsNode c;
  c.state = problem.apply(tree_[parent].state, m);
  c.parent = parent;
  c.move = m;
  c.d = tree_[parent].d + m.distance;
  c.in_target = static_cast<int>(problem.inTarget(c.state).size());
  tree_.push_back(std::move(c));
  const int id = static_cast<int>(tree_.size()) - 1;
  tree_[parent].children.push_back(id);
  return id;
}

std::vector<int> OrMcts::placements(const SearchProblem& problem, const SearchState& s, int obj, Region region,
                                    const std::vector<int>& keep_clear, size_t count, const Budget& budget) {
  if (!options_.random_placements) return problem.closestPlacements(s, obj, count, region, keep_clear, budget);
  // TSAD's random policy: feasible places drawn uniformly from the whole lattice.
  std::vector<int> slots = problem.slotsByDistance(obj, s[obj]);
  std::vector<int> out;
  for (size_t i = 0; i < slots.size() && out.size() < count; ++i) {
    if (budget.stopRequested()) break;
    std::swap(slots[i], slots[rng_.uniformInt(static_cast<int>(i), static_cast<int>(slots.size()) - 1)]);
    if (problem.placementFeasible(s, obj, slots[i], region, keep_clear)) out.push_back(slots[i]);
  }
  return out;
}

void OrMcts::expand(const SearchProblem& problem, int node, bool inside, const Budget& budget) {
  ++expanded_;
  const SearchState s = tree_[node].state;
  std::vector<int> keep_clear;
  const std::vector<int> cands = problem.candidates(s, &keep_clear);
  const int last = tree_[node].parent >= 0 ? tree_[node].move.object : -1;
  if (!inside) {
    // The closest placements_per_object places per candidate, and as many more per widening.
    const bool widening = tree_[node].expanded;
    if (widening) ++tree_[node].widenings;
    tree_[node].expanded = true;
    const size_t count = options_.placements_per_object * static_cast<size_t>(1 + tree_[node].widenings);
    std::vector<std::pair<int, int>> offered;  // (object, slot) of the children so far
    for (int ch : tree_[node].children) offered.emplace_back(tree_[ch].move.object, tree_[ch].move.to.slot);
    for (int c : cands) {
      if (c == last) continue;  // moving it again now could have been one move
      for (int slot : placements(problem, s, c, Region::kOutsideTarget, keep_clear, count, budget)) {
        if (widening && std::find(offered.begin(), offered.end(), std::make_pair(c, slot)) != offered.end()) continue;
        addChild(problem, node, problem.move(s, c, slot));
        if (budget.stopRequested()) return;
      }
    }
    return;
  }
  tree_[node].inside_tried = true;
  for (const Move& m : insideMoves(problem, s, cands, keep_clear, last, budget)) addChild(problem, node, m);
}

std::vector<Move> OrMcts::insideMoves(const SearchProblem& problem, const SearchState& s, const std::vector<int>& cands,
                                      const std::vector<int>& keep_clear, int last, const Budget& budget) const {
  // The inside-V_target rule: places inside V_target that make a blocked object of O pickable.
  std::vector<Move> out;
  std::vector<int> blocked;
  for (int o : problem.inTarget(s)) {
    bool has = false;
    if (!problem.pickBlockers(s, o, &has).empty() && has) blocked.push_back(o);
  }
  if (blocked.empty()) return out;
  for (int c : cands) {
    if (c == last) continue;
    size_t kept = 0;
    for (int slot : problem.slotsByDistance(c, s[c])) {
      if (kept >= options_.placements_per_object || budget.stopRequested()) break;
      if (!problem.placementFeasible(s, c, slot, Region::kAnywhere, keep_clear, false)) continue;
      const Move m = problem.move(s, c, slot);
      if (!problem.footprintInTarget(c, m.to)) continue;  // outside places were the normal expansion
      if (!problem.placementFeasible(s, c, slot, Region::kAnywhere, keep_clear)) continue;
      const SearchState next = problem.apply(s, m);
      bool opens = false;
      for (int o : blocked) opens = opens || (o != c && problem.accessible(next, o));
      if (!opens) continue;
      out.push_back(m);
      ++kept;
    }
  }
  return out;
}

OrMcts::Rollout OrMcts::rollout(const SearchProblem& problem, int node, const Budget& budget) {
  Rollout r;
  SearchState s = tree_[node].state;
  double d = tree_[node].d;
  int in = tree_[node].in_target;
  int last = tree_[node].move.object;
  for (int depth = 0; depth < options_.rollout_depth && in > goal_ && !budget.stopRequested(); ++depth) {
    std::vector<int> keep_clear;
    std::vector<int> cands = problem.candidates(s, &keep_clear);
    std::optional<Move> move;
    for (std::vector<int> left = cands; !left.empty() && !move;) {
      const int pick = rng_.uniformInt(0, static_cast<int>(left.size()) - 1);
      const int c = left[pick];
      left.erase(left.begin() + pick);
      if (c == last) continue;
      const auto slots = placements(problem, s, c, Region::kOutsideTarget, keep_clear, 1, budget);  // the policy's own
      if (!slots.empty()) move = problem.move(s, c, slots.front());
    }
    // Stuck outside V_target: the policy may use the inside rule as the expansion does.
    if (!move && options_.inside_target_rule) {
      const std::vector<Move> inside = insideMoves(problem, s, cands, keep_clear, last, budget);
      if (!inside.empty()) move = inside[rng_.uniformInt(0, static_cast<int>(inside.size()) - 1)];
    }
    if (!move) break;
    s = problem.apply(s, *move);
    d += move->distance;
    last = move->object;
    r.moves.push_back(*move);
    in = static_cast<int>(problem.inTarget(s).size());
  }
  r.goal = in <= goal_;
  r.value = reward(d, in, r.goal);
  return r;
}

void OrMcts::backpropagate(int node, double value) {
  for (int n = node; n >= 0; n = tree_[n].parent) {
    tree_[n].q += value;
    tree_[n].n += 1;
  }
}

int OrMcts::mostPromising() const {
  int best = -1;
  for (size_t i = 0; i < tree_.size(); ++i) {
    const auto& n = tree_[i];
    if (best < 0 || n.in_target < tree_[best].in_target ||
        (n.in_target == tree_[best].in_target && n.q > tree_[best].q))
      best = static_cast<int>(i);
  }
  return best;
}

FailureReason OrMcts::search(const SearchProblem& problem, const SearchState& root, int goal, const Budget& budget,
                             uint64_t seed, std::vector<Move>* moves) {
  const BudgetScope scope(problem, budget);
  rng_ = retrieval_core::Random(seed);
  tree_.clear();
  goal_ = goal;
  MctsNode r;
  r.state = root;
  r.in_target = static_cast<int>(problem.inTarget(root).size());
  initial_in_ = std::max(1, r.in_target);
  tree_.push_back(r);
  auto finish = [&](int node) {
    moves->clear();
    for (int n = node; tree_[n].parent >= 0; n = tree_[n].parent) moves->push_back(tree_[n].move);
    std::reverse(moves->begin(), moves->end());
    return FailureReason::kNone;
  };
  if (tree_[0].in_target <= goal_) return finish(0);
  // Simulate from the root before expanding it: where the greedy policy clears V_target alone, the
  // search ends without paying for the placements of every candidate.
  auto simulate = [&](int node) {
    Rollout r = rollout(problem, node, budget);
    if (!r.goal) {
      backpropagate(node, r.value);
      return -1;
    }
    // The rollout's moves are feasible ones: they join the tree and the search ends at their end.
    int end = node;
    for (const Move& m : r.moves) end = addChild(problem, end, m);
    return end;
  };
  if (const int end = simulate(0); end >= 0) return finish(end);
  while (true) {
    if (budget.cancelled()) return FailureReason::kCancelled;
    if (budget.expired() || tree_.size() >= options_.max_nodes) return FailureReason::kTimeOut;
    if (tree_[0].dead) return FailureReason::kNoFreeSpace;
    // Selection.
    int node = 0;
    while (tree_[node].expanded) {
      int best = -1;
      double best_u = -1.0;
      for (int c : tree_[node].children) {
        const MctsNode& ch = tree_[c];
        if (ch.dead) continue;
        if (ch.n == 0) {
          best = c;
          break;
        }
        const double u = ch.q / ch.n + options_.ucb_c * std::sqrt(std::log(std::max(tree_[node].n, 1)) / ch.n);
        if (u > best_u) {
          best_u = u;
          best = c;
        }
      }
      if (best < 0) break;  // every child is dead
      node = best;
    }
    // Expansion (normal first; the inside rule once the node has nothing else left).
    const size_t before = tree_.size();
    const auto alive = [&] {
      for (int c : tree_[node].children)
        if (!tree_[c].dead) return true;
      return false;
    };
    if (!tree_[node].expanded) expand(problem, node, false, budget);
    if (!alive() && options_.inside_target_rule && !tree_[node].inside_tried) expand(problem, node, true, budget);
    // Still nothing alive: farther places outside V_target (progressive widening), a few times.
    while (!alive() && tree_[node].widenings < options_.max_widenings && !budget.stopRequested())
      expand(problem, node, false, budget);
    // A goal among the new children ends the search: the one with the least relocation.
    int reached = -1;
    for (size_t c = before; c < tree_.size(); ++c)
      if (tree_[c].in_target <= goal_ && (reached < 0 || tree_[c].d < tree_[reached].d)) reached = static_cast<int>(c);
    if (reached >= 0) return finish(reached);
    if (!alive()) {
      if (budget.stopRequested()) continue;  // expansion was cut short: report the stop
      tree_[node].dead = true;
      backpropagate(node, 0.0);
      continue;
    }
    // Simulation from the first unvisited child, then backpropagation.
    int child = -1;
    for (int c : tree_[node].children)
      if (!tree_[c].dead && tree_[c].n == 0) {
        child = c;
        break;
      }
    if (child < 0) child = tree_[node].children.front();
    if (const int end = simulate(child); end >= 0) return finish(end);
  }
}

PlanResult OrMcts::plan(const SearchProblem& problem, const Budget& budget, uint64_t seed) {
  const BudgetScope scope(problem, budget);
  PlanResult result;
  result.planner = name_;
  expanded_ = 0;
  tree_.clear();
  result.reason = precheck(problem, &result.message);
  if (result.reason == FailureReason::kNone) {
    std::vector<Move> moves;
    result.reason = search(problem, problem.initial(), 0, budget, seed, &moves);
    if (result.reason == FailureReason::kNone) finishPlan(problem, moves, budget, options_.with_paths, &result);
    else result.message = std::string("search ended: ") + failureName(result.reason);
  }
  result.nodes_expanded = expanded_;
  result.planning_time = budget.elapsed();
  return result;
}

}  // namespace retrieval_planner
