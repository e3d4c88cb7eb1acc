// Lightweight arm-vs-cabinet clearance: the model's capsules and boxes against the cabinet's wall,
// floor and top boxes. Own simple geometry (no FCL/Bullet) so the scene generator and the
// reachability survey stay in the ROS-free core; the simulator does the exact checks.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "retrieval_core/scene.h"
#include "retrieval_core/ur5e_model.h"

namespace retrieval_core {

struct OrientedBox {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // centre and axes
  Eigen::Vector3d size = Eigen::Vector3d::Zero();           // full extents
};

// The cabinet's floor, back, left and right walls and top in the robot base frame (the front is open).
std::vector<OrientedBox> cabinetWallBoxes(const Cabinet& cabinet);

// Exact: the segment a-b swept by a sphere of `radius` stays more than `margin` from the box.
bool capsuleClearsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, const OrientedBox& box,
                      double margin = 0.0);
// Separating axes; the margin grows box `a` along its own axes (slightly conservative at corners).
bool boxesClear(const OrientedBox& a, const OrientedBox& b, double margin = 0.0);

// True when every collision shape of the model at q clears every box by `margin`. On a hit, `hit`
// (when given) names it, e.g. "forearm_link/top".
bool armClearsBoxes(const UR5eModel& model, const JointVector& q, const std::vector<OrientedBox>& boxes,
                    double margin = 0.0, std::string* hit = nullptr);

}  // namespace retrieval_core
