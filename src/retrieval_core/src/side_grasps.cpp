// Side grasps of an upright box or cylinder, approached through the cabinet opening.
#include "retrieval_core/side_grasps.h"

#include <algorithm>
#include <cmath>

namespace retrieval_core {

namespace {

// Evenly spaced samples in [lo, hi] (one sample: lo).
std::vector<double> samples(double lo, double hi, int steps) {
  std::vector<double> out;
  if (steps <= 1) return {lo};
  for (int i = 0; i < steps; ++i) out.push_back(lo + (hi - lo) * i / (steps - 1));
  return out;
}

// Extent of the object's footprint along the horizontal unit direction at angle `angle` (cabinet frame).
double widthAlong(const SceneObject& o, double angle) {
  if (o.shape == ShapeType::kCylinder) return 2.0 * o.radius();
  const double rel = angle - o.pose.yaw;
  return o.size.x() * std::abs(std::cos(rel)) + o.size.y() * std::abs(std::sin(rel));
}

}  // namespace

std::vector<GraspCandidate> sampleSideGrasps(const SceneObject& object, const SideGraspParams& params) {
  std::vector<GraspCandidate> out;
  if (!(object.size.array() > 0.0).all() || params.max_opening <= 0.0) return out;
  // Yaws: the regular grid plus, for boxes, the face normals inside the cone (the narrowest grips).
  std::vector<double> yaws = samples(-params.max_yaw, params.max_yaw, params.yaw_steps);
  if (object.shape == ShapeType::kBox) {
    for (int k = -4; k <= 4; ++k) {
      const double normal = std::remainder(object.pose.yaw + k * M_PI / 2, 2.0 * M_PI);
      if (std::abs(normal) <= params.max_yaw + 1e-12) yaws.push_back(normal);
    }
  }
  std::sort(yaws.begin(), yaws.end(), [](double a, double b) {
    return std::abs(a) < std::abs(b) - 1e-12 || (std::abs(std::abs(a) - std::abs(b)) <= 1e-12 && a < b);
  });
  yaws.erase(std::unique(yaws.begin(), yaws.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
             yaws.end());
  const std::vector<double> tilts = samples(0.0, params.max_down_tilt, params.tilt_steps);

  for (double yaw : yaws) {
    // Jaws close horizontally, perpendicular to the approach.
    const double width = widthAlong(object, yaw + M_PI / 2);
    if (width + 2.0 * params.clearance > params.max_opening) continue;
    for (double tilt : tilts) {
      for (double fraction : params.height_fractions) {
        const double z = std::max(params.min_height, fraction * object.height());
        if (z > object.height()) continue;
        // z = approach (pitched down by tilt), y = closing direction, x = y × z points up, so a
        // camera mounted on tool0 +x rides above the gripper.
        const Eigen::Vector3d approach(std::cos(tilt) * std::cos(yaw), std::cos(tilt) * std::sin(yaw), -std::sin(tilt));
        const Eigen::Vector3d closing(std::sin(yaw), -std::cos(yaw), 0.0);
        GraspCandidate g;
        g.grasp_in_cabinet = Eigen::Isometry3d::Identity();
        g.grasp_in_cabinet.linear().col(0) = closing.cross(approach);
        g.grasp_in_cabinet.linear().col(1) = closing;
        g.grasp_in_cabinet.linear().col(2) = approach;
        g.grasp_in_cabinet.translation() = Eigen::Vector3d(object.pose.x, object.pose.y, z);
        g.width = width;
        g.approach_yaw = yaw;
        g.tilt = tilt;
        out.push_back(g);
      }
    }
  }
  return out;
}

}  // namespace retrieval_core
