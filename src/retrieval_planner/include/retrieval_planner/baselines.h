// The paper's baselines (§IV-B) and our oracle, behind the RetrievalPlanner interface.
#pragma once

#include "retrieval_planner/or_mcts.h"

namespace retrieval_planner {

// "or_mcts", "ss_mcts", "tsad", "wtl", "oracle" (nullptr for anything else); budgets come with plan().
// `max_tree_nodes` caps the search tree of the MCTS planners (or_mcts, ss_mcts, tsad): a search that
// reaches it ends as a time-out would.
std::unique_ptr<RetrievalPlanner> makePlanner(const std::string& name, bool with_paths = true,
                                              size_t max_tree_nodes = MctsOptions().max_nodes);
const std::vector<std::string>& plannerNames();

// SS-MCTS: OR-MCTS without placements inside V_target.
std::unique_ptr<RetrievalPlanner> makeSsMcts(MctsOptions options = {});
std::unique_ptr<RetrievalPlanner> makeOrMcts(MctsOptions options = {});

// TSAD: a sequence of MCTS runs with random relocation proposals, each ending as soon as one
// object has left V_target; done when V_target is clear.
class Tsad : public RetrievalPlanner {
 public:
  explicit Tsad(MctsOptions options = {});
  std::string name() const override { return "tsad"; }
  PlanResult plan(const SearchProblem& problem, const Budget& budget, uint64_t seed) override;

 private:
  MctsOptions options_;
};

// WTL: valid regions are observed free floor outside V_target and outside the picks still needed;
// each step greedily takes the move (candidate object, feasible valid place) that consumes the
// least valid area (the fewest new invalid cells), ties by distance; with no valid place left it
// puts a random movable object at a random feasible place inside an invalid region.
class Wtl : public RetrievalPlanner {
 public:
  struct Options {
    size_t places_per_object = 12;  // closest feasible places scored per object
    int max_steps = 20;
    bool with_paths = true;
  };
  Wtl() = default;
  explicit Wtl(const Options& options) : options_(options) {}
  std::string name() const override { return "wtl"; }
  PlanResult plan(const SearchProblem& problem, const Budget& budget, uint64_t seed) override;

 private:
  Options options_;
};

// Oracle (our lower bound, not in the paper): on the true scene, the fewest moves and then the
// least relocation distance over the discretised actions actions() gives, by iterative deepening
// with branch and bound and a transposition table. When the node cap is hit, objects_moved is the
// best proven lower bound (lower_bound_only = true).
class Oracle : public RetrievalPlanner {
 public:
  struct Options {
    // Closest feasible places per object, outside and inside V_target each: as many as OR-MCTS
    // offers with every widening, so that its action set stays a superset of OR-MCTS's.
    size_t places_per_object = MctsOptions().placements_per_object * (1 + MctsOptions().max_widenings);
    int extra_depth = 2;            // search up to |O| + extra_depth moves
    size_t node_cap = 200000;
    bool with_paths = true;
  };
  Oracle() = default;
  explicit Oracle(const Options& options) : options_(options) {}
  std::string name() const override { return "oracle"; }
  PlanResult plan(const SearchProblem& problem, const Budget& budget, uint64_t seed) override;

  // The action set, a superset of OR-MCTS's: every candidate object (dependency included) to its
  // closest feasible places outside V_target that keep the needed picks clear, its closest ones
  // outside V_target regardless of picks, and its closest ones inside V_target.
  static std::vector<Move> actions(const SearchProblem& problem, const SearchState& s, size_t places_per_object,
                                   const Budget& budget);

 private:
  Options options_;
};

}  // namespace retrieval_planner
