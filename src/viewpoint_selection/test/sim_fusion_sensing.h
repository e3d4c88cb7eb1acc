// SensingBackend bound to the simulator core (ur5e_bullet_sim::SimWorld: Bullet world, analytic
// ray-cast depth + label camera) and the fusion core (octomap_fusion::Fusion: ray insertion into the
// three-state map, object tracking, target detection). The arm is put at the view's joints directly
// (motion planning is not part of sensing); a view whose configuration collides in the true world
// is refused as the driver would refuse it. Tests and the benchmark only.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "octomap_fusion/fusion.h"
#include "retrieval_core/camera_model.h"
#include "ur5e_bullet_sim/sim_world.h"
#include "ur5e_bullet_sim/ur5e_arm.h"
#include "viewpoint_selection/sensing.h"

namespace viewpoint_selection {

class SimFusionSensing : public SensingBackend {
 public:
  SimFusionSensing(const retrieval_core::Scene& scene, const retrieval_core::UR5eModel& model, double resolution = 0.01,
                   double camera_scale = 0.25)
      : intrinsics_(retrieval_core::CameraIntrinsics::wristCamera(camera_scale)),
        sim_(scene, std::make_shared<ur5e_bullet_sim::UR5eArm>(model)),
        fusion_(scene.cabinet, params(resolution)),
        cabinet_to_base_(scene.cabinet.pose()) {
    std::map<uint32_t, octomap_fusion::LabelInfo> table;
    for (size_t i = 0; i < scene.objects.size(); ++i)
      table[static_cast<uint32_t>(retrieval_core::Scene::labelOf(i))] = {scene.objects[i].name, scene.objects[i].cls};
    fusion_.setLabelTable(table);
    if (scene.target() != nullptr) fusion_.setTarget(scene.target()->name);
  }

  bool moveAndCapture(const Viewpoint& v, std::string* error) override {
    const ur5e_bullet_sim::PathCheckReport check = sim_.checkConfiguration(v.joints);
    if (!check.ok) {
      *error = "view configuration collides in the simulator: " + check.message;
      ++collisions_;
      return false;
    }
    sim_.setJoints(v.joints);
    const retrieval_core::LabelledCloud cloud = sim_.capture(intrinsics_);
    const octomap_fusion::InsertReport r = fusion_.insert(cloud, cabinet_to_base_.inverse() * cloud.sensor_in_base);
    if (!r.accepted) {
      *error = "fusion refused the capture: " + r.error;
      return false;
    }
    return true;
  }
  const retrieval_core::WorldModel& map() const override { return fusion_.map(); }
  retrieval_core::JointVector currentJoints() const override { return sim_.joints(); }
  bool targetDetected() const override {
    for (const retrieval_core::ObjectEstimate& e : fusion_.map().objects)
      if (e.model.target) return true;
    return false;
  }
  int collisions() const { return collisions_; }

 private:
  static octomap_fusion::FusionParams params(double resolution) {
    octomap_fusion::FusionParams p;
    p.resolution = resolution;
    return p;
  }
  retrieval_core::CameraIntrinsics intrinsics_;
  ur5e_bullet_sim::SimWorld sim_;
  octomap_fusion::Fusion fusion_;
  Eigen::Isometry3d cabinet_to_base_;
  int collisions_ = 0;
};

}  // namespace viewpoint_selection
