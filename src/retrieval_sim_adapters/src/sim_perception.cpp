#include "retrieval_sim_adapters/sim_perception.h"

#include <map>

namespace retrieval_sim_adapters {

namespace {

octomap_fusion::FusionParams fusionParams(double resolution) {
  octomap_fusion::FusionParams p;
  p.resolution = resolution;
  return p;
}

}  // namespace

SimFusionPerception::SimFusionPerception(const ur5e_bullet_sim::SimWorld& sim, const retrieval_core::Scene& scene,
                                         const SimPerceptionOptions& options)
    : sim_(sim),
      options_(options),
      intrinsics_(retrieval_core::CameraIntrinsics::wristCamera(options.camera_scale)),
      fusion_(scene.cabinet, fusionParams(options.resolution)),
      labels_(scene) {
  std::map<uint32_t, octomap_fusion::LabelInfo> table;
  for (size_t i = 0; i < scene.objects.size(); ++i)
    table[static_cast<uint32_t>(retrieval_core::Scene::labelOf(i))] = {scene.objects[i].name, scene.objects[i].cls};
  fusion_.setLabelTable(table);
}

bool SimFusionPerception::capture(std::string* error) {
  const retrieval_core::LabelledCloud cloud = sim_.capture(intrinsics_, options_.camera_threads);
  const octomap_fusion::InsertReport r = fusion_.insert(cloud);
  if (!r.accepted) {
    if (error != nullptr) *error = "fusion refused the capture: " + r.error;
    return false;
  }
  ++captures_;
  return true;
}

bool SimFusionPerception::reset(std::string*) {
  fusion_.reset();
  return true;
}

bool SimFusionPerception::setTarget(const std::string& name_or_class, std::string* error) {
  for (const retrieval_core::SceneObject& o : labels_.objects)
    if (o.name == name_or_class || o.cls == name_or_class) {
      fusion_.setTarget(name_or_class);
      return true;
    }
  if (error != nullptr) *error = "no object named or of class '" + name_or_class + "' in the label table";
  return false;
}

}  // namespace retrieval_sim_adapters
