// Small scenes and poses shared by the core gtests.
#pragma once

#include <memory>

#include "retrieval_core/scene_file.h"
#include "ur5e_bullet_sim/example_scenes.h"
#include "ur5e_bullet_sim/floating_arm.h"
#include "ur5e_bullet_sim/sim_world.h"

namespace ur5e_bullet_sim {

// Small cabinet (depth 0.6, width 0.9, height 0.4, walls 0.03) at the default placement (opening
// 0.30 m in front of the base): a soup can (target, label 1) at cabinet (0.3, 0) and a box
// 0.1 x 0.1 x 0.2 (label 2) at cabinet (0.3, -0.25).
inline retrieval_core::Scene smallScene() {
  retrieval_core::Scene s;
  s.name = "test_small";
  s.cabinet = retrieval_core::defaultCabinetPlacement(s.cabinet);
  addCylinder(s, "soup_0", "soup_can", 0.034, 0.10, 0.30, 0.0).target = true;
  addBox(s, "box_1", "cracker_box", {0.10, 0.10, 0.20}, 0.30, -0.25);
  return s;
}

// A base-frame point of the cabinet frame of `s`.
inline Eigen::Vector3d inCabinet(const retrieval_core::Scene& s, double x, double y, double z) {
  return s.cabinet.pose() * Eigen::Vector3d(x, y, z);
}

// FloatingArm joints putting the grasp frame at p (base frame), approaching along base +x with the
// jaws closing along base y (level).
inline retrieval_core::JointVector graspAt(const Eigen::Vector3d& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = -Eigen::Vector3d::UnitZ();
  t.linear().col(1) = Eigen::Vector3d::UnitY();
  t.linear().col(2) = Eigen::Vector3d::UnitX();
  t.translation() = p;
  return FloatingArm::toJoints(t);
}

inline retrieval_core::JointVector lookFrom(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  return FloatingArm::toJoints(FloatingArm::lookAt(eye, target));
}

inline std::unique_ptr<SimWorld> makeWorld(const retrieval_core::Scene& s) {
  return std::make_unique<SimWorld>(s, std::make_shared<FloatingArm>());
}

}  // namespace ur5e_bullet_sim
