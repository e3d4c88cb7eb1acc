// retrieval_planner::ArmBackend over the running system: paths through the driver's trajectory
// action (the driver checks each against the true world and refuses it before moving), grasp and
// release through /sim/grasp and /sim/release, each followed by the matching map update in
// octomap_fusion (~object_picked; ~object_placed at the pose the driver reports the object stands).
#pragma once

#include <string>
#include <vector>

#include "retrieval_planner/plan_execution.h"
#include "system_link.h"

namespace retrieval_planner {

class RosArmBackend : public ArmBackend {
 public:
  // `link` and `cancel` (may be null) must outlive the backend.
  RosArmBackend(SystemLink& link, const CancelToken* cancel) : link_(link), cancel_(cancel) {}

  JointVector joints() const override;
  bool executePath(const JointPath& path, std::string* error) override;
  bool grasp(int label, std::string* error) override;
  bool release(std::string* error) override;

  // Every trajectory the driver ran, in order.
  const std::vector<trajectory_msgs::JointTrajectory>& executed() const { return executed_; }
  int held() const { return held_; }

 private:
  SystemLink& link_;
  const CancelToken* cancel_;
  int held_ = 0;  // label in the gripper, 0 = none
  std::vector<trajectory_msgs::JointTrajectory> executed_;
};

}  // namespace retrieval_planner
