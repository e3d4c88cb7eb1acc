#include "retrieval_viz/view_camera.h"

#include <algorithm>
#include <cmath>

#include "retrieval_core/arm_clearance.h"

namespace retrieval_viz {

namespace {

constexpr double kDeg = M_PI / 180.0;

// The picture's framing: the cabinet's outer corners and a box round the robot's base and shoulder.
std::vector<Eigen::Vector3d> framedPoints(const retrieval_core::Cabinet& cabinet) {
  std::vector<Eigen::Vector3d> points;
  for (const auto& box : retrieval_core::cabinetWallBoxes(cabinet))
    for (int c = 0; c < 8; ++c)
      points.push_back(box.pose * Eigen::Vector3d((c & 1 ? 0.5 : -0.5) * box.size.x(),
                                                  (c & 2 ? 0.5 : -0.5) * box.size.y(),
                                                  (c & 4 ? 0.5 : -0.5) * box.size.z()));
  for (const double x : {-0.15, 0.15})
    for (const double y : {-0.15, 0.15})
      for (const double z : {0.0, 0.3}) points.emplace_back(x, y, z);
  return points;
}

// The nearest camera looking along -`direction` that shows every point within the central 1/margin
// of the picture, with the points' projected bounding box centred in it.
ViewCamera framing(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& direction,
                   const Eigen::Vector3d& up, const ViewOptions& o) {
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  Eigen::Vector3d centre = 0.5 * (lo + hi);
  const auto camera = [&](double distance) {
    return ViewCamera::lookAt(centre + distance * direction, centre, up, o.fov_y_deg * kDeg, o.width, o.height);
  };
  // The projected bounding box (pixels); false when a point lies behind the camera.
  const auto extent = [&](const ViewCamera& c, Eigen::Vector2d* min, Eigen::Vector2d* max) {
    *min = Eigen::Vector2d::Constant(1e18), *max = Eigen::Vector2d::Constant(-1e18);
    for (const auto& p : points) {
      Eigen::Vector2d px;
      if (!c.project(p, &px)) return false;
      *min = min->cwiseMin(px), *max = max->cwiseMax(px);
    }
    return true;
  };
  const auto fits = [&](double distance) {
    Eigen::Vector2d min, max;
    if (!extent(camera(distance), &min, &max)) return false;
    const Eigen::Vector2d half(0.5 * o.width, 0.5 * o.height);
    return ((min - half).cwiseAbs().array() * o.margin <= half.array()).all() &&
           ((max - half).cwiseAbs().array() * o.margin <= half.array()).all();
  };
  double distance = 0.5;
  for (int round = 0; round < 4; ++round) {
    double far = 0.5;
    while (!fits(far) && far < 100.0) far *= 2.0;
    double near = 0.0;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (near + far);
      (fits(mid) ? far : near) = mid;
    }
    distance = far;
    if (round == 3) break;
    // Move the aim point so that the box's centre comes to the picture's centre, then fit again.
    const ViewCamera c = camera(distance);
    Eigen::Vector2d min, max;
    if (!extent(c, &min, &max)) break;
    const Eigen::Vector2d off = 0.5 * (min + max) - Eigen::Vector2d(0.5 * o.width, 0.5 * o.height);
    const Eigen::Matrix3d r = c.optical_in_world.linear();
    centre += distance / c.focalPixels() * (off.x() * r.col(0) + off.y() * r.col(1));
  }
  return camera(distance);
}

}  // namespace

double ViewCamera::focalPixels() const { return 0.5 * height / std::tan(0.5 * fov_y); }

bool ViewCamera::project(const Eigen::Vector3d& p_world, Eigen::Vector2d* pixel, double* depth) const {
  const Eigen::Vector3d p = optical_in_world.inverse() * p_world;
  if (depth != nullptr) *depth = p.z();
  if (!(p.z() > near_clip)) return false;
  const double f = focalPixels();
  *pixel = Eigen::Vector2d(f * p.x() / p.z() + 0.5 * width, f * p.y() / p.z() + 0.5 * height);
  return true;
}

Eigen::Matrix4d ViewCamera::viewMatrix() const {
  const Eigen::Matrix4d optical_to_eye = Eigen::Vector4d(1, -1, -1, 1).asDiagonal();
  return optical_to_eye * optical_in_world.inverse().matrix();
}

Eigen::Matrix4d ViewCamera::projectionMatrix() const {
  const double f = 1.0 / std::tan(0.5 * fov_y), aspect = static_cast<double>(width) / height;
  const double n = near_clip, fa = far_clip;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (fa + n) / (n - fa);
  p(2, 3) = 2.0 * fa * n / (n - fa);
  p(3, 2) = -1.0;
  return p;
}

ViewCamera ViewCamera::lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up,
                              double fov_y, int width, int height) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(up).normalized();
  const Eigen::Vector3d y = z.cross(x);
  ViewCamera c;
  c.optical_in_world.linear() << x, y, z;
  c.optical_in_world.translation() = eye;
  c.width = width;
  c.height = height;
  c.fov_y = fov_y;
  return c;
}

bool parseViewPreset(const std::string& name, ViewPreset* preset) {
  static const ViewPreset presets[] = {ViewPreset::kFront, ViewPreset::kTop, ViewPreset::kCamera};
  for (size_t i = 0; i < viewPresetNames().size(); ++i)
    if (name == viewPresetNames()[i]) {
      *preset = presets[i];
      return true;
    }
  return false;
}

const std::vector<std::string>& viewPresetNames() {
  static const std::vector<std::string> names{"front", "top", "camera"};
  return names;
}

std::string ViewOptions::validate() const {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    return "width and height must be in [16, 8192] pixels";
  if (!(fov_y_deg > 5.0 && fov_y_deg < 150.0)) return "fov_y_deg must be in (5, 150)";
  if (!(front_elevation_deg > -80.0 && front_elevation_deg < 89.0)) return "front_elevation_deg must be in (-80, 89)";
  if (!std::isfinite(front_azimuth_deg)) return "front_azimuth_deg must be finite";
  if (!(margin >= 1.0 && margin < 10.0)) return "margin must be in [1, 10)";
  return "";
}

ViewCamera frontView(const retrieval_core::Cabinet& cabinet, const ViewOptions& o) {
  const double az = o.front_azimuth_deg * kDeg, el = o.front_elevation_deg * kDeg;
  const Eigen::Vector3d in_cabinet(-std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  return framing(framedPoints(cabinet), cabinet.pose().linear() * in_cabinet, Eigen::Vector3d::UnitZ(), o);
}

ViewCamera topView(const retrieval_core::Cabinet& cabinet, const ViewOptions& o) {
  return framing(framedPoints(cabinet), Eigen::Vector3d::UnitZ(), cabinet.pose().linear() * Eigen::Vector3d::UnitX(),
                 o);
}

ViewCamera cameraView(const Eigen::Isometry3d& optical_in_world, const retrieval_core::CameraIntrinsics& camera,
                      const ViewOptions& o) {
  ViewCamera c;
  c.optical_in_world = optical_in_world;
  c.width = o.width;
  c.height = o.height;
  c.fov_y = 2.0 * std::atan(0.5 * camera.height / camera.fy);
  return c;
}

}  // namespace retrieval_viz
