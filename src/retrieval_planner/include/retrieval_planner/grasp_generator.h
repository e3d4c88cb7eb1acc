// Grasp generation behind an interface, so a learned generator (the paper's Contact-GraspNet) can
// replace the side-grasp sampler. Candidates are filtered by IK and collision where motions are
// planned (MotionPlanner::straightInsertion / plan).
#pragma once

#include <memory>
#include <vector>

#include "retrieval_core/side_grasps.h"

namespace retrieval_planner {

class GraspGenerator {
 public:
  virtual ~GraspGenerator() = default;
  // Grasp frames in the cabinet frame, best first.
  virtual std::vector<retrieval_core::GraspCandidate> grasps(const retrieval_core::SceneObject& object) const = 0;
};

// The planner's default grasp cone is wider than the generator's reachability check (+-40 deg in
// 20 deg steps): boxes standing with their narrow side across the cabinet need a steep yaw, and IK
// and the walls decide which of those work. Its 20 deg grid holds every yaw of the generator's, so
// the grasp the generator found an object pickable with is among the planner's.
inline retrieval_core::SideGraspParams plannerGraspParams() {
  retrieval_core::SideGraspParams p;
  p.max_yaw = 80.0 * M_PI / 180.0;
  p.yaw_steps = 9;
  return p;
}

class SideGraspGenerator : public GraspGenerator {
 public:
  explicit SideGraspGenerator(const retrieval_core::SideGraspParams& params = plannerGraspParams(), size_t max_grasps = 40)
      : params_(params), max_grasps_(max_grasps) {}
  // Each sampled grasp with the camera above and below the gripper (a roll of pi about the
  // approach), which gives IK a second wrist branch.
  std::vector<retrieval_core::GraspCandidate> grasps(const retrieval_core::SceneObject& object) const override {
    std::vector<retrieval_core::GraspCandidate> out;
    const Eigen::Isometry3d roll(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
    for (const auto& g : retrieval_core::sampleSideGrasps(object, params_)) {
      if (out.size() >= max_grasps_) break;
      out.push_back(g);
      auto flipped = g;
      flipped.grasp_in_cabinet = g.grasp_in_cabinet * roll;
      if (out.size() < max_grasps_) out.push_back(flipped);
    }
    return out;
  }

 private:
  retrieval_core::SideGraspParams params_;
  size_t max_grasps_;
};

}  // namespace retrieval_planner
