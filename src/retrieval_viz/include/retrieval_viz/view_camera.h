// The renderer's camera: a pin-hole with square pixels and its principal point at the image
// centre, posed by its optical frame (z forward, x right, y down, as the wrist camera's). project()
// is what the OpenGL matrices below do, so a test can say where a point must land in a picture.
// The presets are the views of a retrieval: the paper's oblique front view (Fig. 3), the top view
// and the wrist camera's own view.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "retrieval_core/camera_model.h"
#include "retrieval_core/scene.h"

namespace retrieval_viz {

struct ViewCamera {
  Eigen::Isometry3d optical_in_world = Eigen::Isometry3d::Identity();
  int width = 1280, height = 720;
  double fov_y = 0.8;  // rad, vertical field of view
  double near_clip = 0.02, far_clip = 20.0;

  double focalPixels() const;  // fx = fy
  // Image coordinates of a world point (x right, y down; pixel (i, j) covers [i, i+1) x [j, j+1))
  // and its depth along the optical axis; false when it lies behind the near plane.
  bool project(const Eigen::Vector3d& p_world, Eigen::Vector2d* pixel, double* depth = nullptr) const;
  // Column-major OpenGL matrices: world -> eye (x right, y up, looking down -z), eye -> clip.
  Eigen::Matrix4d viewMatrix() const;
  Eigen::Matrix4d projectionMatrix() const;

  // Looking from `eye` at `target` with `up` as the image's up direction (any direction not along
  // the line of sight).
  static ViewCamera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up,
                           double fov_y, int width, int height);
};

enum class ViewPreset { kFront, kTop, kCamera };
bool parseViewPreset(const std::string& name, ViewPreset* preset);
const std::vector<std::string>& viewPresetNames();  // "front", "top", "camera"

struct ViewOptions {
  int width = 1280, height = 720;
  double fov_y_deg = 40.0;
  double front_azimuth_deg = -30.0;   // from straight in front of the opening, towards +y
  double front_elevation_deg = 55.0;  // above the horizontal
  double margin = 1.15;               // the framed box's size times this fills the picture
  std::string validate() const;       // "" when usable
};

// From in front of the cabinet, above and to one side, looking at the cabinet and the robot base
// (the world origin) in front of it; both fill the picture.
ViewCamera frontView(const retrieval_core::Cabinet& cabinet, const ViewOptions& options);
// Straight down onto the cabinet and the robot base, the cabinet's depth pointing up the picture.
ViewCamera topView(const retrieval_core::Cabinet& cabinet, const ViewOptions& options);
// Through the wrist camera (its optical frame in the world) with its field of view.
ViewCamera cameraView(const Eigen::Isometry3d& optical_in_world, const retrieval_core::CameraIntrinsics& camera,
                      const ViewOptions& options);

}  // namespace retrieval_viz
