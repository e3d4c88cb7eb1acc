// viewpoint_selection::SensingBackend over the running system: a view is reached through the
// driver's trajectory action along a route planned on the current map (MotionPlanner, unobserved
// space an obstacle; via the start configuration outside the cabinet when the direct route is
// refused), captured with /sim/capture and fused by octomap_fusion; map() is the map fusion
// published last (tree + objects), read once per capture.
#pragma once

#include <string>

#include "retrieval_core/ur5e_model.h"
#include "retrieval_planner/cancel.h"
#include "retrieval_planner/motion_planner.h"
#include "system_link.h"
#include "viewpoint_selection/sensing.h"

namespace retrieval_planner {

struct RosSensingOptions {
  double plan_time = 5.0;          // s of motion planning per route to a view
  // s the arm stands still before a capture: fusion looks the camera pose up in tf at the cloud's
  // stamp, and robot_state_publisher (50 Hz) drops joint states, so without a pause the pose can be
  // interpolated from the last moving state (centimetres off at 4x time scale).
  double settle_time = 0.1;
  MotionPlannerOptions motion;
};

class RosSensingBackend : public viewpoint_selection::SensingBackend {
 public:
  // `link`, `robot` and `cancel` (may be null) must outlive the backend.
  RosSensingBackend(SystemLink& link, const retrieval_core::UR5eModel& robot, const RosSensingOptions& options,
                    const CancelToken* cancel);

  // Reads fusion's latest map; false with a reason when there is none.
  bool refresh(std::string* error);

  // Moves the arm to `goal` along a route planned on map() (via the start configuration when the
  // direct route fails); false with why.
  bool moveTo(const JointVector& goal, std::string* error);

  bool moveAndCapture(const viewpoint_selection::Viewpoint& v, std::string* error) override;
  const retrieval_core::WorldModel& map() const override { return map_; }
  retrieval_core::JointVector currentJoints() const override;
  bool targetDetected() const override;

  int motionsRefused() const { return refused_; }

 private:
  // Plans on map_ from the arm's joints to `goal` and runs it; false with why.
  bool moveAlongPlan(const JointVector& goal, std::string* error);

  SystemLink& link_;
  const retrieval_core::UR5eModel& robot_;
  RosSensingOptions options_;
  const CancelToken* cancel_;
  retrieval_core::WorldModel map_;
  int refused_ = 0;
};

}  // namespace retrieval_planner
