// Candidate camera poses in front of and inside the cabinet opening, aimed at foci, kept only when
// the UR5e reaches them (analytic IK within the joint limits) collision-free. ROS-free.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "retrieval_core/random.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_core/world_model.h"
#include "viewpoint_selection/arm_collision.h"
#include "viewpoint_selection/viewpoint.h"

namespace viewpoint_selection {

struct SamplerParams {
  // Feasible candidates wanted. 300 rather than 100: the best of more candidates sees more of a
  // swept volume, and SAS takes fewer views (benchmark: 5.36 -> 5.08 views per MAS run).
  int candidates = 300;
  int max_attempts = 3000;  // raw poses tried at most per call
  // Camera position box, cabinet frame: x from in front of the opening to inside; y within the
  // side walls less a margin; z from z_min to the cabinet height plus z_above (above the top only in
  // front of the opening, where the walls are not).
  double x_min = -0.35, x_max = 0.50;
  double side_margin = 0.05;
  double z_min = 0.04, z_above = 0.15;
  double min_focus_distance = 0.12;  // the camera stays at least this far from its focus
  double focus_sigma = 0.03;         // Gaussian perturbation of the focus, per axis (m)
  double roll_sigma = 0.3;           // Gaussian roll about the optical axis around "image up = world up" (rad)
  double collision_margin = 0.01;    // extra clearance of every link shape (m)
  int threads = 2;

  // Empty when the values make sense, else what is wrong.
  std::string validate() const;
};

// A point to aim at with a sampling weight (frontier cluster size, 1 for a region centroid).
struct Focus {
  Eigen::Vector3d point;  // cabinet frame
  double weight = 1.0;
};

// Optical frame at `position` looking at `target` with image "up" along cabinet +z, rolled by `roll`.
Eigen::Isometry3d lookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target, double roll = 0.0);

class CandidateSampler {
 public:
  CandidateSampler(const retrieval_core::UR5eModel& model, const SamplerParams& params);

  // Up to params.candidates feasible viewpoints (gain 0), in sampling order; deterministic for the
  // state of `rng`. The joint solution is the collision-free IK solution nearest to `current`.
  std::vector<Viewpoint> sample(const retrieval_core::WorldModel& map, const std::vector<Focus>& foci,
                                const retrieval_core::JointVector& current, retrieval_core::Random& rng) const;

  // Up to per_seed feasible viewpoints near each of `seeds`: the camera moved by a Gaussian of
  // `sigma` per axis and aimed at the seed's focus as sample() aims. Deterministic for `rng`.
  std::vector<Viewpoint> around(const retrieval_core::WorldModel& map, const std::vector<Viewpoint>& seeds,
                                int per_seed, double sigma, const retrieval_core::JointVector& current,
                                retrieval_core::Random& rng) const;

  // The feasibility test on its own: fills `out` (joints, poses) and returns true when reachable and free.
  bool feasible(const retrieval_core::WorldModel& map, const Eigen::Isometry3d& camera_in_cabinet,
                const retrieval_core::JointVector& current, Viewpoint* out) const;

  const SamplerParams& params() const { return params_; }

 private:
  // The sampling box, shared by sample() and around(): |y| up to sideLimit; z from z_min up to
  // topLimit, which depends on x (above the cabinet top only in front of the opening).
  double sideLimit(const retrieval_core::Cabinet& cab) const;
  double topLimit(const retrieval_core::Cabinet& cab, double x) const;
  // `focus` perturbed by focus_sigma per axis: where a candidate looks.
  Eigen::Vector3d aimPoint(const Eigen::Vector3d& focus, retrieval_core::Random& rng) const;
  // The camera at `position` looking at `target`, rolled by `roll` (a NaN translation when closer
  // than min_focus_distance).
  Eigen::Isometry3d cameraAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target, double roll) const;
  // The feasible ones of `poses`, in order, at most `limit`; tested on params.threads threads.
  std::vector<Viewpoint> keepFeasible(const retrieval_core::WorldModel& map, std::vector<Viewpoint> poses,
                                      const retrieval_core::JointVector& current, size_t limit) const;

  const retrieval_core::UR5eModel& model_;
  SamplerParams params_;
  ArmCollisionChecker checker_;
};

}  // namespace viewpoint_selection
