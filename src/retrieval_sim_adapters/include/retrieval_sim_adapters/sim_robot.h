// The whole robot in process: one simulator world (the truth) with the arm and perception ports
// bound to it, for the benchmark and the tests. Only evaluation may read sim() directly.
#pragma once

#include <memory>

#include "retrieval_core/scene.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_sim_adapters/sim_arm.h"
#include "retrieval_sim_adapters/sim_perception.h"
#include "ur5e_bullet_sim/sim_world.h"

namespace retrieval_sim_adapters {

struct SimRobotOptions {
  SimPerceptionOptions perception;
  double speed_scale = 1.0;  // of the velocity limits, for the trajectories the arm checks
};

class SimRobot {
 public:
  SimRobot(const retrieval_core::Scene& scene, const retrieval_core::UR5eModel& model,
           const SimRobotOptions& options = {});

  ur5e_bullet_sim::SimWorld& sim() { return *sim_; }
  SimArm& arm() { return arm_; }
  SimFusionPerception& perception() { return perception_; }

 private:
  std::unique_ptr<ur5e_bullet_sim::SimWorld> sim_;
  SimArm arm_;
  SimFusionPerception perception_;
};

}  // namespace retrieval_sim_adapters
