// Fixed hand-built scenes for tests and the benchmark (the seeded generator lives in retrieval_core).
#pragma once

#include "retrieval_core/scene.h"

namespace ur5e_bullet_sim {

// A large cabinet (0.8 x 1.1 x 0.55 m, at the default placement) with 9 objects, one of them the target.
retrieval_core::Scene clutteredLargeScene();

// Add an object to a scene (cabinet frame x, y, yaw).
retrieval_core::SceneObject& addBox(retrieval_core::Scene& scene, const std::string& name, const std::string& cls,
                                    const Eigen::Vector3d& size, double x, double y, double yaw = 0.0);
retrieval_core::SceneObject& addCylinder(retrieval_core::Scene& scene, const std::string& name, const std::string& cls,
                                         double radius, double height, double x, double y);

}  // namespace ur5e_bullet_sim
