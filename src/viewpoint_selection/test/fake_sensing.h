// A stand-in for the simulator + fusion cores in tests and the benchmark: a pin-hole camera that
// casts rays through the true map of a scene (WorldModel::fromScene) and writes what it sees into
// a belief map (cells crossed: free; the cell hit: occupied). The target counts as detected once
// enough of its cells have been seen occupied. Reads ground truth: tests and *_bench only.
#pragma once

#include <string>

#include "retrieval_core/camera_model.h"
#include "retrieval_core/scene.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_core/world_model.h"
#include "viewpoint_selection/ray_scorer.h"
#include "viewpoint_selection/sensing.h"

namespace viewpoint_selection {

class FakeSensing : public SensingBackend {
 public:
  FakeSensing(const retrieval_core::Scene& scene, const retrieval_core::UR5eModel& model, double resolution = 0.01,
              int cols = 160, int rows = 90, size_t detect_cells = 20)
      : model_(model),
        truth_(retrieval_core::WorldModel::fromScene(scene, resolution)),
        belief_(scene.cabinet, resolution),
        camera_(retrieval_core::CameraIntrinsics::wristCamera(), cols, rows),
        joints_(model.homeConfiguration()),
        detect_cells_(detect_cells) {
    const int t = scene.targetIndex();
    if (t >= 0) target_ = truth_.objectCells(scene.objects[t]);
  }

  bool moveAndCapture(const Viewpoint& v, std::string* error) override {
    if (!model_.withinLimits(v.joints)) {
      *error = "joints outside the limits";
      return false;
    }
    joints_ = v.joints;
    capture();
    return true;
  }
  // Render at the current joints (the pose reached by forward kinematics, not the requested one).
  void capture() {
    const Eigen::Isometry3d cam =
        truth_.cabinet().pose().inverse() * model_.forward(joints_) * model_.tool0ToCameraOptical();
    for (const Eigen::Vector3d& d : camera_.directions())
      RayScorer::traverse(truth_, cam.translation(), cam.linear() * d, camera_.maxRange(), [&](uint32_t c) {
        const bool hit = truth_.state(c) == retrieval_core::CellState::kOccupied;
        belief_.setState(c, hit ? retrieval_core::CellState::kOccupied : retrieval_core::CellState::kFree);
        return !hit;
      });
    ++captures_;
  }
  const retrieval_core::WorldModel& map() const override { return belief_; }
  retrieval_core::JointVector currentJoints() const override { return joints_; }
  bool targetDetected() const override {
    return !target_.empty() && belief_.cellsInState(retrieval_core::CellState::kOccupied, target_).size() >= detect_cells_;
  }
  const retrieval_core::WorldModel& truth() const { return truth_; }
  retrieval_core::WorldModel& belief() { return belief_; }  // tests preset what is "already known"
  int captures() const { return captures_; }

 private:
  const retrieval_core::UR5eModel& model_;
  retrieval_core::WorldModel truth_, belief_;
  RayScorer camera_;
  retrieval_core::JointVector joints_;
  retrieval_core::VoxelSet target_;
  size_t detect_cells_;
  int captures_ = 0;
};

}  // namespace viewpoint_selection
