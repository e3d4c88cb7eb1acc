// SensingBackend over the in-process robot (retrieval_sim_adapters::SimRobot: the simulator core's
// camera and the fusion core behind the perception port). The arm is put at the view's joints
// directly (motion planning is not part of sensing here; the retrieval session routes its views); a
// view whose configuration collides in the true world is refused as the driver would refuse it.
// viewpoint_selection's tests and benchmark only.
#pragma once

#include <string>

#include "retrieval_sim_adapters/sim_robot.h"
#include "viewpoint_selection/sensing.h"

namespace viewpoint_selection {

class SimFusionSensing : public SensingBackend {
 public:
  SimFusionSensing(const retrieval_core::Scene& scene, const retrieval_core::UR5eModel& model, double resolution = 0.01,
                   double camera_scale = 0.25)
      : robot_(scene, model, options(resolution, camera_scale)) {
    std::string error;
    if (scene.target() != nullptr) robot_.perception().setTarget(scene.target()->name, &error);
  }

  bool moveAndCapture(const Viewpoint& v, std::string* error) override {
    const ur5e_bullet_sim::PathCheckReport check = robot_.sim().checkConfiguration(v.joints);
    if (!check.ok) {
      *error = "view configuration collides in the simulator: " + check.message;
      ++collisions_;
      return false;
    }
    robot_.sim().setJoints(v.joints);
    return robot_.perception().capture(error);
  }
  const retrieval_core::WorldModel& map() const override { return robot_.perception().map(); }
  retrieval_core::JointVector currentJoints() const override { return robot_.arm().joints(); }
  bool targetDetected() const override {
    for (const retrieval_core::ObjectEstimate& e : map().objects)
      if (e.model.target) return true;
    return false;
  }
  int collisions() const { return collisions_; }

 private:
  static retrieval_sim_adapters::SimRobotOptions options(double resolution, double camera_scale) {
    retrieval_sim_adapters::SimRobotOptions o;
    o.perception.resolution = resolution;
    o.perception.camera_scale = camera_scale;
    return o;
  }
  mutable retrieval_sim_adapters::SimRobot robot_;
  int collisions_ = 0;
};

}  // namespace viewpoint_selection
