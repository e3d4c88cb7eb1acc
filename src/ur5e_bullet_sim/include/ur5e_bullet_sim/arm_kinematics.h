// What the simulator needs to know about an arm: its collision shapes and where they, the grasp
// frame and the camera are for a joint vector. UR5eArm (ur5e_arm.h) binds it to the UR5e model;
// tests may use simpler arms (e.g. a free-floating gripper) to put the camera exactly where they want.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "retrieval_core/types.h"
#include "retrieval_core/ur5e_model.h"

namespace ur5e_bullet_sim {

class ArmKinematics {
 public:
  virtual ~ArmKinematics() = default;
  // Link collision shapes (capsules and boxes), each fixed to one link.
  virtual const std::vector<retrieval_core::LinkShape>& shapes() const = 0;
  // base_link pose of every shape at q, in the order of shapes().
  virtual std::vector<Eigen::Isometry3d> shapePoses(const retrieval_core::JointVector& q) const = 0;
  // grasp_link (z = approach, y = closing direction of the jaws) in base_link.
  virtual Eigen::Isometry3d graspPose(const retrieval_core::JointVector& q) const = 0;
  // camera_depth_optical_frame (z forward, x right, y down) in base_link.
  virtual Eigen::Isometry3d cameraPose(const retrieval_core::JointVector& q) const = 0;
  virtual retrieval_core::JointVector home() const = 0;
  // An upper bound on how far (metres) any point of the arm, or of an object held in the gripper,
  // moves per radian of any single joint: used to interpolate paths so that no collision is skipped.
  virtual double maxLeverArm() const = 0;
};

}  // namespace ur5e_bullet_sim
