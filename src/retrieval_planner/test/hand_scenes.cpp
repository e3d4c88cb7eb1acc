#include "hand_scenes.h"

#include "retrieval_core/scene_file.h"

namespace retrieval_planner_test {

Scene emptyCabinet(double depth, double width, double height) {
  Scene s;
  s.name = "hand_built";
  s.cabinet.depth = depth;
  s.cabinet.width = width;
  s.cabinet.height = height;
  s.cabinet = defaultCabinetPlacement(s.cabinet);  // where the simulator puts it
  return s;
}

SceneObject cylinder(const std::string& name, double x, double y, double r, double h, bool target) {
  SceneObject o;
  o.name = name;
  o.cls = "soup_can";
  o.shape = ShapeType::kCylinder;
  o.size = Eigen::Vector3d(2 * r, 2 * r, h);
  o.pose = {x, y, 0.0};
  o.target = target;
  return o;
}

SceneObject box(const std::string& name, double x, double y, double sx, double sy, double h, double yaw) {
  SceneObject o;
  o.name = name;
  o.cls = "cracker_box";
  o.shape = ShapeType::kBox;
  o.size = Eigen::Vector3d(sx, sy, h);
  o.pose = {x, y, yaw};
  return o;
}

const UR5eModel& robot() {
  static const UR5eModel model;
  return model;
}

const GraspGenerator& grasps() {
  static const SideGraspGenerator generator;
  return generator;
}

std::unique_ptr<Bundle> makeBundle(const WorldModel& map, const SearchOptions& options) {
  auto b = std::make_unique<Bundle>();
  b->map = map;
  b->reach = planReachability(robot(), b->map, grasps(), ReachabilityOptions{}, Budget(20.0));
  b->problem = std::make_unique<SearchProblem>(robot(), b->map, b->reach, grasps(), options);
  return b;
}

std::unique_ptr<Bundle> makeBundle(const Scene& scene, double resolution) {
  return makeBundle(WorldModel::fromScene(scene, resolution));
}

}  // namespace retrieval_planner_test
