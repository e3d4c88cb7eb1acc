// OR-MCTS (paper §III-B.2): a tree of scene configurations joined by single pick-and-place moves.
// Selection by UCB (Q/N + c*sqrt(ln N_parent / N), unvisited children first), expansion by the
// closest feasible placements outside V_target of every accessible object the dependency makes a
// candidate, the inside-V_target rule when a node cannot grow (placements inside V_target that make
// a blocked object of O pickable), a rollout (one place per move, by the same placement policy)
// valued by relocation distance and by how few objects remain in V_target (stuck outside V_target
// it may use the inside rule too), backpropagation; stops at the first node, or the end of the
// first rollout, whose V_target is empty (a successful rollout's moves join the tree as a chain of
// nodes). The root is simulated before it is expanded; a node whose children all died offers
// farther places a few times (progressive widening) before it dies itself.
// With inside_target_rule off it is the SS-MCTS baseline; with random placements and a goal of
// "one object fewer" it is one level of TSAD.
#pragma once

#include "retrieval_core/random.h"
#include "retrieval_planner/planner.h"

namespace retrieval_planner {

struct MctsOptions {
  bool inside_target_rule = true;
  bool random_placements = false;   // TSAD: uniformly random feasible places instead of the closest
  size_t placements_per_object = 2;
  // A node whose children all died offers placements_per_object farther places per candidate
  // again, up to this many times, before it is dead itself (the closest few are not always enough).
  int max_widenings = 3;
  double ucb_c = 0.4;               // rewards lie in [0, 1]
  int rollout_depth = 6;
  double distance_scale = 1.0;      // m: reward halves at this much relocation
  size_t max_nodes = 100000;
  bool with_paths = true;           // fill the joint paths of the plan
};

struct MctsNode {
  SearchState state;
  int parent = -1;
  Move move;                 // the move from the parent
  std::vector<int> children;
  double q = 0.0;            // reward sum
  int n = 0;                 // visits
  double d = 0.0;            // cumulative relocation distance
  int in_target = 0;         // objects left in V_target
  bool expanded = false;
  bool inside_tried = false;
  int widenings = 0;         // extra batches of farther places offered
  bool dead = false;         // no child can lead anywhere
};

class OrMcts : public RetrievalPlanner {
 public:
  explicit OrMcts(const MctsOptions& options = {}, std::string name = "or_mcts");
  std::string name() const override { return name_; }
  PlanResult plan(const SearchProblem& problem, const Budget& budget, uint64_t seed) override;

  // Search from `root` until a node has at most `goal` objects in V_target; the moves to it in
  // `moves`. Returns kNone on success.
  FailureReason search(const SearchProblem& problem, const SearchState& root, int goal, const Budget& budget,
                       uint64_t seed, std::vector<Move>* moves);

  // The tree of the last search (kept on failure, for FAS).
  const std::vector<MctsNode>& tree() const { return tree_; }
  // FAS's node: fewest objects left in V_target, ties by the largest reward sum.
  int mostPromising() const;
  size_t nodesExpanded() const { return expanded_; }

 private:
  void expand(const SearchProblem& problem, int node, bool inside, const Budget& budget);
  // Up to `count` feasible places for obj: the closest, or random ones (TSAD).
  std::vector<int> placements(const SearchProblem& problem, const SearchState& s, int obj,
                              SearchProblem::Region region, const std::vector<int>& keep_clear, size_t count,
                              const Budget& budget);
  // The inside-V_target moves from state s (up to placements_per_object per candidate).
  std::vector<Move> insideMoves(const SearchProblem& problem, const SearchState& s, const std::vector<int>& cands,
                                const std::vector<int>& keep_clear, int last, const Budget& budget) const;
  struct Rollout {
    double value = 0.0;
    bool goal = false;        // it reached a goal: `moves` complete the plan from the node
    std::vector<Move> moves;
  };
  Rollout rollout(const SearchProblem& problem, int node, const Budget& budget);
  double reward(double d, int in_target, bool goal_reached) const;
  void backpropagate(int node, double value);
  int addChild(const SearchProblem& problem, int parent, const Move& m);

  MctsOptions options_;
  std::string name_;
  std::vector<MctsNode> tree_;
  retrieval_core::Random rng_{0};
  int goal_ = 0;
  int initial_in_ = 1;
  size_t expanded_ = 0;
};

}  // namespace retrieval_planner
