// The Bullet side of SimWorld (private to the library): the collision world holding the cabinet
// parts and the objects, and the arm's link shapes kept outside it (they are only ever queried).
#pragma once

#include <btBulletCollisionCommon.h>

#include <memory>
#include <vector>

#include "ur5e_bullet_sim/sim_world.h"

namespace ur5e_bullet_sim {

// Broadphase groups: the held object leaves kObject so that the gripper holding it is no collision.
enum : int { kStaticGroup = 1, kObjectGroup = 2, kHeldGroup = 4, kArmGroup = 8 };

// Bullet works in centimetres: its convex ray casts and GJK stop at fixed absolute tolerances
// (about 1e-3 units), which in metres are millimetre depth errors at grazing rays.
constexpr double kBulletScale = 100.0;
btVector3 toBullet(const Eigen::Vector3d& p_metres);
btTransform toBullet(const Eigen::Isometry3d& t);
std::unique_ptr<btCollisionShape> makeShape(const Primitive& p);

// The stock camera: one btCollisionWorld::rayTest (closest hit) per pixel, the ray's optical-axis
// component max_range so that fraction * max_range is the depth; `label_of(hit object)` labels it.
// `ray_flags` go to the callback (btTriangleRaycastCallback::kF_*).
DepthImage rayTestImage(const btCollisionWorld& world, const Eigen::Isometry3d& camera,
                        const retrieval_core::CameraIntrinsics& k, const std::vector<uint32_t>& labels,
                        unsigned int ray_flags = 0);

struct SimWorld::Bullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;   // parallel to SimWorld::primitives_
  std::vector<std::unique_ptr<btCollisionObject>> bodies;  // parallel to SimWorld::primitives_
  std::vector<std::unique_ptr<btCollisionShape>> link_shapes;
  std::vector<std::unique_ptr<btCollisionObject>> links;  // parallel to ArmKinematics::shapes()
  btCollisionObject held_probe;                           // the held object at a checked configuration

  ~Bullet() {
    for (auto& b : bodies) world.removeCollisionObject(b.get());
  }
};

}  // namespace ur5e_bullet_sim
