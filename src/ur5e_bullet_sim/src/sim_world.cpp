#include "ur5e_bullet_sim/sim_world.h"

#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

#include <cmath>
#include <stdexcept>

#include "bullet_world.h"
#include "retrieval_core/scene_file.h"
#include "ur5e_bullet_sim/ray_caster.h"

namespace ur5e_bullet_sim {

using retrieval_core::Cabinet;
using retrieval_core::JointVector;
using retrieval_core::Scene;
using retrieval_core::SceneObject;

btVector3 toBullet(const Eigen::Vector3d& p) {
  return btVector3(kBulletScale * p.x(), kBulletScale * p.y(), kBulletScale * p.z());
}

btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  const btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return btTransform(basis, toBullet(t.translation()));
}

std::unique_ptr<btCollisionShape> makeShape(const Primitive& p) {
  const btVector3 half = toBullet(p.half_extents);
  std::unique_ptr<btConvexInternalShape> shape;
  if (p.type == Primitive::Type::kBox)
    shape = std::make_unique<btBoxShape>(half);
  else
    shape = std::make_unique<btCylinderShapeZ>(half);
  // The default margin (0.04 units) rounds edges visibly; with less than 0.1 mm GJK ray casts start
  // to miss cylinders (measured in the bench). setMargin keeps the outer size.
  shape->setMargin(1e-4 * kBulletScale);
  return shape;
}

std::vector<Primitive> cabinetPrimitives(const Cabinet& c) {
  const double t = c.wall_thickness, d = c.depth, w = c.width, h = c.height;
  // name, min corner, max corner in the cabinet frame (inner box: x in [0, d], |y| <= w/2, z in [0, h]).
  struct Part {
    const char* name;
    Eigen::Vector3d lo, hi;
  };
  const Part parts[] = {
      {"cabinet_floor", {0, -w / 2 - t, -t}, {d + t, w / 2 + t, 0}},
      {"cabinet_top", {0, -w / 2 - t, h}, {d + t, w / 2 + t, h + t}},
      {"cabinet_back", {d, -w / 2 - t, 0}, {d + t, w / 2 + t, h}},
      {"cabinet_left_wall", {0, w / 2, 0}, {d, w / 2 + t, h}},
      {"cabinet_right_wall", {0, -w / 2 - t, 0}, {d, -w / 2, h}},
  };
  std::vector<Primitive> out;
  for (const auto& part : parts) {
    Primitive p;
    p.type = Primitive::Type::kBox;
    p.name = part.name;
    p.half_extents = 0.5 * (part.hi - part.lo);
    p.pose = c.pose() * Eigen::Translation3d(0.5 * (part.hi + part.lo));
    out.push_back(p);
  }
  return out;
}

namespace {

Primitive objectPrimitive(const Scene& scene, size_t index) {
  const SceneObject& o = scene.objects[index];
  Primitive p;
  p.name = o.name;
  p.label = static_cast<uint32_t>(Scene::labelOf(index));
  p.type = o.shape == retrieval_core::ShapeType::kBox ? Primitive::Type::kBox : Primitive::Type::kCylinder;
  p.half_extents = 0.5 * o.size;
  p.pose = scene.cabinet.pose() * o.poseInCabinet() * Eigen::Translation3d(0, 0, 0.5 * o.height());
  return p;
}

}  // namespace

SimWorld::SimWorld(const Scene& scene, std::shared_ptr<const ArmKinematics> arm)
    : scene_(scene), arm_(std::move(arm)), bullet_(std::make_unique<Bullet>()) {
  if (!arm_) throw std::invalid_argument("SimWorld: no arm model");
  retrieval_core::validateScene(scene_);
  primitives_ = cabinetPrimitives(scene_.cabinet);
  first_object_ = primitives_.size();
  for (size_t i = 0; i < scene_.objects.size(); ++i) primitives_.push_back(objectPrimitive(scene_, i));

  for (size_t i = 0; i < primitives_.size(); ++i) {
    bullet_->shapes.push_back(makeShape(primitives_[i]));
    auto body = std::make_unique<btCollisionObject>();
    body->setCollisionShape(bullet_->shapes.back().get());
    body->setWorldTransform(toBullet(primitives_[i].pose));
    body->setUserIndex(static_cast<int>(i));
    bullet_->world.addCollisionObject(body.get(), i < first_object_ ? kStaticGroup : kObjectGroup, -1);
    bullet_->bodies.push_back(std::move(body));
  }
  for (const auto& s : arm_->shapes()) {
    if (s.type == retrieval_core::LinkShape::Type::kCapsule)
      bullet_->link_shapes.push_back(
          std::make_unique<btCapsuleShapeZ>(kBulletScale * s.radius, kBulletScale * s.length));
    else
      bullet_->link_shapes.push_back(std::make_unique<btBoxShape>(toBullet(0.5 * s.box_size)));
    auto link = std::make_unique<btCollisionObject>();
    link->setCollisionShape(bullet_->link_shapes.back().get());
    bullet_->links.push_back(std::move(link));
  }
  q_ = arm_->home();
}

SimWorld::~SimWorld() = default;

void SimWorld::setJoints(const JointVector& q) {
  q_ = q;
  updateHeld();
}

void SimWorld::updateHeld() {
  if (held_ < 0) return;
  const size_t i = first_object_ + held_;
  primitives_[i].pose = arm_->graspPose(q_) * grasp_to_object_;
  bullet_->bodies[i]->setWorldTransform(toBullet(primitives_[i].pose));
  bullet_->world.updateSingleAabb(bullet_->bodies[i].get());
  const Eigen::Isometry3d in_cabinet = scene_.cabinet.pose().inverse() * primitives_[i].pose;
  auto& pose = scene_.objects[held_].pose;
  pose.x = in_cabinet.translation().x();
  pose.y = in_cabinet.translation().y();
  pose.yaw = std::atan2(in_cabinet.linear()(1, 0), in_cabinet.linear()(0, 0));
}

void SimWorld::setObjectPrimitive(size_t index) {
  const size_t i = first_object_ + index;
  primitives_[i] = objectPrimitive(scene_, index);
  bullet_->bodies[i]->setWorldTransform(toBullet(primitives_[i].pose));
  bullet_->world.updateSingleAabb(bullet_->bodies[i].get());
}

Scene SimWorld::scene() const { return scene_; }

DepthImage SimWorld::render(const retrieval_core::CameraIntrinsics& k, int threads) const {
  return castPrimitives(primitives_, arm_->cameraPose(q_), k, threads);
}

retrieval_core::LabelledCloud SimWorld::capture(const retrieval_core::CameraIntrinsics& k, int threads) const {
  DepthImage image = render(k, threads);
  if (noise_.any()) applyNoise(noise_, k, &noise_random_, &image);
  return toCloud(image, k, arm_->cameraPose(q_));
}

void SimWorld::setCameraNoise(const CameraNoise& noise) {
  const std::string error = validate(noise);
  if (!error.empty()) throw std::invalid_argument("camera noise: " + error);
  noise_ = noise;
  noise_random_ = retrieval_core::Random(noise.seed);
}

DepthImage rayTestImage(const btCollisionWorld& world, const Eigen::Isometry3d& camera,
                        const retrieval_core::CameraIntrinsics& k, const std::vector<uint32_t>& labels,
                        unsigned int ray_flags) {
  DepthImage image;
  image.width = k.width;
  image.height = k.height;
  image.depth.assign(static_cast<size_t>(k.width) * k.height, 0.0f);
  image.label.assign(image.depth.size(), 0);
  const btVector3 from = toBullet(camera.translation());
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const btVector3 to = toBullet(camera * (k.max_range * k.ray(u, v)));
      btCollisionWorld::ClosestRayResultCallback hit(from, to);
      hit.m_flags |= ray_flags;
      world.rayTest(from, to, hit);
      if (!hit.hasHit()) continue;
      const double depth = hit.m_closestHitFraction * k.max_range;
      if (depth < k.min_range) continue;
      const size_t i = static_cast<size_t>(v) * k.width + u;
      image.depth[i] = static_cast<float>(depth);
      image.label[i] = labels[hit.m_collisionObject->getUserIndex()];
    }
  return image;
}

DepthImage SimWorld::renderWithRayTest(const retrieval_core::CameraIntrinsics& k) const {
  std::vector<uint32_t> labels;
  for (const Primitive& p : primitives_) labels.push_back(p.label);
  // The GJK cast is closer to the true surface than the default subsimplex cast (bench).
  return rayTestImage(bullet_->world, arm_->cameraPose(q_), k, labels,
                      btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest);
}

}  // namespace ur5e_bullet_sim
