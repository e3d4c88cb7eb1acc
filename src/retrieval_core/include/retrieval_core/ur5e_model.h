// The UR5e with a parallel-jaw gripper and a wrist depth camera: kinematics (official DH
// parameters), all-solution analytic IK, joint limits (UR5e data sheet), the fixed gripper and
// camera links, and the links' collision shapes as capsules and boxes. ROS-free.
//
// Frames follow the UR DH convention: base_link at the base, z up; tool0 is the flange (DH frame 6).
// urdf/ur5e_gripper_camera.urdf describes exactly this model (a test checks them against each other).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "retrieval_core/types.h"

namespace retrieval_core {

struct JointLimits {
  JointVector lower;
  JointVector upper;
  JointVector max_velocity;  // rad/s
};

// A collision primitive fixed to one of the model's frames.
struct LinkShape {
  enum class Type { kCapsule, kBox };
  std::string link;            // URDF link name it belongs to
  int frame = 0;               // index into UR5eModel::frames(): 0 = base_link, i = after joint i, 6 = tool0
  Type type = Type::kCapsule;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // shape frame in the link frame; capsule axis = z
  double radius = 0.0;         // capsule
  double length = 0.0;         // capsule: distance between the two sphere centres, centred on `local`
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // box: full extents, centred on `local`
};

class UR5eModel {
 public:
  // Official UR5e DH parameters (metres, radians).
  static constexpr double kD1 = 0.1625, kA2 = -0.425, kA3 = -0.3922, kD4 = 0.1333, kD5 = 0.0997, kD6 = 0.0996;
  static const std::array<std::string, kNumJoints>& jointNames();
  // The arm's joints out of a named list (a sensor_msgs/JointState's name and position): false when
  // the sizes differ, or one of jointNames() is missing or not finite (not the arm's full state).
  static bool jointsFromNamed(const std::vector<std::string>& names, const std::vector<double>& positions,
                              JointVector* q);

  UR5eModel();

  // tool0 (flange) in base_link.
  Eigen::Isometry3d forward(const JointVector& q) const;
  // base_link (0), the frame after each joint (1..6); frames()[6] == forward(q).
  std::array<Eigen::Isometry3d, kNumJoints + 1> frames(const JointVector& q) const;
  // Every IK solution (up to 8) for a tool0 pose, each inside the joint limits; where a joint's
  // range is wider than 2*pi the solution nearest to `seed` in that joint is returned.
  std::vector<JointVector> inverse(const Eigen::Isometry3d& tool0_in_base,
                                   const JointVector& seed = JointVector::Zero()) const;

  const JointLimits& limits() const { return limits_; }
  bool withinLimits(const JointVector& q) const;

  // Fixed links. The grasp frame (TCP) sits between the fingertips: z = approach direction,
  // y = closing direction of the jaws.
  const Eigen::Isometry3d& tool0ToGrasp() const { return tool0_to_grasp_; }
  // camera_link (x forward) and camera_depth_optical_frame (z forward, x right, y down).
  const Eigen::Isometry3d& tool0ToCamera() const { return tool0_to_camera_; }
  const Eigen::Isometry3d& tool0ToCameraOptical() const { return tool0_to_optical_; }

  // Link collision shapes (arm, gripper, camera).
  const std::vector<LinkShape>& collisionShapes() const { return shapes_; }
  // World (base_link) pose of every collision shape at q, in the order of collisionShapes().
  std::vector<Eigen::Isometry3d> shapePoses(const JointVector& q) const;

  // The joint configuration the simulator starts in: the camera looking at the cabinet opening.
  JointVector homeConfiguration() const;

 private:
  JointLimits limits_;
  Eigen::Isometry3d tool0_to_grasp_, tool0_to_camera_, tool0_to_optical_;
  std::vector<LinkShape> shapes_;
};

}  // namespace retrieval_core
