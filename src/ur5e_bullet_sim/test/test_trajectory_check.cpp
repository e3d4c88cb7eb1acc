// Trajectory goal validation (what the driver rejects before moving) and interpolation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "retrieval_core/ur5e_model.h"
#include "ur5e_bullet_sim/trajectory_check.h"

using namespace ur5e_bullet_sim;
using retrieval_core::JointVector;
using retrieval_core::UR5eModel;

namespace {

std::vector<std::string> names() {
  const auto& n = UR5eModel::jointNames();
  return {n.begin(), n.end()};
}

TrajectoryPointIn point(double t, const JointVector& q) {
  TrajectoryPointIn p;
  p.time = t;
  p.positions.assign(q.data(), q.data() + q.size());
  return p;
}

struct TrajectoryCheckTest : ::testing::Test {
  UR5eModel model;
  JointVector q0 = model.homeConfiguration();
  TrajectoryCheck check(const std::vector<TrajectoryPointIn>& pts, std::vector<std::string> n = names()) {
    return checkTrajectory(n, pts, q0, model.limits());
  }
  void expectRejected(const TrajectoryCheck& c, int code, const std::string& part) {
    EXPECT_EQ(c.error_code, code) << c.message;
    EXPECT_NE(c.message.find(part), std::string::npos) << c.message;
  }
};

}  // namespace

TEST_F(TrajectoryCheckTest, AcceptsAndReordersJoints) {
  JointVector q1 = q0;
  q1[0] += 0.2;
  q1[5] -= 0.3;
  auto n = names();
  std::swap(n[0], n[5]);
  TrajectoryPointIn p = point(1.0, q1);
  std::swap(p.positions[0], p.positions[5]);
  const auto c = check({p}, n);
  ASSERT_TRUE(c.ok()) << c.message;
  ASSERT_EQ(c.path.points.size(), 2u);  // current state prepended at t = 0
  EXPECT_TRUE(c.path.points[0].isApprox(q0));
  EXPECT_TRUE(c.path.points[1].isApprox(q1));
  EXPECT_TRUE(interpolate(c.path, 0.5).isApprox(0.5 * (q0 + q1)));
  EXPECT_TRUE(interpolate(c.path, 5.0).isApprox(q1));
  EXPECT_TRUE(interpolate(c.path, -1.0).isApprox(q0));
}

TEST_F(TrajectoryCheckTest, RejectsBadJointNames) {
  auto n = names();
  n[2] = "elbow";
  expectRejected(check({point(1.0, q0)}, n), kInvalidJoints, "unknown joint 'elbow'");
  n = names();
  n.pop_back();
  TrajectoryPointIn p = point(1.0, q0);
  p.positions.pop_back();
  expectRejected(check({p}, n), kInvalidJoints, "missing");
  n = names();
  n[1] = n[0];
  expectRejected(check({point(1.0, q0)}, n), kInvalidJoints, "twice");
}

TEST_F(TrajectoryCheckTest, RejectsBadPoints) {
  expectRejected(check({}), kInvalidGoal, "empty trajectory");
  JointVector far = q0;
  far[1] += 0.5;
  expectRejected(check({point(0.0, far)}), kInvalidGoal, "from the current state");
  expectRejected(check({point(1.0, q0), point(1.0, q0)}), kInvalidGoal, "not after the previous");
  expectRejected(check({point(-1.0, q0)}), kInvalidGoal, "negative");
  JointVector nan = q0;
  nan[3] = std::numeric_limits<double>::quiet_NaN();
  expectRejected(check({point(1.0, nan)}), kInvalidGoal, "wrist_1_joint position is not finite");
  auto p = point(std::numeric_limits<double>::infinity(), q0);
  expectRejected(check({p}), kInvalidGoal, "time_from_start is not finite");
  JointVector out = q0;
  out[0] = 7.0;
  expectRejected(check({point(100.0, out)}), kInvalidGoal, "outside its limits");
  JointVector fast = q0;
  fast[0] += 1.0;
  expectRejected(check({point(0.1, fast)}), kInvalidGoal, "rad/s");  // 10 rad/s
  p = point(1.0, q0);
  p.velocities.assign(6, 0.0);
  p.velocities[2] = 10.0;
  expectRejected(check({p}), kInvalidGoal, "velocity 10 exceeds");
  p.velocities.resize(3);
  expectRejected(check({p}), kInvalidGoal, "velocities for 6 joints");
  p = point(1.0, q0);
  p.positions.resize(5);
  expectRejected(check({p}), kInvalidGoal, "5 positions");
}

TEST_F(TrajectoryCheckTest, AStartPointAtTimeZeroNearTheCurrentStateIsUsed) {
  JointVector near = q0;
  near[2] += 0.005;
  JointVector q1 = q0;
  q1[2] += 0.5;
  const auto c = check({point(0.0, near), point(1.0, q1)});
  ASSERT_TRUE(c.ok()) << c.message;
  ASSERT_EQ(c.path.points.size(), 2u);
  EXPECT_TRUE(c.path.points[0].isApprox(near));
  EXPECT_DOUBLE_EQ(c.path.duration(), 1.0);
}

TEST_F(TrajectoryCheckTest, MoreThanMaxPointsIsRejected) {
  std::vector<TrajectoryPointIn> pts;
  for (int i = 1; i <= 101; ++i) pts.push_back(point(0.1 * i, q0));
  expectRejected(checkTrajectory(names(), pts, q0, model.limits(), 0.01, 100), kInvalidGoal, "more than 100");
  pts.pop_back();
  EXPECT_TRUE(checkTrajectory(names(), pts, q0, model.limits(), 0.01, 100).ok());
}
