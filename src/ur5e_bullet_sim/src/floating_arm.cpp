#include "ur5e_bullet_sim/floating_arm.h"

namespace ur5e_bullet_sim {

FloatingArm::FloatingArm(double wrist_radius, double wrist_length, double camera_offset)
    : camera_offset_(camera_offset) {
  retrieval_core::LinkShape wrist;
  wrist.link = "floating_wrist";
  wrist.frame = 6;
  wrist.type = retrieval_core::LinkShape::Type::kCapsule;
  wrist.radius = wrist_radius;
  wrist.length = wrist_length;
  // Behind the grasp frame (along -z), clear of an object held at the origin.
  wrist.local = Eigen::Translation3d(0, 0, -(0.5 * wrist_length + wrist_radius + 0.05));
  shapes_.push_back(wrist);
}

Eigen::Isometry3d FloatingArm::toPose(const retrieval_core::JointVector& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = q.head<3>();
  t.linear() = (Eigen::AngleAxisd(q[5], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(q[4], Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

retrieval_core::JointVector FloatingArm::toJoints(const Eigen::Isometry3d& grasp_in_base) {
  const Eigen::Vector3d ypr = grasp_in_base.linear().eulerAngles(2, 1, 0);
  retrieval_core::JointVector q;
  q << grasp_in_base.translation(), ypr[2], ypr[1], ypr[0];
  return q;
}

Eigen::Isometry3d FloatingArm::lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = z.cross(x);
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

std::vector<Eigen::Isometry3d> FloatingArm::shapePoses(const retrieval_core::JointVector& q) const {
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& s : shapes_) poses.push_back(toPose(q) * s.local);
  return poses;
}

Eigen::Isometry3d FloatingArm::cameraPose(const retrieval_core::JointVector& q) const {
  return toPose(q) * Eigen::Translation3d(camera_offset_, 0, 0);
}

retrieval_core::JointVector FloatingArm::home() const {
  retrieval_core::JointVector q;
  q << 0.0, 0.0, 0.3, 0.0, M_PI / 2, 0.0;  // looking along +x (grasp z = approach = base x)
  return q;
}

}  // namespace ur5e_bullet_sim
