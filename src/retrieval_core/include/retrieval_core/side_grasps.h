// Side grasps of an upright primitive through the cabinet opening: approach roughly horizontal
// (level to a few degrees down), yaw within a cone around "straight in", jaws across the narrow side.
// Used by the scene generator (is the target reachable?) and by the planner's grasp generator
// (which adds IK and collision filtering against the map).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "retrieval_core/scene.h"

namespace retrieval_core {

struct SideGraspParams {
  double max_down_tilt = 15.0 * M_PI / 180.0;  // approach pitched down at most this much
  int tilt_steps = 2;                          // tilts sampled in [0, max_down_tilt]
  double max_yaw = 40.0 * M_PI / 180.0;        // approach yaw within +-max_yaw of straight in (+x)
  int yaw_steps = 5;                           // yaws sampled in [-max_yaw, max_yaw]
  std::vector<double> height_fractions{0.5};   // grasp heights as fractions of the object height
  double min_height = 0.03;                    // never grasp lower than this above the floor (fingers)
  double max_opening = 0.085;                  // gripper stroke
  double clearance = 0.005;                    // jaw clearance each side (0.075 m objects fit)
};

struct GraspCandidate {
  Eigen::Isometry3d grasp_in_cabinet;  // grasp frame (z = approach, y = closing direction), cabinet frame
  double width = 0.0;                  // object width between the jaws
  double approach_yaw = 0.0;
  double tilt = 0.0;
};

// Candidates ordered by |yaw| then tilt (straightest first); objects too wide for the gripper in
// every direction give none.
std::vector<GraspCandidate> sampleSideGrasps(const SceneObject& object, const SideGraspParams& params = {});

}  // namespace retrieval_core
