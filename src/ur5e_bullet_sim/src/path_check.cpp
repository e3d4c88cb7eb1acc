// Collision checks of arm configurations and joint paths against the cabinet and the objects.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bullet_world.h"

namespace ur5e_bullet_sim {

using retrieval_core::JointVector;

namespace {

// Keeps the deepest contact of one query object with the world.
struct DeepestContact : btCollisionWorld::ContactResultCallback {
  explicit DeepestContact(const btCollisionObject* self) : self(self) {
    m_collisionFilterGroup = kArmGroup;
    m_collisionFilterMask = kStaticGroup | kObjectGroup;
  }
  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                           const btCollisionObjectWrapper* w1, int, int) override {
    const btCollisionObject* other =
        w0->getCollisionObject() == self ? w1->getCollisionObject() : w0->getCollisionObject();
    const double d = -cp.getDistance() / kBulletScale;
    if (d > depth) depth = d, other_index = other->getUserIndex();
    return 0;
  }
  const btCollisionObject* self;
  double depth = 0.0;
  int other_index = -1;
};

}  // namespace

PathCheckReport SimWorld::checkConfiguration(const JointVector& q) const {
  PathCheckReport report;
  report.q = q;
  auto test = [&](btCollisionObject* query, const std::string& name) {
    DeepestContact contact(query);
    bullet_->world.contactTest(query, contact);
    if (contact.other_index < 0 || contact.depth <= kContactTolerance || contact.depth <= report.depth) return;
    report.ok = false;
    report.link = name;
    report.object = primitives_[contact.other_index].name;
    report.depth = contact.depth;
  };
  const auto poses = arm_->shapePoses(q);
  const auto& shapes = arm_->shapes();
  for (size_t i = 0; i < shapes.size(); ++i) {
    bullet_->links[i]->setWorldTransform(toBullet(poses[i]));
    test(bullet_->links[i].get(), shapes[i].link);
  }
  if (held_ >= 0) {
    btCollisionObject& probe = bullet_->held_probe;
    probe.setCollisionShape(bullet_->shapes[first_object_ + held_].get());
    probe.setWorldTransform(toBullet(arm_->graspPose(q) * grasp_to_object_));
    test(&probe, "held:" + scene_.objects[held_].name);
  }
  if (!report.ok) {
    std::ostringstream msg;
    msg << report.link << " collides with " << report.object << " (penetration " << report.depth << " m)";
    report.message = msg.str();
  }
  return report;
}

PathCheckReport SimWorld::checkPath(const retrieval_core::JointPath& path, double resolution) const {
  PathCheckReport report;
  if (path.empty() || !(resolution > 0.0)) {
    report.ok = false;
    report.message = path.empty() ? "empty path" : "resolution must be > 0";
    return report;
  }
  auto fail = [](PathCheckReport r, int waypoint) {
    r.waypoint = waypoint;
    r.message = "waypoint " + std::to_string(waypoint) + ": " + r.message;
    return r;
  };
  PathCheckReport first = checkConfiguration(path[0]);
  if (!first.ok) return fail(first, 0);
  for (size_t i = 1; i < path.size(); ++i) {
    const JointVector delta = path[i] - path[i - 1];
    // No point moves more than maxLeverArm * sum |dq| along the segment.
    const double travel = arm_->maxLeverArm() * delta.cwiseAbs().sum();
    const int steps = std::max(1, static_cast<int>(std::ceil(travel / resolution)));
    for (int s = 1; s <= steps; ++s) {
      PathCheckReport r =
          checkConfiguration(s == steps ? path[i] : JointVector(path[i - 1] + delta * (double(s) / steps)));
      if (!r.ok) return fail(r, static_cast<int>(i));
    }
  }
  return report;
}

}  // namespace ur5e_bullet_sim
