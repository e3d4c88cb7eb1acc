// Primitive fitting of an object standing upright on the floor, from its visible points (cabinet
// frame): a vertical cylinder (circle fit to the side points) or a yawed box (smallest-area
// rectangle around the points seen from above), height from the highest point. Also how much of
// the fitted surface the points cover.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "retrieval_core/scene.h"

namespace octomap_fusion {

struct PrimitiveFit {
  retrieval_core::SceneObject model;  // shape, size, pose; name/cls left empty
  double residual = 0.0;              // RMS distance of the side points to the fitted side surface
  bool valid = false;
};

PrimitiveFit fitCylinder(const std::vector<Eigen::Vector3f>& points);
PrimitiveFit fitBox(const std::vector<Eigen::Vector3f>& points);
// The given shape, or when none is given both, keeping the smaller residual.
PrimitiveFit fitPrimitive(const std::vector<Eigen::Vector3f>& points,
                          std::optional<retrieval_core::ShapeType> shape = std::nullopt);

// Share (0..1) of the model's visible surface (sides and top, in patches of about `patch` metres)
// that holds at least one of the points.
double seenFraction(const retrieval_core::SceneObject& model, const std::vector<Eigen::Vector3f>& points,
                    double patch = 0.02);

}  // namespace octomap_fusion
