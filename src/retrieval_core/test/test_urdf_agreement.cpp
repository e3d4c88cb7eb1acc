// urdf/ur5e_gripper_camera.urdf agrees with UR5eModel: KDL FK == core FK for tool0, grasp_link and
// the camera optical frame at 1000 random configurations; joints, limits and collision shapes match.
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <memory>

#include "retrieval_core/random.h"
#include "retrieval_core/ur5e_model.h"

using retrieval_core::JointVector;
using retrieval_core::kNumJoints;
using retrieval_core::LinkShape;
using retrieval_core::Random;
using retrieval_core::UR5eModel;

namespace {

Eigen::Isometry3d toEigen(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    t.translation()[r] = f.p[r];
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
  }
  return t;
}

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return t;
}

struct Errors {
  double translation = 0.0;
  double rotation = 0.0;
  void add(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    translation = std::max(translation, (a.translation() - b.translation()).norm());
    rotation = std::max(rotation, (a.linear() - b.linear()).cwiseAbs().maxCoeff());
  }
};

class UrdfAgreement : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(kdl_parser::treeFromFile(RETRIEVAL_URDF_PATH, tree_)) << RETRIEVAL_URDF_PATH;
    urdf_ = urdf::parseURDFFile(RETRIEVAL_URDF_PATH);
    ASSERT_TRUE(urdf_ != nullptr);
  }

  // base_link -> link through KDL; the chain's joints are the first joints of the arm.
  Eigen::Isometry3d kdlPose(const std::string& link, const JointVector& q) {
    KDL::Chain chain;
    EXPECT_TRUE(tree_.getChain("base_link", link, chain)) << link;
    KDL::JntArray joints(chain.getNrOfJoints());
    for (unsigned j = 0; j < chain.getNrOfJoints(); ++j) joints(j) = q[j];
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::Frame frame;
    EXPECT_GE(fk.JntToCart(joints, frame), 0);
    return toEigen(frame);
  }

  KDL::Tree tree_;
  urdf::ModelInterfaceSharedPtr urdf_;
  UR5eModel model_;
};

}  // namespace

TEST_F(UrdfAgreement, ForwardKinematicsAgree) {
  Random rng(2024);
  Errors tool0, grasp, optical;
  for (int i = 0; i < 1000; ++i) {
    JointVector q;
    for (int j = 0; j < kNumJoints; ++j) q[j] = rng.uniform(-2.0 * M_PI, 2.0 * M_PI);
    const Eigen::Isometry3d t = model_.forward(q);
    tool0.add(kdlPose("tool0", q), t);
    grasp.add(kdlPose("grasp_link", q), t * model_.tool0ToGrasp());
    optical.add(kdlPose("camera_depth_optical_frame", q), t * model_.tool0ToCameraOptical());
  }
  for (const Errors* e : {&tool0, &grasp, &optical}) {
    EXPECT_LT(e->translation, 1e-6);
    EXPECT_LT(e->rotation, 1e-6);
  }
  std::printf("max error: translation %.3g m, rotation %.3g (tool0 %.3g, grasp %.3g, optical %.3g m)\n",
              std::max({tool0.translation, grasp.translation, optical.translation}),
              std::max({tool0.rotation, grasp.rotation, optical.rotation}), tool0.translation, grasp.translation,
              optical.translation);
}

TEST_F(UrdfAgreement, JointsAndLimitsAgree) {
  EXPECT_EQ(urdf_->getRoot()->name, "world");
  for (int j = 0; j < kNumJoints; ++j) {
    const auto joint = urdf_->getJoint(UR5eModel::jointNames()[j]);
    ASSERT_TRUE(joint != nullptr) << UR5eModel::jointNames()[j];
    EXPECT_EQ(joint->type, urdf::Joint::REVOLUTE);
    ASSERT_TRUE(joint->limits != nullptr);
    EXPECT_NEAR(joint->limits->lower, model_.limits().lower[j], 1e-12);
    EXPECT_NEAR(joint->limits->upper, model_.limits().upper[j], 1e-12);
    EXPECT_NEAR(joint->limits->velocity, model_.limits().max_velocity[j], 1e-12);
  }
  for (const char* link : {"world", "base_link", "shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link",
                           "wrist_2_link", "wrist_3_link", "tool0", "grasp_link", "camera_link",
                           "camera_depth_optical_frame"}) {
    EXPECT_TRUE(urdf_->getLink(link) != nullptr) << link;
  }
}

// Every model shape is a collision element of its link at the same pose (capsule: its cylinder,
// plus one sphere per end), and the URDF has no other collision elements.
TEST_F(UrdfAgreement, CollisionShapesAgree) {
  Random rng(5);
  JointVector q;
  for (int j = 0; j < kNumJoints; ++j) q[j] = rng.uniform(-M_PI, M_PI);
  const auto poses = model_.shapePoses(q);
  size_t expected_elements = 0;
  for (size_t i = 0; i < model_.collisionShapes().size(); ++i) {
    const LinkShape& s = model_.collisionShapes()[i];
    const auto link = urdf_->getLink(s.link);
    ASSERT_TRUE(link != nullptr) << s.link;
    const Eigen::Isometry3d link_pose = kdlPose(s.link, q);
    expected_elements += s.type == LinkShape::Type::kCapsule ? 3 : 1;
    bool found = false;
    for (const auto& c : link->collision_array) {
      const Eigen::Isometry3d pose = link_pose * toEigen(c->origin);
      if ((pose.translation() - poses[i].translation()).norm() > 1e-6) continue;
      if (s.type == LinkShape::Type::kBox && c->geometry->type == urdf::Geometry::BOX) {
        const auto* b = static_cast<const urdf::Box*>(c->geometry.get());
        found = std::abs(b->dim.x - s.box_size.x()) < 1e-9 && std::abs(b->dim.y - s.box_size.y()) < 1e-9 &&
                std::abs(b->dim.z - s.box_size.z()) < 1e-9 && (pose.linear() - poses[i].linear()).norm() < 1e-6;
      } else if (s.type == LinkShape::Type::kCapsule && c->geometry->type == urdf::Geometry::CYLINDER) {
        const auto* cyl = static_cast<const urdf::Cylinder*>(c->geometry.get());
        found = std::abs(cyl->radius - s.radius) < 1e-9 && std::abs(cyl->length - s.length) < 1e-9 &&
                (pose.linear().col(2) - poses[i].linear().col(2)).norm() < 1e-6;
      }
      if (found) break;
    }
    EXPECT_TRUE(found) << "shape " << i << " on " << s.link;
  }
  size_t elements = 0;
  std::vector<urdf::LinkSharedPtr> links;
  urdf_->getLinks(links);
  for (const auto& l : links) elements += l->collision_array.size();
  EXPECT_EQ(elements, expected_elements);
}
