// ArmKinematics for the UR5e with gripper and wrist camera (retrieval_core::UR5eModel).
#pragma once

#include "retrieval_core/ur5e_model.h"
#include "ur5e_bullet_sim/arm_kinematics.h"

namespace ur5e_bullet_sim {

class UR5eArm final : public ArmKinematics {
 public:
  explicit UR5eArm(retrieval_core::UR5eModel model = {}) : model_(std::move(model)) {}

  const retrieval_core::UR5eModel& model() const { return model_; }
  const std::vector<retrieval_core::LinkShape>& shapes() const override { return model_.collisionShapes(); }
  std::vector<Eigen::Isometry3d> shapePoses(const retrieval_core::JointVector& q) const override {
    return model_.shapePoses(q);
  }
  Eigen::Isometry3d graspPose(const retrieval_core::JointVector& q) const override {
    return model_.forward(q) * model_.tool0ToGrasp();
  }
  Eigen::Isometry3d cameraPose(const retrieval_core::JointVector& q) const override {
    return model_.forward(q) * model_.tool0ToCameraOptical();
  }
  retrieval_core::JointVector home() const override { return model_.homeConfiguration(); }
  // Reach (0.425 + 0.392 + wrist + gripper ~ 1.1 m) plus a held object's half diagonal, rounded up.
  double maxLeverArm() const override { return 1.4; }

 private:
  retrieval_core::UR5eModel model_;
};

}  // namespace ur5e_bullet_sim
