// The depth + label camera: exact depths and labels, occlusion by walls, agreement with Bullet's rayTest.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_helpers.h"
#include "ur5e_bullet_sim/image_comparison.h"
#include "ur5e_bullet_sim/mesh_ray_reference.h"
#include "ur5e_bullet_sim/ray_caster.h"

using namespace ur5e_bullet_sim;
using retrieval_core::CameraIntrinsics;

TEST(RayPrimitive, BoxEntryAndMiss) {
  const Eigen::Vector3d half(0.1, 0.2, 0.3);
  EXPECT_NEAR(intersectBox(half, {-1, 0, 0}, {1, 0, 0}), 0.9, 1e-12);
  EXPECT_NEAR(intersectBox(half, {0, 0, 2}, {0, 0, -2}), 0.85, 1e-12);  // t scales with |d|
  EXPECT_LT(intersectBox(half, {-1, 0.25, 0}, {1, 0, 0}), 0.0);         // passes beside
  EXPECT_LT(intersectBox(half, {-1, 0, 0}, {-1, 0, 0}), 0.0);           // points away
  EXPECT_LT(intersectBox(half, {0, 0, 0}, {1, 0, 0}), 0.0);             // starts inside
}

TEST(RayPrimitive, CylinderSideCapsAndMiss) {
  EXPECT_NEAR(intersectCylinder(0.05, 0.1, {-1, 0, 0}, {1, 0, 0}), 0.95, 1e-12);
  EXPECT_NEAR(intersectCylinder(0.05, 0.1, {0.03, 0, 1}, {0, 0, -1}), 0.9, 1e-12);   // top cap
  EXPECT_NEAR(intersectCylinder(0.05, 0.1, {0.0, 0, -0.5}, {0, 0, 1}), 0.4, 1e-12);  // bottom cap
  EXPECT_LT(intersectCylinder(0.05, 0.1, {-1, 0.051, 0}, {1, 0, 0}), 0.0);
  EXPECT_LT(intersectCylinder(0.05, 0.1, {-1, 0, 0.11}, {1, 0, 0}), 0.0);
  // Diagonal through the rim region: enters the side below the top.
  const double t = intersectCylinder(0.05, 0.1, {-1, 0, 0.05}, {1, 0, 0.01});
  EXPECT_NEAR(t, 0.95, 1e-12);
}

TEST(Camera, BoxAtKnownDistanceHasExactDepthAndLabel) {
  auto s = smallScene();
  s.objects[0].pose.y = 0.25;                                             // out of the way
  addBox(s, "wall_box_2", "cracker_box", {0.10, 0.10, 0.20}, 0.40, 0.0);  // front face at cabinet x = 0.35
  auto world = makeWorld(s);
  world->setJoints(lookFrom(inCabinet(s, 0.10, 0.0, 0.10), inCabinet(s, 1.0, 0.0, 0.10)));
  const auto k = CameraIntrinsics::wristCamera(0.25);
  const DepthImage image = world->render(k);
  const size_t centre = static_cast<size_t>(90) * k.width + 160;
  EXPECT_NEAR(image.depth[centre], 0.25, 1e-6);
  EXPECT_EQ(image.label[centre], 3u);

  const auto cloud = world->capture(k);
  ASSERT_EQ(cloud.points.size(), cloud.labels.size());
  EXPECT_TRUE(cloud.sensor_in_base.isApprox(world->arm().cameraPose(world->joints()), 1e-12));
  int on_face = 0;
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    if (cloud.labels[i] != 3u) continue;
    ++on_face;
    EXPECT_NEAR(cloud.points[i].z(), 0.25, 1e-5);
    EXPECT_LE(std::abs(cloud.points[i].x()), 0.05 + 1e-5);
  }
  // The face (0.1 m wide at 0.25 m) spans 0.1 / 0.25 * 227.5 = 91 columns over all 180 rows.
  EXPECT_NEAR(on_face, 91 * 180, 2 * 180);
}

TEST(Camera, NothingBehindAWallIsSeen) {
  const auto s = smallScene();
  auto world = makeWorld(s);
  const auto k = CameraIntrinsics::wristCamera(0.25);
  // Outside the right wall (cabinet -y), looking at the objects through it.
  world->setJoints(lookFrom(inCabinet(s, 0.30, -0.70, 0.10), inCabinet(s, 0.30, 0.0, 0.10)));
  const auto side = world->capture(k);
  ASSERT_GT(side.points.size(), 1000u);
  for (uint32_t l : side.labels) EXPECT_EQ(l, 0u);
  // Behind the back wall, looking in.
  world->setJoints(lookFrom(inCabinet(s, 1.0, 0.0, 0.10), inCabinet(s, 0.30, 0.0, 0.05)));
  const auto back = world->capture(k);
  ASSERT_GT(back.points.size(), 1000u);
  for (uint32_t l : back.labels) EXPECT_EQ(l, 0u);
  // From the opening the same objects are seen.
  world->setJoints(lookFrom(inCabinet(s, -0.10, 0.0, 0.30), inCabinet(s, 0.30, -0.1, 0.05)));
  const auto front = world->capture(k);
  int labelled = 0;
  for (uint32_t l : front.labels) labelled += l != 0;
  EXPECT_GT(labelled, 500);
}

TEST(Camera, AgreesWithTheBulletRayTestLoop) {
  const auto s = clutteredLargeScene();
  auto world = makeWorld(s);
  world->setJoints(lookFrom(inCabinet(s, -0.10, 0.0, 0.44), inCabinet(s, 0.40, 0.0, 0.10)));
  const auto k = CameraIntrinsics::wristCamera(0.25);
  const DepthImage stock = world->renderWithRayTest(k);
  const DepthImage fast = world->render(k, 2);
  const DepthImage single = world->render(k, 1);
  EXPECT_EQ(fast.depth, single.depth);  // the thread count never changes the image
  EXPECT_EQ(fast.label, single.label);
  const ImageComparison c =
      compareWithStock(stock, fast, world->primitives(), world->arm().cameraPose(world->joints()), k);
  // Bullet's GJK ray cast misses or grazes a few cylinder silhouette pixels; every disagreement must
  // be one of those (or a tie where two surfaces meet), never a surface the analytic camera missed.
  EXPECT_EQ(c.unexplained, 0u);
  EXPECT_LE(c.label_mismatch + c.depth_off, c.pixels / 1000);
  EXPECT_LT(c.fast_surface_err, 1e-6);
}

// Against rayTest on the same solids as triangle meshes, where Bullet's ray-triangle test is exact:
// the same depth everywhere, and a label differs only where the mesh's ray grazes a silhouette edge
// within Bullet's triangle edge tolerance (1e-4 of the triangle's size, under 0.05 mm here).
TEST(Camera, AgreesWithTheRayTestLoopOnTriangleMeshes) {
  const auto s = clutteredLargeScene();
  auto world = makeWorld(s);
  world->setJoints(lookFrom(inCabinet(s, -0.10, 0.0, 0.44), inCabinet(s, 0.40, 0.0, 0.10)));
  const auto k = CameraIntrinsics::wristCamera(0.25);
  const Eigen::Isometry3d camera = world->arm().cameraPose(world->joints());
  const DepthImage mesh = MeshRayReference(world->primitives()).render(camera, k);
  const DepthImage fast = world->render(k, 2);
  const ImageComparison c = compareWithStock(mesh, fast, world->primitives(), camera, k);
  EXPECT_EQ(c.depth_off, 0u);  // the tolerance: 1 mm
  EXPECT_LT(c.max_depth_diff, 1e-4);  // grazing hits within the edge tolerance reach a few 0.01 mm
  EXPECT_EQ(c.unexplained, 0u);
  EXPECT_LE(c.label_mismatch, c.pixels / 5000);
  size_t grazes = 0;
  for (size_t i = 0; i < mesh.depth.size(); ++i) {
    if (mesh.label[i] == fast.label[i] && (mesh.depth[i] > 0) == (fast.depth[i] > 0)) continue;
    ASSERT_GT(mesh.depth[i], 0.0f) << "pixel " << i << ": the mesh loop missed a surface";
    const int u = static_cast<int>(i) % k.width, v = static_cast<int>(i) / k.width;
    const Eigen::Vector3d hit = camera * (double(mesh.depth[i]) * k.ray(u, v));
    EXPECT_LT(surfaceDistance(world->primitives(), mesh.label[i], hit), 5e-5) << "pixel " << i;
    ++grazes;
  }
  EXPECT_EQ(grazes, c.label_mismatch);
}

TEST(Camera, ComparisonCatchesAWrongImage) {
  const auto s = clutteredLargeScene();
  auto world = makeWorld(s);
  world->setJoints(lookFrom(inCabinet(s, -0.10, 0.0, 0.44), inCabinet(s, 0.40, 0.0, 0.10)));
  const auto k = CameraIntrinsics::wristCamera(0.25);
  const DepthImage truth = world->render(k);
  DepthImage wrong = truth;
  for (size_t i = 0; i < wrong.depth.size(); i += 97) wrong.depth[i] = 0.0f;  // missed surfaces
  const ImageComparison c =
      compareWithStock(truth, wrong, world->primitives(), world->arm().cameraPose(world->joints()), k);
  EXPECT_EQ(c.unexplained, (wrong.depth.size() + 96) / 97);
}

TEST(Camera, SeesAHeldObjectWhereTheGripperTookIt) {
  const auto s = smallScene();
  auto world = makeWorld(s);
  world->setJoints(graspAt(inCabinet(s, 0.30, 0.0, 0.05)));
  ASSERT_TRUE(world->grasp(1).ok);
  world->setJoints(graspAt(inCabinet(s, 0.30, 0.15, 0.25)));  // lifted and moved left
  const Eigen::Isometry3d eye = FloatingArm::lookAt(inCabinet(s, -0.2, 0.15, 0.25), inCabinet(s, 0.30, 0.15, 0.25));
  // Render from an independent viewpoint: the held can is straight ahead, in front of the back wall.
  const auto image = castPrimitives(world->primitives(), eye, CameraIntrinsics::wristCamera(0.25));
  const size_t centre = static_cast<size_t>(90) * image.width + 160;
  EXPECT_EQ(image.label[centre], 1u);
  EXPECT_NEAR(image.depth[centre], 0.5 - 0.034, 1e-4);
}
