// The camera model and the OpenGL matrices agree; the presets frame what they promise.
#include <gtest/gtest.h>

#include "retrieval_core/arm_clearance.h"
#include "retrieval_viz/view_camera.h"

using namespace retrieval_viz;

namespace {

// Where OpenGL puts a point: clip = P * V * p, then the viewport with row 0 at the top.
Eigen::Vector2d glPixel(const ViewCamera& c, const Eigen::Vector3d& p) {
  const Eigen::Vector4d clip = c.projectionMatrix() * c.viewMatrix() * p.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1.0) * 0.5 * c.width, (1.0 - ndc.y()) * 0.5 * c.height};
}

retrieval_core::Cabinet cabinet() {
  retrieval_core::Cabinet c;
  c.x = 0.3, c.z = 0.05, c.yaw = 0.2;
  c.depth = 0.6, c.width = 0.9, c.height = 0.4;
  return c;
}

}  // namespace

TEST(ViewCamera, ProjectIsWhatTheGlMatricesDo) {
  const ViewCamera c = ViewCamera::lookAt({-0.5, 0.4, 1.0}, {0.5, 0.0, 0.2}, Eigen::Vector3d::UnitZ(), 0.8, 640, 360);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.5, 0.0, 0.2), Eigen::Vector3d(0.3, -0.2, 0.0), Eigen::Vector3d(0.9, 0.4, 0.5)}) {
    Eigen::Vector2d px;
    double depth = 0.0;
    ASSERT_TRUE(c.project(p, &px, &depth));
    EXPECT_GT(depth, 0.0);
    EXPECT_TRUE(px.isApprox(glPixel(c, p), 1e-9)) << px.transpose() << " vs " << glPixel(c, p).transpose();
  }
  Eigen::Vector2d centre;
  ASSERT_TRUE(c.project({0.5, 0.0, 0.2}, &centre));
  EXPECT_NEAR(centre.x(), 320.0, 1e-9);  // the target at the picture's centre
  EXPECT_NEAR(centre.y(), 180.0, 1e-9);
  // Up is up: a point above the target lands higher in the picture.
  Eigen::Vector2d above;
  ASSERT_TRUE(c.project({0.5, 0.0, 0.4}, &above));
  EXPECT_LT(above.y(), centre.y());
  Eigen::Vector2d px;
  EXPECT_FALSE(c.project({-1.5, 1.0, 1.5}, &px));  // behind the camera
}

TEST(ViewPresets, FrontAndTopViewsFrameTheCabinetAndTheRobotBase) {
  ViewOptions o;
  for (const ViewCamera& c : {frontView(cabinet(), o), topView(cabinet(), o)}) {
    EXPECT_EQ(c.width, 1280);
    for (const auto& box : retrieval_core::cabinetWallBoxes(cabinet())) {
      Eigen::Vector2d px;
      ASSERT_TRUE(c.project(box.pose.translation(), &px)) << box.name;
      EXPECT_TRUE(px.x() > 0 && px.x() < c.width && px.y() > 0 && px.y() < c.height) << box.name << px.transpose();
    }
    Eigen::Vector2d base;
    ASSERT_TRUE(c.project(Eigen::Vector3d::Zero(), &base));
    EXPECT_TRUE(base.x() > 0 && base.x() < c.width && base.y() > 0 && base.y() < c.height);
  }
  // The front view looks in through the opening from above; the top view straight down with the
  // cabinet's depth pointing up the picture.
  const ViewCamera front = frontView(cabinet(), o), top = topView(cabinet(), o);
  const double az = o.front_azimuth_deg * M_PI / 180, el = o.front_elevation_deg * M_PI / 180;
  const Eigen::Vector3d axis = cabinet().pose().linear() * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                                                           -std::cos(el) * std::sin(az), -std::sin(el));
  EXPECT_TRUE(front.optical_in_world.linear().col(2).isApprox(axis, 1e-9)) << front.optical_in_world.linear().col(2);
  EXPECT_GT(axis.dot(cabinet().pose().linear() * Eigen::Vector3d::UnitX()), 0.0);  // into the opening
  EXPECT_LT(axis.z(), -0.3);                                                       // from above
  // Over the robot's right shoulder: the camera stands on the cabinet's -y side.
  EXPECT_LT((cabinet().pose().inverse() * front.optical_in_world.translation()).y(), 0.0);
  EXPECT_NEAR(top.optical_in_world.linear().col(2).z(), -1.0, 1e-9);
  Eigen::Vector2d near, far;
  ASSERT_TRUE(top.project(cabinet().pose() * Eigen::Vector3d(0.0, 0.0, 0.0), &near));
  ASSERT_TRUE(top.project(cabinet().pose() * Eigen::Vector3d(0.6, 0.0, 0.0), &far));
  EXPECT_LT(far.y(), near.y());
}

TEST(ViewPresets, CameraViewHasTheWristCamerasFieldOfView) {
  const retrieval_core::CameraIntrinsics native = retrieval_core::CameraIntrinsics::wristCamera(1.0);
  const Eigen::Isometry3d optical =
      Eigen::Translation3d(0.1, 0.0, 0.5) * Eigen::AngleAxisd(2.0, Eigen::Vector3d::UnitX());
  ViewOptions o;
  const ViewCamera c = cameraView(optical, native, o);
  EXPECT_NEAR(c.focalPixels(), native.fy, 1e-6);  // 1280 x 720 with the sensor's 910 px focal length
  // A point on the sensor's pixel (1000, 200) lands on that pixel (up to the half-pixel centre offset).
  const Eigen::Vector3d p = optical * (0.7 * native.ray(1000.0, 200.0));
  Eigen::Vector2d px;
  ASSERT_TRUE(c.project(p, &px));
  EXPECT_NEAR(px.x(), 1000.5, 1e-6);
  EXPECT_NEAR(px.y(), 200.5, 1e-6);
  ViewPreset preset;
  EXPECT_TRUE(parseViewPreset("top", &preset));
  EXPECT_EQ(preset, ViewPreset::kTop);
  EXPECT_FALSE(parseViewPreset("side", &preset));
  o.width = 4;
  EXPECT_NE(o.validate(), "");
}
