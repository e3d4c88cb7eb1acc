// The arm port (retrieval_core::ArmBackend) bound in-process to the simulator core. A path is
// handled as the simulator driver handles a FollowJointTrajectory goal: time-parametrised
// (timeParameterize, as the action server sends it), checked as a trajectory (joint limits,
// speeds, start at the current joints: checkTrajectory), checked for collisions on the true world
// (checkPath), and only then executed; a refused path moves nothing. For tests and benchmarks:
// the simulator is the truth the planner never sees.
#pragma once

#include <string>
#include <vector>

#include "retrieval_core/robot_ports.h"
#include "retrieval_core/ur5e_model.h"
#include "ur5e_bullet_sim/sim_world.h"

namespace retrieval_sim_adapters {

class SimArm : public retrieval_core::ArmBackend {
 public:
  // `sim` must outlive the arm.
  explicit SimArm(ur5e_bullet_sim::SimWorld& sim, double speed_scale = 1.0, double start_tolerance = 0.01,
                  double resolution = 0.005);

  retrieval_core::JointVector joints() const override { return sim_.joints(); }
  bool executePath(const retrieval_core::JointPath& path, std::string* error) override;
  bool grasp(int label, std::string* error) override;
  bool release(retrieval_core::Pose2D* placed, std::string* error) override;

  size_t pathsExecuted() const { return paths_; }
  double duration() const { return duration_; }  // of the executed trajectories (s)
  const std::vector<ur5e_bullet_sim::ReleaseResult>& releases() const { return releases_; }

 private:
  ur5e_bullet_sim::SimWorld& sim_;
  retrieval_core::UR5eModel model_;
  double speed_scale_, start_tolerance_, resolution_;
  size_t paths_ = 0;
  double duration_ = 0.0;
  std::vector<ur5e_bullet_sim::ReleaseResult> releases_;
};

}  // namespace retrieval_sim_adapters
