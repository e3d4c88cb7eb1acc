// The arm port (retrieval_core::ArmBackend) over the running system: paths through the driver's
// trajectory action (time-parameterised at ~speed_scale; the driver checks each against the true
// world and refuses it before moving), grasp and release through /sim/grasp and /sim/release (the
// pose the driver reports the released object stands at). The map updates on pick and place are
// the session's (RetrievalSession), through RosPerception.
#pragma once

#include <string>
#include <vector>

#include "retrieval_core/robot_ports.h"
#include "system_link.h"

namespace retrieval_planner {

class RosArm : public retrieval_core::ArmBackend {
 public:
  // `link` and `cancel` (may be null) must outlive the arm.
  RosArm(SystemLink& link, const CancelToken* cancel) : link_(link), cancel_(cancel) {}

  JointVector joints() const override;
  bool executePath(const JointPath& path, std::string* error) override;
  bool grasp(int label, std::string* error) override;
  bool release(retrieval_core::Pose2D* placed, std::string* error) override;

  // Every trajectory the driver ran, in order.
  const std::vector<trajectory_msgs::JointTrajectory>& executed() const { return executed_; }

 private:
  SystemLink& link_;
  const CancelToken* cancel_;
  std::vector<trajectory_msgs::JointTrajectory> executed_;
};

}  // namespace retrieval_planner
