#include "retrieval_sim_adapters/sim_robot.h"

#include "ur5e_bullet_sim/ur5e_arm.h"

namespace retrieval_sim_adapters {

SimRobot::SimRobot(const retrieval_core::Scene& scene, const retrieval_core::UR5eModel& model,
                   const SimRobotOptions& options)
    : sim_(std::make_unique<ur5e_bullet_sim::SimWorld>(scene, std::make_shared<ur5e_bullet_sim::UR5eArm>(model))),
      arm_(*sim_, options.speed_scale),
      perception_(*sim_, scene, options.perception) {}

}  // namespace retrieval_sim_adapters
