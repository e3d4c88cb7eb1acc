// Grasp (attach an object rigidly to the grasp frame) and release (set it upright on the floor).
#include <cmath>
#include <sstream>

#include "bullet_world.h"
#include "retrieval_core/gripper.h"

namespace ur5e_bullet_sim {

using retrieval_core::SceneObject;

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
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
  // The project's one jaw rule (retrieval_core/gripper.h), on the true object and the arm's grasp frame.
  const Eigen::Isometry3d grasp_in_cabinet = scene_.cabinet.pose().inverse() * arm_->graspPose(q_);
  const retrieval_core::JawVerdict jaws = retrieval_core::jawsHold(o, grasp_in_cabinet);
  if (!jaws.holds) {
    result.message = o.name + ": " + jaws.why;
    if (jaws.contact <= 0.0) {  // nothing of it between the pads: say how far it is
      const Eigen::Vector3d centre = o.poseInCabinet() * Eigen::Vector3d(0.0, 0.0, 0.5 * o.height());
      const double d = (centre - grasp_in_cabinet.translation()).norm();
      result.message += "; too far: its centre is " + std::to_string(static_cast<int>(std::lround(d * 1000.0))) +
                        " mm from the grasp point";
    }
    return result;
  }
  const Eigen::Isometry3d object_in_base = primitives_[first_object_ + index].pose;  // centre
  held_ = static_cast<int>(index);
  grasp_to_object_ = arm_->graspPose(q_).inverse() * object_in_base;
  btCollisionObject* body = bullet_->bodies[first_object_ + index].get();
  bullet_->world.removeCollisionObject(body);
  bullet_->world.addCollisionObject(body, kHeldGroup, -1);
  result.ok = true;
  result.message = "holding " + o.name;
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
