#include "retrieval_core/gripper.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace retrieval_core {

namespace {

std::string mm(double metres) {
  std::ostringstream s;
  s << static_cast<int>(std::lround(1000.0 * metres)) << " mm";
  return s.str();
}

// Is the cabinet-frame point inside the upright object (footprint and height)?
bool inside(const SceneObject& o, const Eigen::Vector3d& p) {
  return p.z() >= 0.0 && p.z() <= o.height() && o.footprintContains(p.x(), p.y());
}

}  // namespace

double footprintWidthAlong(const SceneObject& o, double angle) {
  if (o.shape == ShapeType::kCylinder) return 2.0 * o.radius();
  const double rel = angle - o.pose.yaw;
  return o.size.x() * std::abs(std::cos(rel)) + o.size.y() * std::abs(std::sin(rel));
}

double narrowestFootprintWidth(const SceneObject& o) {
  if (o.shape == ShapeType::kCylinder) return 2.0 * o.radius();
  return std::min(o.size.x(), o.size.y());  // a box is narrowest across a pair of faces
}

JawVerdict jawsHold(const SceneObject& object, const Eigen::Isometry3d& grasp) {
  JawVerdict v;
  const Eigen::Vector3d closing = grasp.linear().col(1), approach = grasp.linear().col(2);
  if (std::abs(closing.z()) > Gripper2F85::kMaxClosingTilt) {
    v.why = "the jaws would close along its axis, not across it";
    return v;
  }
  v.width = footprintWidthAlong(object, std::atan2(closing.y(), closing.x()));
  // Length of the pads' centre line inside the object, sampled every millimetre.
  constexpr double kStep = 0.001;
  int in = 0;
  for (double s = -Gripper2F85::kPadBack; s <= Gripper2F85::kPadTip + 1e-9; s += kStep)
    in += inside(object, grasp.translation() + s * approach);
  v.contact = in * kStep;
  if (v.width > Gripper2F85::maxWidth() + 1e-9) {
    v.why = "too wide for the jaws (" + mm(v.width) + " between them; they close on at most " +
            mm(Gripper2F85::maxWidth()) + ")";
  } else if (v.contact < Gripper2F85::kMinContact) {
    v.why = "not between the jaws (the pads overlap it by " + mm(v.contact) + ", at least " +
            mm(Gripper2F85::kMinContact) + " needed)";
  } else {
    v.holds = true;
  }
  return v;
}

}  // namespace retrieval_core
