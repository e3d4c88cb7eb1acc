// rostest of the driver's own arm tf (arm_tf.test: the driver alone, as `rosrun` starts it;
// arm_tf_yield.test: beside a robot_state_publisher). The driver sets /robot_description, is the
// one publisher of the arm's tf, and tf at a capture's stamp is exactly the pose the joint state of
// that stamp gives, even while the arm moves; with a robot_state_publisher running it stops.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <retrieval_msgs/Capture.h>
#include <retrieval_msgs/FollowJointTrajectoryAction.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <functional>
#include <map>
#include <mutex>
#include <set>

#include "retrieval_core/ur5e_model.h"
#include "ur5e_bullet_sim/robot_tf_tree.h"

namespace {

using retrieval_core::JointVector;
using retrieval_core::UR5eModel;

bool waitFor(const std::function<bool()>& done, double timeout_s) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (done()) return true;
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

// Who publishes /tf transforms of the arm's moving links, and the joint states by stamp.
class Recorder {
 public:
  Recorder() {
    tf_sub_ = nh_.subscribe("/tf", 1000, &Recorder::onTf, this);
    joint_sub_ = nh_.subscribe("/joint_states", 1000, &Recorder::onJoints, this);
  }
  ~Recorder() {
    tf_sub_.shutdown();
    joint_sub_.shutdown();
  }
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    arm_tf_publishers_.clear();
  }
  std::set<std::string> armTfPublishers() {
    std::lock_guard<std::mutex> lock(mutex_);
    return arm_tf_publishers_;
  }
  bool joints(const ros::Time& stamp, JointVector* q) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = joints_.find(stamp);
    if (it == joints_.end()) return false;
    *q = it->second;
    return true;
  }

 private:
  void onTf(const ros::MessageEvent<tf2_msgs::TFMessage const>& event) {
    for (const auto& t : event.getMessage()->transforms)
      if (t.child_frame_id == "shoulder_link" || t.child_frame_id == "wrist_3_link") {
        std::lock_guard<std::mutex> lock(mutex_);
        arm_tf_publishers_.insert(event.getPublisherName());
      }
  }
  void onJoints(const sensor_msgs::JointState::ConstPtr& msg) {
    JointVector q;
    if (!UR5eModel::jointsFromNamed(msg->name, msg->position, &q)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    joints_[msg->header.stamp] = q;
  }

  ros::NodeHandle nh_;
  ros::Subscriber tf_sub_, joint_sub_;
  std::mutex mutex_;
  std::set<std::string> arm_tf_publishers_;
  std::map<ros::Time, JointVector> joints_;
};

TEST(ArmTf, TheDriverSetsRobotDescription) {
  std::string xml;
  ASSERT_TRUE(waitFor([&] { return ros::param::get("/robot_description", xml); }, 30.0))
      << "no /robot_description although nothing else sets it";
  const ur5e_bullet_sim::RobotTfTree tree(xml);  // throws when it is no URDF
  EXPECT_EQ(tree.movingJoints().size(), 6u);
}

TEST(ArmTf, TheDriverAloneIsThePublisherOfTheArmsTf) {
  Recorder recorder;
  ASSERT_TRUE(waitFor([&] { return !recorder.armTfPublishers().empty(); }, 30.0)) << "nobody publishes the arm's tf";
  recorder.clear();
  ros::WallDuration(2.0).sleep();
  EXPECT_EQ(recorder.armTfPublishers(), std::set<std::string>{"/sim"});
}

TEST(ArmTf, TfAtACaptureStampIsThePoseItWasTakenFromWhileTheArmMoves) {
  Recorder recorder;
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ASSERT_TRUE(buffer.canTransform("world", "camera_depth_optical_frame", ros::Time(0), ros::Duration(30.0)));
  actionlib::SimpleActionClient<retrieval_msgs::FollowJointTrajectoryAction> arm("arm/follow_joint_trajectory", false);
  ASSERT_TRUE(arm.waitForServer(ros::Duration(30.0)));
  const UR5eModel model;
  // A slow move of the wrist, away from the cabinet (the home configuration looks at its opening).
  JointVector goal = model.homeConfiguration();
  goal[5] += 1.0;
  goal[4] -= 0.3;
  retrieval_msgs::FollowJointTrajectoryGoal g;
  g.trajectory.joint_names.assign(UR5eModel::jointNames().begin(), UR5eModel::jointNames().end());
  trajectory_msgs::JointTrajectoryPoint p;
  p.positions.assign(goal.data(), goal.data() + goal.size());
  p.time_from_start = ros::Duration(4.0);
  g.trajectory.points.push_back(p);
  arm.sendGoal(g);
  ros::ServiceClient capture = ros::NodeHandle().serviceClient<retrieval_msgs::Capture>("sim/capture");
  double worst = 0.0;
  int captures = 0;
  ros::WallDuration(0.5).sleep();
  for (; captures < 5 && !arm.getState().isDone(); ++captures) {
    retrieval_msgs::Capture cap;
    ASSERT_TRUE(capture.call(cap));
    const ros::Time stamp = cap.response.cloud.header.stamp;
    JointVector q;
    ASSERT_TRUE(waitFor([&] { return recorder.joints(stamp, &q); }, 5.0)) << "no joint state with the cloud's stamp";
    ASSERT_TRUE(buffer.canTransform("world", "camera_depth_optical_frame", stamp, ros::Duration(5.0)));
    const Eigen::Isometry3d got =
        tf2::transformToEigen(buffer.lookupTransform("world", "camera_depth_optical_frame", stamp));
    const Eigen::Isometry3d want = model.forward(q) * model.tool0ToCameraOptical();
    worst = std::max(worst, (got.translation() - want.translation()).norm());
    worst = std::max(worst, (got.linear() - want.linear()).cwiseAbs().maxCoeff());
    ros::WallDuration(0.4).sleep();
  }
  EXPECT_GE(captures, 3) << "the arm stopped before three captures were taken while it moved";
  EXPECT_TRUE(arm.waitForResult(ros::Duration(10.0)));
  EXPECT_LT(worst, 1e-6) << "tf at the cloud's stamp differs from the pose of its joint state";
}

TEST(ArmTfYield, ARobotStatePublisherBesideTheDriverPublishesAlone) {
  Recorder recorder;
  ASSERT_TRUE(waitFor([&] { return recorder.armTfPublishers().count("/robot_state_publisher") > 0; }, 30.0))
      << "robot_state_publisher publishes no arm tf";
  // The driver yields within its yield time (1 s) of hearing the other publisher.
  ros::WallDuration(2.0).sleep();
  recorder.clear();
  ros::WallDuration(2.0).sleep();
  EXPECT_EQ(recorder.armTfPublishers(), std::set<std::string>{"/robot_state_publisher"});
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "arm_tf_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  ros::shutdown();
  return result;
}
