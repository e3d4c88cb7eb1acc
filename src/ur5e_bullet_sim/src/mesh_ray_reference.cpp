#include "ur5e_bullet_sim/mesh_ray_reference.h"

#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btTriangleMesh.h>
#include <btBulletCollisionCommon.h>

#include <cmath>

#include "bullet_world.h"

namespace ur5e_bullet_sim {

struct MeshRayReference::Bullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
  std::vector<std::unique_ptr<btTriangleMesh>> meshes;
  std::vector<std::unique_ptr<btBvhTriangleMeshShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> bodies;

  ~Bullet() {
    for (auto& b : bodies) world.removeCollisionObject(b.get());
  }
};

namespace {

// Triangles of the primitive in the base frame (Bullet units), outward facing.
std::unique_ptr<btTriangleMesh> triangulate(const Primitive& p, int segments) {
  auto mesh = std::make_unique<btTriangleMesh>();
  const auto at = [&](double x, double y, double z) { return toBullet(p.pose * Eigen::Vector3d(x, y, z)); };
  const Eigen::Vector3d& h = p.half_extents;
  const auto quad = [&](const btVector3& a, const btVector3& b, const btVector3& c, const btVector3& d) {
    mesh->addTriangle(a, b, c);
    mesh->addTriangle(a, c, d);
  };
  if (p.type == Primitive::Type::kBox) {
    btVector3 c[8];
    for (int i = 0; i < 8; ++i) c[i] = at(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
    quad(c[0], c[2], c[3], c[1]);  // -z
    quad(c[4], c[5], c[7], c[6]);  // +z
    quad(c[0], c[1], c[5], c[4]);  // -y
    quad(c[2], c[6], c[7], c[3]);  // +y
    quad(c[0], c[4], c[6], c[2]);  // -x
    quad(c[1], c[3], c[7], c[5]);  // +x
    return mesh;
  }
  // A prism whose edges' midpoints touch the true circle: its corners stand r / cos(pi / n) out.
  const double r = h.x() / std::cos(M_PI / segments);
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * M_PI * i / segments, a1 = 2 * M_PI * (i + 1) / segments;
    const double x0 = r * std::cos(a0), y0 = r * std::sin(a0), x1 = r * std::cos(a1), y1 = r * std::sin(a1);
    quad(at(x0, y0, -h.z()), at(x1, y1, -h.z()), at(x1, y1, h.z()), at(x0, y0, h.z()));
    mesh->addTriangle(at(0, 0, h.z()), at(x0, y0, h.z()), at(x1, y1, h.z()));
    mesh->addTriangle(at(0, 0, -h.z()), at(x1, y1, -h.z()), at(x0, y0, -h.z()));
  }
  return mesh;
}

}  // namespace

MeshRayReference::MeshRayReference(const std::vector<Primitive>& primitives, int cylinder_segments)
    : bullet_(std::make_unique<Bullet>()) {
  for (size_t i = 0; i < primitives.size(); ++i) {
    labels_.push_back(primitives[i].label);
    bullet_->meshes.push_back(triangulate(primitives[i], cylinder_segments));
    bullet_->shapes.push_back(std::make_unique<btBvhTriangleMeshShape>(bullet_->meshes.back().get(), true));
    auto body = std::make_unique<btCollisionObject>();
    body->setCollisionShape(bullet_->shapes.back().get());
    body->setUserIndex(static_cast<int>(i));
    bullet_->world.addCollisionObject(body.get());
    bullet_->bodies.push_back(std::move(body));
  }
  bullet_->world.updateAabbs();
}

MeshRayReference::~MeshRayReference() = default;

DepthImage MeshRayReference::render(const Eigen::Isometry3d& camera, const retrieval_core::CameraIntrinsics& k) const {
  return rayTestImage(bullet_->world, camera, k, labels_);
}

}  // namespace ur5e_bullet_sim
