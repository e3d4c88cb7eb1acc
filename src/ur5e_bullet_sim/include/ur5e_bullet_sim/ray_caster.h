// The fast camera: intersects every pixel's ray analytically with a handful of primitives (slab test
// for boxes, quadratic + caps for cylinders). Per primitive it precomputes the ray origin and the
// pixel-to-direction map in the primitive's frame, the image rectangle its bounding box projects to
// and its nearest depth; pixels test only the primitives whose rectangle holds them, nearest first,
// stopping once a hit is nearer than the next primitive can be. Rows are split over threads
// (every pixel is independent, so the image is the same for any thread count).
#pragma once

#include <vector>

#include "retrieval_core/camera_model.h"
#include "ur5e_bullet_sim/depth_image.h"
#include "ur5e_bullet_sim/primitive.h"

namespace ur5e_bullet_sim {

DepthImage castPrimitives(const std::vector<Primitive>& primitives, const Eigen::Isometry3d& camera_in_base,
                          const retrieval_core::CameraIntrinsics& k, int threads = 2);

// Ray parameter t > 0 of the first entry of the ray o + t d into the primitive (o, d in its frame),
// or a negative value for a miss.
double intersectBox(const Eigen::Vector3d& half, const Eigen::Vector3d& o, const Eigen::Vector3d& d);
double intersectCylinder(double radius, double half_height, const Eigen::Vector3d& o, const Eigen::Vector3d& d);

}  // namespace ur5e_bullet_sim
