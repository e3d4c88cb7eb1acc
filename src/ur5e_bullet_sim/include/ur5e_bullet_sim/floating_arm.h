// A free-flying gripper with a camera, for tests and benchmarks that want the camera or the grasp
// frame at an exact pose: q = (x, y, z, roll, pitch, yaw) of grasp_link in base_link (rotation
// Rz(yaw) Ry(pitch) Rx(roll)). The camera optical frame is grasp_link itself shifted by
// `camera_offset` along grasp x; its one collision shape is a capsule along grasp z behind the
// grasp frame (the "wrist"), named "floating_wrist".
#pragma once

#include "ur5e_bullet_sim/arm_kinematics.h"

namespace ur5e_bullet_sim {

class FloatingArm final : public ArmKinematics {
 public:
  explicit FloatingArm(double wrist_radius = 0.03, double wrist_length = 0.10, double camera_offset = 0.0);

  static Eigen::Isometry3d toPose(const retrieval_core::JointVector& q);
  static retrieval_core::JointVector toJoints(const Eigen::Isometry3d& grasp_in_base);
  // An optical frame (z forward, x right, y down) at `eye` looking at `target`, image up = base z.
  static Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target);
  const std::vector<retrieval_core::LinkShape>& shapes() const override { return shapes_; }
  std::vector<Eigen::Isometry3d> shapePoses(const retrieval_core::JointVector& q) const override;
  Eigen::Isometry3d graspPose(const retrieval_core::JointVector& q) const override { return toPose(q); }
  Eigen::Isometry3d cameraPose(const retrieval_core::JointVector& q) const override;
  retrieval_core::JointVector home() const override;
  // Translations are metres per metre; rotations move points at most (wrist length + object) per radian.
  double maxLeverArm() const override { return 1.0; }

 private:
  std::vector<retrieval_core::LinkShape> shapes_;
  double camera_offset_;
};

}  // namespace ur5e_bullet_sim
