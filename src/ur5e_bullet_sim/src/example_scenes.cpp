#include "ur5e_bullet_sim/example_scenes.h"

#include "retrieval_core/scene_file.h"

namespace ur5e_bullet_sim {

using retrieval_core::Scene;
using retrieval_core::SceneObject;

SceneObject& addBox(Scene& scene, const std::string& name, const std::string& cls, const Eigen::Vector3d& size,
                    double x, double y, double yaw) {
  SceneObject o;
  o.name = name;
  o.cls = cls;
  o.shape = retrieval_core::ShapeType::kBox;
  o.size = size;
  o.pose = {x, y, yaw};
  scene.objects.push_back(o);
  return scene.objects.back();
}

SceneObject& addCylinder(Scene& scene, const std::string& name, const std::string& cls, double radius, double height,
                         double x, double y) {
  SceneObject o;
  o.name = name;
  o.cls = cls;
  o.shape = retrieval_core::ShapeType::kCylinder;
  o.size = Eigen::Vector3d(2 * radius, 2 * radius, height);
  o.pose = {x, y, 0.0};
  scene.objects.push_back(o);
  return scene.objects.back();
}

Scene clutteredLargeScene() {
  Scene s;
  s.name = "cluttered_large";
  s.cabinet.depth = 0.80;
  s.cabinet.width = 1.10;
  s.cabinet.height = 0.55;
  s.cabinet.wall_thickness = 0.03;
  s.cabinet = retrieval_core::defaultCabinetPlacement(s.cabinet);
  addBox(s, "cracker_box_0", "cracker_box", {0.16, 0.06, 0.21}, 0.65, 0.25, 0.2);
  addBox(s, "mustard_1", "mustard_bottle", {0.095, 0.06, 0.19}, 0.45, -0.05, 0.3).target = true;
  addCylinder(s, "soup_can_2", "soup_can", 0.034, 0.10, 0.20, 0.05);
  addCylinder(s, "soup_can_3", "soup_can", 0.034, 0.10, 0.25, -0.25);
  addCylinder(s, "chips_can_4", "chips_can", 0.038, 0.25, 0.60, -0.30);
  addBox(s, "banana_5", "banana", {0.18, 0.04, 0.04}, 0.35, 0.30, 1.0);
  addBox(s, "sugar_box_6", "sugar_box", {0.09, 0.04, 0.175}, 0.70, -0.05, -0.4);
  addCylinder(s, "pitcher_7", "pitcher", 0.06, 0.24, 0.45, 0.45);
  addBox(s, "bleach_8", "bleach_cleanser", {0.10, 0.065, 0.25}, 0.15, -0.42, 0.0);
  return s;
}

}  // namespace ur5e_bullet_sim
