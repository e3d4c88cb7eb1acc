// Pixel-by-pixel comparison of the fast camera with the stock rayTest loop (bench and tests), with
// each disagreement attributed using the true geometry: a hit is right when it lies on the surface
// of a primitive with its label.
#pragma once

#include <vector>

#include "retrieval_core/camera_model.h"
#include "ur5e_bullet_sim/depth_image.h"
#include "ur5e_bullet_sim/primitive.h"

namespace ur5e_bullet_sim {

// Distance (m) from a base-frame point to the surface of the primitive.
double surfaceDistance(const Primitive& primitive, const Eigen::Vector3d& p);
// ... to the nearest surface among the primitives with this label.
double surfaceDistance(const std::vector<Primitive>& primitives, uint32_t label, const Eigen::Vector3d& p);

struct ImageComparison {
  size_t pixels = 0;
  size_t label_mismatch = 0;      // label or hit/miss differs
  size_t depth_off = 0;           // same label, depths more than `tolerance` apart
  double max_depth_diff = 0.0;    // over pixels with the same label
  double fast_surface_err = 0.0;  // worst distance of a fast hit from a surface with its label
  // Attribution of label_mismatch + depth_off:
  size_t seam_ties = 0;          // labels differ, depths within tolerance (two surfaces meet there)
  size_t stock_missed = 0;       // the fast camera hit a true surface nearer than anything the stock loop saw
  size_t stock_off_surface = 0;  // the stock loop's nearer hit is off every surface with its label, or
                                 // its ray grazes past that solid without entering it (GJK tolerance)
  size_t unexplained = 0;        // none of these: the fast camera would be wrong
};

ImageComparison compareWithStock(const DepthImage& stock, const DepthImage& fast,
                                 const std::vector<Primitive>& primitives, const Eigen::Isometry3d& camera_in_base,
                                 const retrieval_core::CameraIntrinsics& k, double tolerance = 1e-3);

}  // namespace ur5e_bullet_sim
