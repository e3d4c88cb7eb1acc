// The one interface every retrieval planner (OR-MCTS, SS-MCTS, TSAD, WTL, the oracle) implements,
// and the result they all return.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "retrieval_planner/search_problem.h"

namespace retrieval_planner {

enum class FailureReason { kNone, kTimeOut, kNoFreeSpace, kUnreachable, kCancelled, kInvalidInput };
const char* failureName(FailureReason reason);

struct PlanStep {
  int object = -1;   // index into WorldModel::objects
  int label = 0;     // its perception label
  Pose2D pick, place;
  Eigen::Isometry3d pick_grasp = Eigen::Isometry3d::Identity();   // grasp frames, cabinet frame
  Eigen::Isometry3d place_grasp = Eigen::Isometry3d::Identity();
  JointPath pick_path;     // from the previous configuration to the grasp
  JointPath place_path;    // carrying the object: out, across, into its place (release at the end)
  JointPath retreat_path;  // empty-handed back out of the cabinet
  double distance = 0.0;   // Euclidean pick-to-place distance
};

struct PlanResult {
  std::string planner;
  bool success = false;
  FailureReason reason = FailureReason::kNone;
  std::string message;
  std::vector<Move> moves;          // the abstract plan
  std::vector<PlanStep> steps;      // with joint paths (filled on success)
  int target_label = 0;             // the target's perception label (what the last grasp takes)
  JointPath target_reach;           // to the target grasp
  JointPath target_retrieve;        // carrying the target out
  size_t objects_moved = 0;
  double distance = 0.0;            // sum of pick-to-place distances
  double planning_time = 0.0;       // seconds
  size_t nodes_expanded = 0;
  // The oracle only: true when the node cap was hit and objects_moved is a proven lower bound, not
  // the optimum.
  bool lower_bound_only = false;
};

class RetrievalPlanner {
 public:
  virtual ~RetrievalPlanner() = default;
  virtual std::string name() const = 0;
  virtual PlanResult plan(const SearchProblem& problem, const Budget& budget, uint64_t seed) = 0;
};

// Checks common to all planners: a target path exists, its swept volume is observed, every
// object in it has a pick motion. Returns kNone when the search may start.
FailureReason precheck(const SearchProblem& problem, std::string* message);

// Fills moves' totals and, when `with_paths`, the joint paths of every step (transits between
// pre-grasp poses by a checked joint segment, RRTConnect otherwise), checked against the objects
// where they stand at that step. Sets success, or the failure when a transit cannot be planned.
void finishPlan(const SearchProblem& problem, const std::vector<Move>& moves, const Budget& budget, bool with_paths,
                PlanResult* result);

}  // namespace retrieval_planner
