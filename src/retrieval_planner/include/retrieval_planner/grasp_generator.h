// Grasp generation behind an interface, so a learned generator (the paper's Contact-GraspNet) can
// replace the primitive grasp set. Candidates are filtered by IK and collision where motions are
// planned (MotionPlanner::reach / plan).
#pragma once

#include <vector>

#include "retrieval_core/grasp_set.h"

namespace retrieval_planner {

class GraspGenerator {
 public:
  virtual ~GraspGenerator() = default;
  // Grasp frames in the cabinet frame, best first.
  virtual std::vector<retrieval_core::GraspCandidate> grasps(const retrieval_core::SceneObject& object) const = 0;
};

// retrieval_core's grasp set for boxes and cylinders (side grasps at any yaw facing the opening,
// pitched to 60 deg, top grasps, both rolls): the same set the paper-style scene generator
// promises the target is retrievable by.
class PrimitiveGraspGenerator : public GraspGenerator {
 public:
  explicit PrimitiveGraspGenerator(const retrieval_core::GraspSetParams& params = {}) : params_(params) {}
  std::vector<retrieval_core::GraspCandidate> grasps(const retrieval_core::SceneObject& object) const override {
    return retrieval_core::sampleGrasps(object, params_);
  }
  const retrieval_core::GraspSetParams& params() const { return params_; }

 private:
  retrieval_core::GraspSetParams params_;
};

}  // namespace retrieval_planner
