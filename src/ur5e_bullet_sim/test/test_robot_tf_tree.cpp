// RobotTfTree on the project's URDF: the chain of its transforms from the root to tool0, grasp_link
// and the camera optical frame equals UR5eModel's FK (what the simulator moves and captures from) at
// 500 random configurations; bad descriptions and missing joints are refused with the cause named.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "retrieval_core/random.h"
#include "retrieval_core/ur5e_model.h"
#include "ur5e_bullet_sim/robot_tf_tree.h"

using retrieval_core::JointVector;
using retrieval_core::UR5eModel;
using ur5e_bullet_sim::LinkTransform;
using ur5e_bullet_sim::RobotTfTree;

namespace {

std::string readUrdf() {
  std::ifstream in(SIM_URDF_PATH);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// root -> frame through the tree's fixed and moving transforms.
Eigen::Isometry3d chain(const RobotTfTree& tree, const std::vector<LinkTransform>& moving, std::string frame) {
  std::map<std::string, LinkTransform> by_child;
  for (const LinkTransform& t : tree.fixedTransforms()) by_child[t.child] = t;
  for (const LinkTransform& t : moving) by_child[t.child] = t;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  while (frame != tree.root()) {
    const auto it = by_child.find(frame);
    EXPECT_NE(it, by_child.end()) << frame << " is not connected to the root";
    if (it == by_child.end()) break;
    pose = it->second.transform * pose;
    frame = it->second.parent;
  }
  return pose;
}

std::vector<std::string> armJoints() {
  const auto& names = UR5eModel::jointNames();
  return {names.begin(), names.end()};
}

}  // namespace

TEST(RobotTfTree, ChainMatchesTheModelsForwardKinematics) {
  const RobotTfTree tree(readUrdf());
  EXPECT_EQ(tree.root(), "world");
  EXPECT_EQ(tree.movingJoints().size(), 6u);
  EXPECT_TRUE(tree.movingChild("shoulder_link"));
  EXPECT_TRUE(tree.movingChild("wrist_3_link"));
  EXPECT_FALSE(tree.movingChild("tool0"));  // fixed to wrist_3_link
  const UR5eModel model;
  retrieval_core::Random rng(14);
  double worst = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    JointVector q;
    for (int j = 0; j < retrieval_core::kNumJoints; ++j) q[j] = rng.uniform(-M_PI, M_PI);
    std::vector<LinkTransform> moving;
    std::string error;
    ASSERT_TRUE(tree.movingTransforms(armJoints(), {q.data(), q.data() + q.size()}, &moving, &error)) << error;
    const Eigen::Isometry3d tool0 = model.forward(q);  // world == base_link
    const std::pair<const char*, Eigen::Isometry3d> expected[] = {
        {"tool0", tool0},
        {"grasp_link", tool0 * model.tool0ToGrasp()},
        {"camera_depth_optical_frame", tool0 * model.tool0ToCameraOptical()}};
    for (const auto& [frame, pose] : expected) {
      const Eigen::Isometry3d got = chain(tree, moving, frame);
      worst = std::max(worst, (got.translation() - pose.translation()).norm());
      worst = std::max(worst, (got.linear() - pose.linear()).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(RobotTfTree, MissingOrNonFiniteJointIsNamed) {
  const RobotTfTree tree(readUrdf());
  std::vector<LinkTransform> moving;
  std::string error;
  std::vector<std::string> names = armJoints();
  names.pop_back();  // no wrist_3_joint
  EXPECT_FALSE(tree.movingTransforms(names, std::vector<double>(5, 0.0), &moving, &error));
  EXPECT_NE(error.find("wrist_3_joint"), std::string::npos) << error;
  std::vector<double> q(6, 0.0);
  q[1] = std::nan("");
  EXPECT_FALSE(tree.movingTransforms(armJoints(), q, &moving, &error));
  EXPECT_NE(error.find("shoulder_lift_joint"), std::string::npos) << error;
}

TEST(RobotTfTree, NonUrdfIsRefused) {
  EXPECT_THROW(RobotTfTree("<robot name='x'><link name='a'/><joint name='j' type='floating'><parent link='a'/>"
                           "<child link='b'/></joint><link name='b'/></robot>"),
               std::invalid_argument);
  EXPECT_THROW(RobotTfTree("not xml at all"), std::invalid_argument);
  EXPECT_THROW(RobotTfTree(""), std::invalid_argument);
}
