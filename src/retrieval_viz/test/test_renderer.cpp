// The OSMesa renderer: things land on the pixels the camera model projects them to, in their
// colours; an empty scene is background only; malformed markers are skipped with a reason.
#include <gtest/gtest.h>

#include <cmath>

#include "retrieval_ros/marker_builders.h"
#include "retrieval_viz/renderer.h"

using namespace retrieval_viz;
using retrieval_ros::MarkerData;
using retrieval_ros::MarkerType;

namespace {

const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

ViewCamera testCamera() {
  return ViewCamera::lookAt({-0.6, -0.5, 0.9}, {0.4, 0.1, 0.15}, Eigen::Vector3d::UnitZ(), 0.7, 320, 240);
}

bool reddish(const uint8_t* p) { return p[0] > 120 && p[1] < 40 && p[2] < 40; }

MarkerData cube(const Eigen::Isometry3d& pose, double size, const retrieval_ros::Rgba& colour) {
  MarkerData m;
  m.ns = "test";
  m.type = MarkerType::kCube;
  m.pose = pose;
  m.scale = Eigen::Vector3d::Constant(size);
  m.colour = colour;
  return m;
}

Image draw(const RenderScene& scene, const ViewCamera& camera, RenderOptions options = RenderOptions()) {
  Renderer renderer;
  Image image;
  std::string error;
  EXPECT_TRUE(renderer.render(scene, camera, options, &image, &error)) << error;
  return image;
}

}  // namespace

// A red cube marker at a known pose: its centre's pixel is red, every red pixel lies inside the
// box its projected corners span, and it covers most of that box's central part.
TEST(Renderer, KnownCubeLandsOnTheProjectedPixels) {
  const Eigen::Isometry3d pose = Eigen::Translation3d(0.5, 0.2, 0.1) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  RenderScene scene;
  ASSERT_EQ(addMarker(cube(pose, 0.2, {1.0f, 0.0f, 0.0f, 1.0f}), Eigen::Isometry3d::Identity(), &scene), "");
  const ViewCamera camera = testCamera();
  const Image image = draw(scene, camera);
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.height, 240);

  Eigen::Vector2d centre;
  ASSERT_TRUE(camera.project(pose.translation(), &centre));
  ASSERT_TRUE(centre.x() > 20 && centre.x() < 300 && centre.y() > 20 && centre.y() < 220) << centre.transpose();
  EXPECT_TRUE(reddish(image.pixel(static_cast<int>(centre.x()), static_cast<int>(centre.y()))));
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner = pose * (0.1 * Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1));
    Eigen::Vector2d px;
    ASSERT_TRUE(camera.project(corner, &px));
    lo = lo.cwiseMin(px);
    hi = hi.cwiseMax(px);
  }
  size_t inside = 0, outside = 0, core = 0, core_red = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool red = reddish(image.pixel(x, y));
      const bool in = x + 1 >= lo.x() && x <= hi.x() + 1 && y + 1 >= lo.y() && y <= hi.y() + 1;
      (in ? inside : outside) += red;
      // The middle third of the box around the projected centre is covered by the cube.
      if (std::abs(x + 0.5 - centre.x()) < (hi.x() - lo.x()) / 6 &&
          std::abs(y + 0.5 - centre.y()) < (hi.y() - lo.y()) / 6) {
        ++core;
        core_red += red;
      }
    }
  EXPECT_EQ(outside, 0u);
  EXPECT_GT(inside, 400u);
  EXPECT_EQ(core_red, core);
  // Lit, never tinted: the red is the material's, scaled.
  const uint8_t* p = image.pixel(static_cast<int>(centre.x()), static_cast<int>(centre.y()));
  EXPECT_EQ(p[1], 0);
  EXPECT_EQ(p[2], 0);
}

// Cubes of a CUBE_LIST with per-point colours, each where the camera puts it, batched and drawn
// the baseline way alike.
TEST(Renderer, CubeListPointsLandWhereProjectedInTheirColours) {
  MarkerData list =
      retrieval_ros::pointList("cells", 0, MarkerType::kCubeList, {{0.3, -0.1, 0.05}, {0.6, 0.3, 0.2}}, 0.06, {});
  list.colours = {{0.0f, 0.0f, 1.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 1.0f}};
  const Eigen::Isometry3d frame(Eigen::Translation3d(0.05, 0.0, 0.02));
  RenderScene scene;
  ASSERT_EQ(addMarker(list, frame, &scene), "");
  const ViewCamera camera = testCamera();
  RenderOptions immediate;
  immediate.immediate_batches = true;
  for (const Image& image : {draw(scene, camera), draw(scene, camera, immediate)}) {
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d px;
      ASSERT_TRUE(camera.project(frame * list.points[i], &px));
      const uint8_t* p = image.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
      EXPECT_EQ(p[0], 0) << i;
      EXPECT_GT(p[i == 0 ? 2 : 1], 120) << i;
      EXPECT_EQ(p[i == 0 ? 1 : 2], 0) << i;
    }
  }
}

TEST(Renderer, EmptySceneIsBackgroundOnly) {
  RenderOptions options;
  options.background = {0.2f, 0.4f, 0.6f, 1.0f};
  options.supersample = 2;
  const Image image = draw(RenderScene(), testCamera(), options);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.pixel(x, y);
      ASSERT_EQ(p[0], 51);
      ASSERT_EQ(p[1], 102);
      ASSERT_EQ(p[2], 153);
      ASSERT_EQ(p[3], 255);
    }
}

TEST(Renderer, MalformedMarkersAreSkippedWithAReasonAndTheRestIsDrawn) {
  RenderScene scene;
  MarkerData nan_pose = cube(Eigen::Isometry3d::Identity(), 0.1, {1, 0, 0, 1});
  nan_pose.pose.translation().y() = std::nan("");
  MarkerData zero_scale = cube(Eigen::Isometry3d::Identity(), 0.1, {1, 0, 0, 1});
  zero_scale.scale.z() = 0.0;
  MarkerData unknown = cube(Eigen::Isometry3d::Identity(), 0.1, {1, 0, 0, 1});
  unknown.type = static_cast<MarkerType>(42);
  MarkerData no_text = retrieval_ros::textMarker("t", 0, Eigen::Vector3d::Zero(), 0.02, "", {});
  for (const MarkerData* m : {&nan_pose, &zero_scale, &unknown, &no_text})
    EXPECT_NE(addMarker(*m, Eigen::Isometry3d::Identity(), &scene), "");
  EXPECT_TRUE(scene.solids.empty() && scene.batches.empty() && scene.labels.empty());
  // A frame whose pose is not finite spoils a good marker too.
  Eigen::Isometry3d bad_frame = Eigen::Isometry3d::Identity();
  bad_frame.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_NE(addMarker(cube(Eigen::Isometry3d::Identity(), 0.1, {1, 0, 0, 1}), bad_frame, &scene), "");
  const Image blank = draw(scene, testCamera());
  for (size_t i = 0; i < blank.rgba.size(); ++i) ASSERT_EQ(blank.rgba[i], 255);
  // A good marker beside them is drawn.
  const Eigen::Isometry3d pose(Eigen::Translation3d(0.5, 0.2, 0.1));
  ASSERT_EQ(addMarker(cube(pose, 0.2, {1, 0, 0, 1}), Eigen::Isometry3d::Identity(), &scene), "");
  const Image image = draw(scene, testCamera());
  Eigen::Vector2d px;
  ASSERT_TRUE(testCamera().project(pose.translation(), &px));
  EXPECT_TRUE(reddish(image.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()))));
}

// Translucent volumes blend over what stands behind them; an opaque one hides it.
TEST(Renderer, TranslucentVolumesShowWhatLiesBehind) {
  const ViewCamera camera = testCamera();
  const Eigen::Vector3d behind(0.6, 0.25, 0.1);
  const Eigen::Vector3d front =
      camera.optical_in_world.translation() + 0.6 * (behind - camera.optical_in_world.translation());
  RenderScene scene;
  addMarker(cube(Eigen::Isometry3d(Eigen::Translation3d(behind)), 0.15, {1, 0, 0, 1}), Eigen::Isometry3d::Identity(),
            &scene);
  addMarker(cube(Eigen::Isometry3d(Eigen::Translation3d(front)), 0.05, {0, 0, 1, 0.4f}), Eigen::Isometry3d::Identity(),
            &scene);
  Eigen::Vector2d px;
  ASSERT_TRUE(camera.project(front, &px));
  const Image image = draw(scene, camera);
  const uint8_t* p = image.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
  EXPECT_GT(p[0], 60);  // red shows through the blue
  EXPECT_GT(p[2], 60);
  scene.solids.back().colour.a = 1.0f;
  const Image opaque = draw(scene, camera);  // kept: a pixel pointer into a temporary would dangle
  const uint8_t* q = opaque.pixel(static_cast<int>(px.x()), static_cast<int>(px.y()));
  EXPECT_EQ(q[0], 0);
  EXPECT_GT(q[2], 120);
}

TEST(Renderer, LabelsAreWrittenAtTheirProjectedPosition) {
  RenderScene scene;
  const Eigen::Vector3d at(0.4, 0.1, 0.15);
  ASSERT_EQ(addMarker(retrieval_ros::textMarker("labels", 1, at, 0.03, "can_1", {1, 1, 1, 1}),
                      Eigen::Isometry3d::Identity(), &scene),
            "");
  const ViewCamera camera = testCamera();
  RenderOptions options;
  options.background = {0.5f, 0.5f, 0.5f, 1.0f};
  options.font = kFont;
  RenderStats stats;
  Renderer renderer;
  Image image;
  std::string error;
  ASSERT_TRUE(renderer.render(scene, camera, options, &image, &error, &stats)) << error;
  EXPECT_EQ(stats.labels, 1u);
  Eigen::Vector2d px;
  ASSERT_TRUE(camera.project(at, &px));
  size_t near = 0, far = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.pixel(x, y)[0] != 128) (std::abs(x - px.x()) < 40 && std::abs(y - px.y()) < 15 ? near : far)++;
  EXPECT_GT(near, 30u);
  EXPECT_EQ(far, 0u);
  options.font = "/no/such/font.ttf";
  EXPECT_FALSE(renderer.render(scene, camera, options, &image, &error));
  EXPECT_NE(error.find("font"), std::string::npos);
}

TEST(Renderer, NonsenseOptionsAreRefused) {
  Renderer renderer;
  Image image;
  std::string error;
  RenderOptions options;
  options.supersample = 9;
  EXPECT_FALSE(renderer.render(RenderScene(), testCamera(), options, &image, &error));
  EXPECT_NE(error.find("supersample"), std::string::npos);
  options.supersample = 1;
  options.background.g = 3.0f;
  EXPECT_FALSE(renderer.render(RenderScene(), testCamera(), options, &image, &error));
}
