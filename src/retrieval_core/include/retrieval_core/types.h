// Basic value types shared by every package. ROS-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace retrieval_core {

constexpr int kNumJoints = 6;
using JointVector = Eigen::Matrix<double, kNumJoints, 1>;
using JointPath = std::vector<JointVector>;

// A planar pose on the cabinet floor: x into the cabinet, y to the left, yaw about z (cabinet frame).
struct Pose2D {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

}  // namespace retrieval_core
