// The perception port (retrieval_core::PerceptionBackend) bound in-process to the simulator's
// camera (ur5e_bullet_sim::SimWorld: ray-cast depth + label cloud at the arm's pose) and the fusion
// core (octomap_fusion::Fusion: filtering, ray insertion, objects, target, map updates on pick and
// place), as the driver and the fusion node do it over ROS. The label table (each label's object
// name and class: the segmentation network's output) comes from the scene, never the poses.
#pragma once

#include <string>

#include "octomap_fusion/fusion.h"
#include "retrieval_core/camera_model.h"
#include "retrieval_core/robot_ports.h"
#include "retrieval_core/scene.h"
#include "ur5e_bullet_sim/sim_world.h"

namespace retrieval_sim_adapters {

struct SimPerceptionOptions {
  double resolution = 0.01;    // m, the fused map's cells
  double camera_scale = 0.25;  // of the wrist camera's full resolution (the ROS system's default)
  int camera_threads = 2;      // ray-casting threads per capture
};

class SimFusionPerception : public retrieval_core::PerceptionBackend {
 public:
  // `sim` must outlive the perception; `scene` gives the label table (names and classes only).
  SimFusionPerception(const ur5e_bullet_sim::SimWorld& sim, const retrieval_core::Scene& scene,
                      const SimPerceptionOptions& options = {});

  bool refresh(std::string*) override { return true; }  // the map is always current in process
  bool capture(std::string* error) override;
  const retrieval_core::WorldModel& map() const override { return fusion_.map(); }
  bool reset(std::string* error) override;
  bool setTarget(const std::string& name_or_class, std::string* error) override;
  bool objectPicked(int label, std::string* error) override { return fusion_.objectPicked(label, error); }
  bool objectPlaced(int label, const retrieval_core::Pose2D& pose, std::string* error) override {
    return fusion_.objectPlaced(label, pose, error);
  }

  int captures() const { return captures_; }

 private:
  const ur5e_bullet_sim::SimWorld& sim_;
  SimPerceptionOptions options_;
  retrieval_core::CameraIntrinsics intrinsics_;
  octomap_fusion::Fusion fusion_;
  retrieval_core::Scene labels_;  // names and classes, for setTarget's check
  int captures_ = 0;
};

}  // namespace retrieval_sim_adapters
