// UR5e model: FK/IK round trip over random configurations, every IK solution valid, limits.
#include <gtest/gtest.h>

#include <cmath>

#include "retrieval_core/random.h"
#include "retrieval_core/scene_file.h"
#include "retrieval_core/ur5e_model.h"

using retrieval_core::JointVector;
using retrieval_core::kNumJoints;
using retrieval_core::Random;
using retrieval_core::UR5eModel;

namespace {

JointVector randomConfiguration(Random& rng, const UR5eModel& model) {
  JointVector q;
  for (int j = 0; j < kNumJoints; ++j) q[j] = rng.uniform(model.limits().lower[j], model.limits().upper[j]);
  return q;
}

double poseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::max((a.translation() - b.translation()).norm(), (a.linear() - b.linear()).cwiseAbs().maxCoeff());
}

// Largest joint difference modulo 2*pi.
double angularDistance(const JointVector& a, const JointVector& b) {
  double worst = 0.0;
  for (int j = 0; j < kNumJoints; ++j) worst = std::max(worst, std::abs(std::remainder(a[j] - b[j], 2.0 * M_PI)));
  return worst;
}

}  // namespace

TEST(UR5eKinematics, ForwardMatchesKnownPoses) {
  UR5eModel model;
  // All zeros: arm stretched along -x (a2, a3 negative), wrist offsets d4 along -y, d6 down.
  const Eigen::Isometry3d t = model.forward(JointVector::Zero());
  EXPECT_NEAR(t.translation().x(), UR5eModel::kA2 + UR5eModel::kA3, 1e-12);
  EXPECT_NEAR(t.translation().y(), -UR5eModel::kD4 - UR5eModel::kD6, 1e-12);
  EXPECT_NEAR(t.translation().z(), UR5eModel::kD1 - UR5eModel::kD5, 1e-12);
  const auto frames = model.frames(JointVector::Zero());
  EXPECT_TRUE(frames[0].isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(frames[6].isApprox(t));
}

TEST(UR5eKinematics, RoundTripOverRandomConfigurations) {
  UR5eModel model;
  Random rng(42);
  int found = 0, total_solutions = 0;
  const int trials = 1000;
  for (int i = 0; i < trials; ++i) {
    const JointVector q = randomConfiguration(rng, model);
    const Eigen::Isometry3d pose = model.forward(q);
    const auto solutions = model.inverse(pose, q);
    ASSERT_FALSE(solutions.empty()) << "trial " << i;
    EXPECT_LE(solutions.size(), 8u);
    bool has_q = false;
    for (const JointVector& s : solutions) {
      EXPECT_TRUE(model.withinLimits(s));
      EXPECT_LT(poseError(model.forward(s), pose), 1e-9) << "trial " << i;
      if (angularDistance(s, q) < 1e-6) has_q = true;
    }
    EXPECT_TRUE(has_q) << "trial " << i << " q = " << q.transpose();
    found += has_q;
    total_solutions += static_cast<int>(solutions.size());
  }
  EXPECT_EQ(found, trials);
  // Away from singularities a generic pose has 8 solutions.
  EXPECT_GT(total_solutions, 7 * trials);
}

TEST(UR5eKinematics, SeedSelectsRepresentativeInsideLimits) {
  UR5eModel model;
  Random rng(7);
  for (int i = 0; i < 200; ++i) {
    const JointVector q = randomConfiguration(rng, model);
    const auto solutions = model.inverse(model.forward(q), q);
    // The seed itself is one of the solutions (exactly, not modulo 2*pi).
    double best = 1e9;
    for (const JointVector& s : solutions) best = std::min(best, (s - q).cwiseAbs().maxCoeff());
    EXPECT_LT(best, 1e-6) << "trial " << i;
  }
}

TEST(UR5eKinematics, WristSingularityStillSolved) {
  UR5eModel model;
  JointVector q;
  q << 0.3, -1.2, 1.0, -0.5, 0.0, 0.7;  // q5 = 0: wrist 1 and wrist 3 axes aligned
  const Eigen::Isometry3d pose = model.forward(q);
  const auto solutions = model.inverse(pose, q);
  ASSERT_FALSE(solutions.empty());
  for (const JointVector& s : solutions) EXPECT_LT(poseError(model.forward(s), pose), 1e-9);
}

TEST(UR5eKinematics, UnreachableAndBadPosesGiveNoSolutions) {
  UR5eModel model;
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0.0, 0.3);
  EXPECT_TRUE(model.inverse(far).empty());
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = std::nan("");
  EXPECT_TRUE(model.inverse(bad).empty());
}

TEST(UR5eKinematics, LimitsFromDataSheet) {
  UR5eModel model;
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_DOUBLE_EQ(model.limits().lower[j], -2.0 * M_PI);
    EXPECT_DOUBLE_EQ(model.limits().upper[j], 2.0 * M_PI);
    EXPECT_DOUBLE_EQ(model.limits().max_velocity[j], M_PI);
  }
  JointVector q = JointVector::Zero();
  EXPECT_TRUE(model.withinLimits(q));
  q[3] = 6.3;
  EXPECT_FALSE(model.withinLimits(q));
  q[3] = std::nan("");
  EXPECT_FALSE(model.withinLimits(q));
  EXPECT_EQ(UR5eModel::jointNames()[0], "shoulder_pan_joint");
  EXPECT_EQ(UR5eModel::jointNames()[5], "wrist_3_joint");
}

TEST(UR5eKinematics, FixedLinksAndShapes) {
  UR5eModel model;
  EXPECT_NEAR(model.tool0ToGrasp().translation().z(), 0.15, 1e-12);
  const Eigen::Isometry3d& cam = model.tool0ToCamera();
  EXPECT_TRUE(cam.translation().isApprox(Eigen::Vector3d(0.11, 0.0, 0.08)));
  // Optical axis along tool0 z; camera_link x along tool0 z.
  EXPECT_TRUE(model.tool0ToCameraOptical().linear().col(2).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(cam.linear().col(0).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_NEAR(model.tool0ToCameraOptical().linear().determinant(), 1.0, 1e-12);
  const auto poses = model.shapePoses(JointVector::Zero());
  ASSERT_EQ(poses.size(), model.collisionShapes().size());
  for (const auto& s : model.collisionShapes()) {
    if (s.type == retrieval_core::LinkShape::Type::kCapsule) {
      EXPECT_GE(s.radius, 0.045);
      EXPECT_LE(s.radius, 0.065);
    }
  }
}

TEST(UR5eKinematics, HomeLooksIntoTheCabinetOpening) {
  UR5eModel model;
  const JointVector home = model.homeConfiguration();
  ASSERT_TRUE(model.withinLimits(home));
  const Eigen::Isometry3d optical = model.forward(home) * model.tool0ToCameraOptical();
  ASSERT_GT(optical.linear().col(2).x(), 0.5);  // looking forward
  EXPECT_LT(optical.linear().col(2).z(), 0.0);  // and down
  // Both cabinet sizes of the paper at the default mount (the smallest and the largest): the camera
  // stands in front of the opening, and its optical axis enters through the opening and meets the
  // floor inside the cabinet.
  for (const auto& size : {Eigen::Vector3d(0.5, 0.8, 0.40), Eigen::Vector3d(0.9, 1.2, 0.55)}) {
    retrieval_core::Cabinet c;
    c.depth = size.x(), c.width = size.y(), c.height = size.z();
    c = retrieval_core::defaultCabinetPlacement(c);
    const Eigen::Isometry3d in_cabinet = c.pose().inverse() * optical;
    const Eigen::Vector3d eye = in_cabinet.translation(), view = in_cabinet.linear().col(2);
    EXPECT_LT(eye.x(), 0.0) << "depth " << c.depth;
    const Eigen::Vector3d at_opening = eye + view * (-eye.x() / view.x());
    EXPECT_LT(std::abs(at_opening.y()), 0.5 * c.width) << "depth " << c.depth;
    EXPECT_GT(at_opening.z(), 0.0) << "depth " << c.depth;
    EXPECT_LT(at_opening.z(), c.height) << "depth " << c.depth;
    const Eigen::Vector3d on_floor = eye + view * (-eye.z() / view.z());
    EXPECT_GT(on_floor.x(), 0.0) << "depth " << c.depth;
    EXPECT_LT(on_floor.x(), c.depth) << "depth " << c.depth;
  }
  // Image upright: optical y (down) has a downward component, optical x is horizontal.
  EXPECT_LT(optical.linear().col(1).z(), -0.5);
  EXPECT_NEAR(optical.linear().col(0).z(), 0.0, 1e-9);
}

TEST(UR5eModel, JointsFromANamedListInAnyOrder) {
  std::vector<std::string> names(UR5eModel::jointNames().rbegin(), UR5eModel::jointNames().rend());
  names.push_back("gripper_finger_joint");  // other joints are ignored
  const std::vector<double> positions = {6, 5, 4, 3, 2, 1, 99};
  JointVector q;
  ASSERT_TRUE(UR5eModel::jointsFromNamed(names, positions, &q));
  for (int j = 0; j < kNumJoints; ++j) EXPECT_EQ(q[j], j + 1);
  EXPECT_FALSE(UR5eModel::jointsFromNamed(names, {1, 2, 3}, &q));  // sizes differ
  std::vector<double> nan = positions;
  nan[2] = std::nan("");
  EXPECT_FALSE(UR5eModel::jointsFromNamed(names, nan, &q));
  names[0] = "elbow";  // wrist_3_joint missing
  EXPECT_FALSE(UR5eModel::jointsFromNamed(names, positions, &q));
}
