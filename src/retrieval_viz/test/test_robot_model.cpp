// The URDF's primitives and its forward kinematics, against the kinematic model the URDF is
// generated from.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "retrieval_core/ur5e_model.h"
#include "retrieval_viz/renderer.h"

using namespace retrieval_viz;

namespace {

std::string urdf() {
  std::ifstream f(RETRIEVAL_URDF_PATH);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::map<std::string, double> named(const retrieval_core::JointVector& q) {
  std::map<std::string, double> joints;
  for (int j = 0; j < retrieval_core::kNumJoints; ++j) joints[retrieval_core::UR5eModel::jointNames()[j]] = q[j];
  return joints;
}

}  // namespace

TEST(RobotModel, PrimitivesAndMaterialsFromTheUrdf) {
  RobotModel visual, collision;
  std::string error;
  ASSERT_TRUE(RobotModel::fromUrdf(urdf(), false, &visual, &error)) << error;
  ASSERT_TRUE(RobotModel::fromUrdf(urdf(), true, &collision, &error)) << error;
  EXPECT_EQ(visual.root(), "world");
  EXPECT_EQ(visual.shapes().size(), collision.shapes().size());
  EXPECT_GT(visual.shapes().size(), 20u);
  EXPECT_EQ(visual.skippedMeshes(), 0u);
  size_t grey = 0, camera = 0;
  for (const auto& s : visual.shapes()) {
    grey += s.colour.r == 0.7f && s.colour.b == 0.75f;
    camera += s.link == "camera_link" && s.colour.b == 0.8f;
  }
  EXPECT_GT(grey, 10u);
  EXPECT_EQ(camera, 2u);
  EXPECT_FALSE(RobotModel::fromUrdf("<robot name='x'><link", false, &visual, &error));
  EXPECT_FALSE(error.empty());
}

TEST(RobotModel, ForwardKinematicsAgreesWithTheModelTheUrdfComesFrom) {
  RobotModel robot;
  std::string error;
  ASSERT_TRUE(RobotModel::fromUrdf(urdf(), false, &robot, &error)) << error;
  const retrieval_core::UR5eModel model;
  for (const retrieval_core::JointVector& q :
       {model.homeConfiguration(),
        retrieval_core::JointVector((retrieval_core::JointVector() << 0.3, -1.2, 1.5, -0.4, 1.1, 2.0).finished())}) {
    const auto poses = robot.linkPoses(named(q));
    ASSERT_TRUE(poses.count("tool0"));
    EXPECT_TRUE(poses.at("tool0").isApprox(model.forward(q), 1e-6));
    EXPECT_TRUE(poses.at("camera_depth_optical_frame").isApprox(model.forward(q) * model.tool0ToCameraOptical(), 1e-6));
  }
}

// The arm drawn at its home configuration: its grey where the forearm's middle projects.
TEST(RobotModel, TheArmIsDrawnWhereItsLinksAre) {
  RobotModel robot;
  std::string error;
  ASSERT_TRUE(RobotModel::fromUrdf(urdf(), false, &robot, &error)) << error;
  const auto poses = robot.linkPoses(named(retrieval_core::UR5eModel().homeConfiguration()));
  RenderScene scene;
  addRobot(robot, poses, &scene);
  const Eigen::Vector3d forearm = poses.at("forearm_link") * Eigen::Vector3d(-0.1961, 0, 0.007);
  const ViewCamera camera =
      ViewCamera::lookAt(forearm + Eigen::Vector3d(0.2, -1.2, 0.4), forearm, Eigen::Vector3d::UnitZ(), 0.9, 320, 240);
  Renderer renderer;
  Image image;
  ASSERT_TRUE(renderer.render(scene, camera, RenderOptions(), &image, &error)) << error;
  const uint8_t* p = image.pixel(160, 120);
  EXPECT_LT(p[0], 230);                                             // not the white background
  EXPECT_NEAR(p[0] / static_cast<double>(p[2]), 0.7 / 0.75, 0.03);  // the arm's grey, lit
  EXPECT_NEAR(p[1] / static_cast<double>(p[2]), 0.7 / 0.75, 0.03);
  std::vector<std::string> missing;
  RenderScene partial;
  addRobot(robot, {{"base_link", Eigen::Isometry3d::Identity()}}, &partial, &missing);
  EXPECT_FALSE(missing.empty());
  EXPECT_EQ(std::count(missing.begin(), missing.end(), "tool0"), 1);
}
