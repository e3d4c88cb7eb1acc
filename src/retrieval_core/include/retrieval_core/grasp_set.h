// The grasp set of an upright box or cylinder for the 2F-85 (gripper.h), reached through the
// cabinet opening: side grasps at approach yaws over the whole half-space facing the opening (for
// boxes also exactly across each pair of faces), pitched down from level to 60 degrees, at several
// heights, and top grasps from straight above; each with both rolls about the approach (the wrist
// camera on either side). Only the jaws decide what is sampled (the object's width along the
// closing direction fits the stroke); which grasps the arm can reach is for IK and collision
// checking to say (reach_path.h, the planner). Used by the planner, the scene generator and the
// reachability survey.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "retrieval_core/scene.h"

namespace retrieval_core {

enum class GraspKind { kSide, kTop };
const char* graspKindName(GraspKind kind);  // "side", "top"

struct GraspSetParams {
  double yaw_step = 15.0 * M_PI / 180.0;  // approach yaws on this grid over [-max_yaw, max_yaw]
  double max_yaw = 90.0 * M_PI / 180.0;   // 0 = straight into the cabinet (+x)
  // Side approaches pitched down from level (radians).
  std::vector<double> pitches{0.0, 20.0 * M_PI / 180.0, 40.0 * M_PI / 180.0, 60.0 * M_PI / 180.0};
  bool top = true;                                      // grasps from straight above
  std::vector<double> height_fractions{0.5, 0.75, 0.25};  // side grasps: TCP height / object height
  double min_height = 0.03;  // a side grasp's TCP at least this high (the pads clear the floor)
  double top_depth = 0.025;  // a top grasp's TCP this far below the object's top
  std::vector<double> rolls{0.0, M_PI};  // about the approach
};

struct GraspCandidate {
  Eigen::Isometry3d grasp_in_cabinet = Eigen::Isometry3d::Identity();  // z = approach, y = closing
  GraspKind kind = GraspKind::kSide;
  double width = 0.0;         // object extent between the jaws
  double approach_yaw = 0.0;  // side: heading of the approach; top: heading of the tool x axis at roll 0
  double pitch = 0.0;         // down from level (pi/2 for top grasps)
  double roll = 0.0;
};

// Candidates, cheapest-looking first: by |yaw| + pitch / 2, then height (fractions in the given
// order), then roll. Empty for an object the jaws fit around in no sampled direction, or bad input.
std::vector<GraspCandidate> sampleGrasps(const SceneObject& object, const GraspSetParams& params = {});

}  // namespace retrieval_core
