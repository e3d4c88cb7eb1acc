// The reach survey behind retrieval_reach_survey: is one object, standing ALONE in a cabinet at a
// given mount, retrievable? "Retrievable" means what the pipeline needs of its target: f_orp
// (planReachability on the fully known map, WorldModel::fromScene) finds the target's
// reach-and-retrieve path, and the simulator (real Bullet, ur5e_bullet_sim::SimWorld) replays it:
// the reach collision-free, the grasp at its last configuration accepted (the jaw rule), and the
// retreat (the reach backwards, carrying the object) collision-free.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "retrieval_core/scene.h"
#include "retrieval_core/scene_generator.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_planner/grasp_generator.h"
#include "retrieval_planner/reachability.h"
#include "ur5e_bullet_sim/ur5e_arm.h"

namespace reach_survey {

enum class Outcome : uint8_t {
  kNotPlaced = 0,    // the object does not stand inside the floor there (its bounding circle leaves it)
  kRetrievable,      // f_orp path found, reach, grasp and retreat replayed in the simulator
  kNoPath,           // f_orp finds no path
  kReachCollides,    // the simulator finds a collision along the reach
  kGraspRefused,     // the simulator's jaw rule refuses the grasp
  kRetreatCollides,  // the simulator finds a collision along the retreat, carrying the object
};
constexpr int kNumOutcomes = 6;
const char* outcomeName(Outcome outcome);

struct CheckResult {
  Outcome outcome = Outcome::kNotPlaced;
  bool rrt = false;  // the path came from RRTConnect (not a Cartesian reach)
  std::string why;   // the simulator's message when it refused
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();  // f_orp's grasp (cabinet frame), when found
  double cpu_seconds = 0.0;  // of this thread for the check
};

// Thread-safe: every check builds its own map, collision world and simulator.
class AloneRetrievalCheck {
 public:
  // `choice`: how f_orp chooses among the grasps (the pipeline's: GraspChoice's defaults).
  AloneRetrievalCheck(const retrieval_core::GraspSetParams& grasps, double map_resolution, double budget_seconds,
                      const retrieval_planner::GraspChoice& choice);

  CheckResult check(const retrieval_core::Cabinet& cabinet, const retrieval_core::ObjectClass& cls,
                    const retrieval_core::Pose2D& pose) const;

 private:
  CheckResult checkUntimed(const retrieval_core::Cabinet& cabinet, const retrieval_core::ObjectClass& cls,
                           const retrieval_core::Pose2D& pose) const;

  retrieval_core::UR5eModel robot_;
  std::shared_ptr<const ur5e_bullet_sim::UR5eArm> arm_;
  retrieval_planner::PrimitiveGraspGenerator grasps_;
  retrieval_planner::ReachabilityOptions options_;  // the pipeline's defaults
  double map_resolution_, budget_seconds_;
};

// The cabinet at a mount: opening `x` in front of the base, inner floor `z` above it, centred, yaw 0.
retrieval_core::Cabinet mounted(retrieval_core::Cabinet cabinet, double x, double z);

// The floor positions surveyed: centres of a `grid` square tiling of the floor, front row first,
// each row from -y to +y.
struct FloorGrid {
  int nx = 0, ny = 0;
  double grid = 0.0, width = 0.0;
  double x(int ix) const { return (ix + 0.5) * grid; }
  double y(int iy) const { return -0.5 * width + (iy + 0.5) * grid; }
};
FloorGrid floorGrid(const retrieval_core::Cabinet& cabinet, double grid);

// The goal region of the issue: the front 70 % of the depth x the middle 80 % of the width.
bool inGoalRegion(const retrieval_core::Cabinet& cabinet, double x, double y);

constexpr int kYawBins = 8;  // 45 deg each, bin k = [45 k, 45 (k + 1)) deg
// The yaw drawn for a floor position in a bin: uniform inside the bin, from a stream seeded by
// (seed, class, bin, position), so that it does not depend on the order or threads of the survey.
double yawInBin(uint64_t seed, int class_index, int bin, int ix, int iy);

}  // namespace reach_survey
