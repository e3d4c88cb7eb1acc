// Primitive fitting of an object standing upright on the floor, from its visible points (cabinet
// frame): a vertical cylinder (circle fit to the side points) or a yawed box (smallest-area
// rectangle around the points seen from above), height from the highest point. Also how much of
// the fitted surface the points cover.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "retrieval_core/scene.h"

namespace octomap_fusion {

struct PrimitiveFit {
  retrieval_core::SceneObject model;  // shape, size, pose; name/cls left empty
  double residual = 0.0;              // RMS distance of the side points to the fitted side surface
  double prior_depth = 0.0;           // m of the box's footprint that come from BoxPrior, not from points
  bool valid = false;
};

// What a box fit may assume about the side of a box no view has seen. Seen from one face only, the
// points span no depth; a fitted footprint extent thinner than `min_extent` is then grown behind
// its visible face, away from every sensor that saw the points, to the face's width clamped to
// [min_extent, max_depth] (a square-footprint prior), and no farther than the last sample before
// one where `excluded` says the object cannot be (known-free space, outside the cabinet). When the
// sensors lie on both sides of the thin extent, it is seen to be thin and stays as fitted. More
// views replace the prior: points of a second face make the extent thick enough by themselves.
struct BoxPrior {
  std::vector<Eigen::Vector3f> sensors;  // cabinet-frame origins of the views that saw the points
  double min_extent = 0.02;              // m; thinner fitted extents get the prior (0 = never)
  double max_depth = 0.15;               // m; the most the prior adds up to
  // m; a map cell. `excluded` is sampled at half of it, a cell diagonal inside the face's sides, top
  // and the face itself, so that cells grazed by rays passing the object do not stop the prior.
  double cell = 0.01;
  std::function<bool(const Eigen::Vector3d&)> excluded;  // cabinet-frame point; empty = nothing excluded
};

PrimitiveFit fitCylinder(const std::vector<Eigen::Vector3f>& points);
PrimitiveFit fitBox(const std::vector<Eigen::Vector3f>& points, const BoxPrior* prior = nullptr);
// The given shape, or when none is given both, keeping the smaller residual. `prior` as in fitBox.
PrimitiveFit fitPrimitive(const std::vector<Eigen::Vector3f>& points,
                          std::optional<retrieval_core::ShapeType> shape = std::nullopt,
                          const BoxPrior* prior = nullptr);

// Share (0..1) of the model's visible surface (sides and top, in patches of about `patch` metres)
// that holds at least one of the points.
double seenFraction(const retrieval_core::SceneObject& model, const std::vector<Eigen::Vector3f>& points,
                    double patch = 0.02);

}  // namespace octomap_fusion
