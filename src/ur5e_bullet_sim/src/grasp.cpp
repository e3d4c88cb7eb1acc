// Grasp (attach an object rigidly to the grasp frame) and release (set it upright on the floor).
#include <cmath>
#include <sstream>

#include "bullet_world.h"

namespace ur5e_bullet_sim {

using retrieval_core::SceneObject;

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// Width of an upright object between jaws closing along the horizontal unit direction `dir` (base frame).
double widthAlong(const SceneObject& o, const Eigen::Isometry3d& object_in_base, const Eigen::Vector3d& dir) {
  if (o.shape == retrieval_core::ShapeType::kCylinder) return o.size.x();
  const Eigen::Vector3d local = object_in_base.linear().transpose() * dir;
  return o.size.x() * std::abs(local.x()) + o.size.y() * std::abs(local.y());
}

bool footprintInside(const SceneObject& o, const retrieval_core::Cabinet& c) {
  const double cy = std::cos(o.pose.yaw), sy = std::sin(o.pose.yaw);
  // Half extents of the footprint's axis-aligned bounding box (exact for boxes' corners and cylinders).
  const double hx = o.shape == retrieval_core::ShapeType::kCylinder
                        ? o.radius()
                        : 0.5 * (o.size.x() * std::abs(cy) + o.size.y() * std::abs(sy));
  const double hy = o.shape == retrieval_core::ShapeType::kCylinder
                        ? o.radius()
                        : 0.5 * (o.size.x() * std::abs(sy) + o.size.y() * std::abs(cy));
  return o.pose.x - hx >= 0.0 && o.pose.x + hx <= c.depth && std::abs(o.pose.y) + hy <= 0.5 * c.width &&
         o.height() <= c.height;
}

}  // namespace

GraspResult SimWorld::grasp(uint32_t label) {
  GraspResult result;
  if (held_ >= 0) {
    result.message = "already holding " + scene_.objects[held_].name;
    return result;
  }
  if (label == 0 || label > scene_.objects.size()) {
    result.message = "no object has label " + std::to_string(label);
    return result;
  }
  const size_t index = label - 1;
  const SceneObject& o = scene_.objects[index];
  const Eigen::Isometry3d object_in_base = primitives_[first_object_ + index].pose;  // centre
  const Eigen::Isometry3d grasp = arm_->graspPose(q_);
  const Eigen::Vector3d axis_up = object_in_base.linear().col(2);
  const Eigen::Vector3d offset = grasp.translation() - object_in_base.translation();
  const double along_axis = offset.dot(axis_up);
  const double off_axis = (offset - along_axis * axis_up).norm();
  Eigen::Vector3d closing = grasp.linear().col(1);
  closing -= closing.dot(axis_up) * axis_up;
  const std::string who = o.name + ": ";
  if (off_axis > kGraspTolerance) {
    result.message = who + "too far from the grasp frame (" + fmt(off_axis) + " m from its axis, at most " +
                     fmt(kGraspTolerance) + ")";
  } else if (std::abs(along_axis) > 0.5 * o.height()) {
    result.message = who + "not between the jaws: the grasp frame is " + fmt(along_axis) + " m from its mid-height (" +
                     (along_axis > 0 ? "above" : "below") + " the object)";
  } else if (closing.norm() < std::cos(M_PI / 4)) {
    result.message = who + "not between the jaws: they close along its axis, not across it";
  } else {
    const double width = widthAlong(o, object_in_base, closing.normalized());
    if (width > arm_->gripperMaxOpening()) {
      result.message = who + "too wide for the gripper (" + fmt(width) + " m between the jaws, opening " +
                       fmt(arm_->gripperMaxOpening()) + ")";
      return result;
    }
    held_ = static_cast<int>(index);
    grasp_to_object_ = grasp.inverse() * object_in_base;
    btCollisionObject* body = bullet_->bodies[first_object_ + index].get();
    bullet_->world.removeCollisionObject(body);
    bullet_->world.addCollisionObject(body, kHeldGroup, -1);
    result.ok = true;
    result.message = "holding " + o.name;
  }
  return result;
}

ReleaseResult SimWorld::release() {
  ReleaseResult result;
  if (held_ < 0) {
    result.message = "nothing is held";
    return result;
  }
  const SceneObject& held = scene_.objects[held_];  // its pose follows the gripper (updateHeld)
  result.name = held.name;
  result.pose = held.pose;
  if (!footprintInside(held, scene_.cabinet)) {
    result.message =
        held.name + " would not stand inside the cabinet at x=" + fmt(held.pose.x) + " y=" + fmt(held.pose.y);
    return result;
  }
  for (size_t i = 0; i < scene_.objects.size(); ++i) {
    if (static_cast<int>(i) == held_ || !retrieval_core::footprintsOverlap(held, scene_.objects[i])) continue;
    result.message =
        held.name + " would overlap " + scene_.objects[i].name + " at x=" + fmt(held.pose.x) + " y=" + fmt(held.pose.y);
    return result;
  }
  const size_t index = held_;
  held_ = -1;
  setObjectPrimitive(index);
  btCollisionObject* body = bullet_->bodies[first_object_ + index].get();
  bullet_->world.removeCollisionObject(body);
  bullet_->world.addCollisionObject(body, kObjectGroup, -1);
  result.ok = true;
  result.message = "placed " + result.name;
  return result;
}

}  // namespace ur5e_bullet_sim
