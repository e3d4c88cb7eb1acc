// A second stock baseline for the camera: plain btCollisionWorld::rayTest calls, one per pixel, on
// the same primitives as triangle meshes (btBvhTriangleMeshShape). Bullet's ray-triangle test is
// exact to float precision, unlike its GJK convex cast on btBoxShape / btCylinderShape (which misses
// or grazes a few silhouette pixels), so this loop should agree with the analytic camera on every
// pixel. Cylinders are prisms circumscribing the true surface, fine enough to be within 1e-6 m of
// it. Bench and tests only.
#pragma once

#include <memory>
#include <vector>

#include "retrieval_core/camera_model.h"
#include "ur5e_bullet_sim/depth_image.h"
#include "ur5e_bullet_sim/primitive.h"

namespace ur5e_bullet_sim {

class MeshRayReference {
 public:
  explicit MeshRayReference(const std::vector<Primitive>& primitives, int cylinder_segments = 2048);
  ~MeshRayReference();
  MeshRayReference(const MeshRayReference&) = delete;
  MeshRayReference& operator=(const MeshRayReference&) = delete;

  // Same image geometry as SimWorld::render: depth along the optical axis, labels of the primitives.
  DepthImage render(const Eigen::Isometry3d& camera_in_base, const retrieval_core::CameraIntrinsics& k) const;

 private:
  struct Bullet;
  std::vector<uint32_t> labels_;
  std::unique_ptr<Bullet> bullet_;
};

}  // namespace ur5e_bullet_sim
