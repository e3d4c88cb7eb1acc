// rostest of the driver `sim` (see sim_driver.test), in the style of ros_controllers'
// joint_trajectory_controller tests: wait helpers with timeouts, every terminal state asserted.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <retrieval_msgs/Cabinet.h>
#include <retrieval_msgs/Capture.h>
#include <retrieval_msgs/FollowJointTrajectoryAction.h>
#include <retrieval_msgs/GenerateScene.h>
#include <retrieval_msgs/GetCabinet.h>
#include <retrieval_msgs/Grasp.h>
#include <retrieval_msgs/GroundTruth.h>
#include <retrieval_msgs/LabelTable.h>
#include <retrieval_msgs/LoadScene.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <tf2_sensor_msgs/tf2_sensor_msgs.h>

#include <fstream>
#include <functional>
#include <mutex>
#include <set>

#include "retrieval_core/scene_file.h"
#include "retrieval_core/ur5e_model.h"

namespace {

using Client = actionlib::SimpleActionClient<retrieval_msgs::FollowJointTrajectoryAction>;
using State = actionlib::SimpleClientGoalState;
using retrieval_core::JointVector;

// Polls `done` (callbacks run on the AsyncSpinner) until true or the timeout.
bool waitFor(const std::function<bool()>& done, double timeout_s) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (done()) return true;
    ros::WallDuration(0.005).sleep();
  }
  return done();
}

class SimDriverTest : public ::testing::Test {
 protected:
  void SetUp() override {
    joint_sub_ = nh_.subscribe("joint_states", 100, &SimDriverTest::onJoints, this);
    labels_sub_ = nh_.subscribe("label_table", 1, &SimDriverTest::onLabels, this);
    cabinet_sub_ = nh_.subscribe("cabinet", 1, &SimDriverTest::onCabinet, this);
    client_ = std::make_unique<Client>(nh_, "arm/follow_joint_trajectory", false);
    ASSERT_TRUE(client_->waitForServer(ros::Duration(30.0))) << "no action server";
    ASSERT_TRUE(waitFor([this] { return jointCount() > 0; }, 10.0)) << "no /joint_states";
  }

  // The callbacks run on the AsyncSpinner's threads and touch the members below: stop them before
  // any member is destroyed (shutdown waits for a callback in progress).
  void TearDown() override {
    joint_sub_.shutdown();
    labels_sub_.shutdown();
    cabinet_sub_.shutdown();
    client_.reset();
  }

  void onJoints(const sensor_msgs::JointState& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_joints_ = msg;
    ++joint_count_;
    stamps_increasing_ &= msg.header.stamp > last_stamp_;
    last_stamp_ = msg.header.stamp;
  }
  void onLabels(const retrieval_msgs::LabelTable& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    labels_ = msg;
    have_labels_ = true;
  }
  void onCabinet(const retrieval_msgs::Cabinet& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    cabinet_ = msg;
    have_cabinet_ = true;
  }
  size_t jointCount() {
    std::lock_guard<std::mutex> lock(mutex_);
    return joint_count_;
  }
  // The next joint state published after now (so it reflects everything done before the call).
  JointVector freshJoints() {
    const size_t n = jointCount();
    EXPECT_TRUE(waitFor([&] { return jointCount() > n + 1; }, 5.0));
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& names = retrieval_core::UR5eModel::jointNames();
    JointVector q;
    for (int j = 0; j < 6; ++j) {
      EXPECT_EQ(last_joints_.name[j], names[j]);
      q[j] = last_joints_.position[j];
    }
    return q;
  }

  static retrieval_msgs::FollowJointTrajectoryGoal goalTo(const JointVector& q, double t) {
    retrieval_msgs::FollowJointTrajectoryGoal goal;
    const auto& names = retrieval_core::UR5eModel::jointNames();
    goal.trajectory.joint_names.assign(names.begin(), names.end());
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions.assign(q.data(), q.data() + 6);
    p.time_from_start = ros::Duration(t);
    goal.trajectory.points.push_back(p);
    return goal;
  }

  // Sends the goal and waits for a terminal state.
  State sendAndWait(const retrieval_msgs::FollowJointTrajectoryGoal& goal, double timeout_s = 20.0) {
    client_->sendGoal(goal);
    EXPECT_TRUE(client_->waitForResult(ros::Duration(timeout_s)));
    return client_->getState();
  }

  void expectRejected(const retrieval_msgs::FollowJointTrajectoryGoal& goal, int code, const std::string& part) {
    const JointVector before = freshJoints();
    const State state = sendAndWait(goal);
    EXPECT_EQ(state, State::REJECTED) << state.toString();
    const auto result = client_->getResult();
    ASSERT_TRUE(result);
    EXPECT_EQ(result->error_code, code) << result->error_string;
    EXPECT_NE(result->error_string.find(part), std::string::npos) << result->error_string;
    EXPECT_TRUE(freshJoints().isApprox(before, 1e-12)) << "the arm moved on a rejected goal";
  }

  ros::NodeHandle nh_;
  std::unique_ptr<Client> client_;
  ros::Subscriber joint_sub_, labels_sub_, cabinet_sub_;
  std::mutex mutex_;
  sensor_msgs::JointState last_joints_;
  size_t joint_count_ = 0;
  ros::Time last_stamp_;
  bool stamps_increasing_ = true;
  retrieval_msgs::LabelTable labels_;
  retrieval_msgs::Cabinet cabinet_;
  bool have_labels_ = false, have_cabinet_ = false;
};

TEST_F(SimDriverTest, ComesUpWithLatchedTopicsAndServices) {
  ASSERT_TRUE(waitFor(
      [this] {
        std::lock_guard<std::mutex> l(mutex_);
        return have_labels_ && have_cabinet_;
      },
      10.0));
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_EQ(cabinet_.header.frame_id, "cabinet");
  EXPECT_GT(cabinet_.depth, 0.0);
  ASSERT_FALSE(labels_.labels.empty());
  EXPECT_EQ(labels_.labels[0].label, 1u);
  EXPECT_FALSE(labels_.labels[0].object_class.empty());
  for (const char* s :
       {"/sim/capture", "/sim/grasp", "/sim/release", "/sim/load_scene", "/sim/generate_scene", "/sim/ground_truth"})
    EXPECT_TRUE(ros::service::waitForService(s, ros::Duration(5.0))) << s;
}

TEST_F(SimDriverTest, TrajectorySucceedsAndTheFinalStateMatches) {
  const JointVector q0 = freshJoints();
  JointVector q1 = q0;
  q1[5] += 0.4;  // wrist_3 roll and a little wrist_2: stays clear of everything
  q1[4] += 0.1;
  auto goal = goalTo(q1, 1.0);
  // A midpoint too, in a shuffled joint order.
  trajectory_msgs::JointTrajectoryPoint mid;
  const JointVector qm = 0.5 * (q0 + q1);
  mid.positions.assign(qm.data(), qm.data() + 6);
  mid.time_from_start = ros::Duration(0.5);
  goal.trajectory.points.insert(goal.trajectory.points.begin(), mid);
  std::swap(goal.trajectory.joint_names[0], goal.trajectory.joint_names[5]);
  for (auto& p : goal.trajectory.points) std::swap(p.positions[0], p.positions[5]);

  size_t feedback = 0;
  client_->sendGoal(goal, Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                    [&](const retrieval_msgs::FollowJointTrajectoryFeedbackConstPtr&) { ++feedback; });
  ASSERT_TRUE(client_->waitForResult(ros::Duration(20.0)));
  EXPECT_EQ(client_->getState(), State::SUCCEEDED)
      << client_->getState().getText() << " " << client_->getResult()->error_string;
  EXPECT_EQ(client_->getResult()->error_code, 0);
  EXPECT_GT(feedback, 5u);
  EXPECT_TRUE(freshJoints().isApprox(q1, 1e-9));
  // And back, so the other tests start from home.
  EXPECT_EQ(sendAndWait(goalTo(q0, 1.0)), State::SUCCEEDED);
  EXPECT_TRUE(freshJoints().isApprox(q0, 1e-9));
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_TRUE(stamps_increasing_);
}

TEST_F(SimDriverTest, BadGoalsAreRejectedWithAReasonAndTheArmDoesNotMove) {
  const JointVector q0 = freshJoints();
  auto goal = goalTo(q0, 1.0);
  goal.trajectory.joint_names[1] = "shoulder";
  expectRejected(goal, retrieval_msgs::FollowJointTrajectoryResult::INVALID_JOINTS, "unknown joint 'shoulder'");

  JointVector out = q0;
  out[2] = 7.0;
  expectRejected(goalTo(out, 60.0), retrieval_msgs::FollowJointTrajectoryResult::INVALID_GOAL, "outside its limits");

  JointVector fast = q0;
  fast[0] += 1.5;
  expectRejected(goalTo(fast, 0.1), retrieval_msgs::FollowJointTrajectoryResult::INVALID_GOAL, "rad/s");

  goal = goalTo(q0, 1.0);
  goal.trajectory.points.push_back(goal.trajectory.points[0]);
  expectRejected(goal, retrieval_msgs::FollowJointTrajectoryResult::INVALID_GOAL, "not after the previous");

  goal = goalTo(q0, 1.0);
  goal.trajectory.points.clear();
  expectRejected(goal, retrieval_msgs::FollowJointTrajectoryResult::INVALID_GOAL, "empty trajectory");

  JointVector far = q0;
  far[1] += 0.3;
  expectRejected(goalTo(far, 0.0), retrieval_msgs::FollowJointTrajectoryResult::INVALID_GOAL, "current state");

  JointVector nan = q0;
  nan[4] = std::numeric_limits<double>::quiet_NaN();
  expectRejected(goalTo(nan, 1.0), retrieval_msgs::FollowJointTrajectoryResult::INVALID_GOAL, "not finite");

  // Drive the gripper 3 cm into the cabinet floor (home orientation, IK): a collision, named.
  retrieval_core::UR5eModel model;
  ros::ServiceClient truth = nh_.serviceClient<retrieval_msgs::GroundTruth>("sim/ground_truth");
  retrieval_msgs::GroundTruth gt;
  ASSERT_TRUE(truth.call(gt));
  const auto scene = retrieval_core::parseScene(gt.response.scene_yaml);
  Eigen::Isometry3d grasp = model.forward(q0) * model.tool0ToGrasp();
  grasp.translation() = scene.cabinet.pose() * Eigen::Vector3d(0.05, -0.20, -0.03);
  const auto solutions = model.inverse(grasp * model.tool0ToGrasp().inverse(), q0);
  ASSERT_FALSE(solutions.empty());
  expectRejected(goalTo(solutions.front(), 20.0), retrieval_msgs::FollowJointTrajectoryResult::INVALID_GOAL,
                 "collides with");
}

TEST_F(SimDriverTest, ACanceledGoalStopsTheArmWhereItIs) {
  const JointVector q0 = freshJoints();
  JointVector q1 = q0;
  q1[5] += 1.5;  // 10 s of trajectory time (5 s real at time_scale 2)
  size_t feedback = 0;
  client_->sendGoal(goalTo(q1, 10.0), Client::SimpleDoneCallback(), Client::SimpleActiveCallback(),
                    [&](const retrieval_msgs::FollowJointTrajectoryFeedbackConstPtr&) { ++feedback; });
  ASSERT_TRUE(waitFor([&] { return feedback > 20; }, 10.0));
  client_->cancelGoal();
  ASSERT_TRUE(client_->waitForResult(ros::Duration(5.0)));
  EXPECT_EQ(client_->getState(), State::PREEMPTED);
  const JointVector stopped = freshJoints();
  EXPECT_GT(stopped[5], q0[5] + 1e-3);
  EXPECT_LT(stopped[5], q1[5] - 0.3);
  EXPECT_TRUE(freshJoints().isApprox(stopped, 1e-12));  // and stays there
  EXPECT_EQ(sendAndWait(goalTo(q0, 10.0)), State::SUCCEEDED);
}

TEST_F(SimDriverTest, ACloudLandsWhereTheObjectsAre) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  ros::ServiceClient capture = nh_.serviceClient<retrieval_msgs::Capture>("sim/capture");
  ros::ServiceClient truth = nh_.serviceClient<retrieval_msgs::GroundTruth>("sim/ground_truth");
  // The listener must hold tf from before the capture to interpolate at its stamp.
  ASSERT_TRUE(buffer.canTransform("cabinet", "camera_depth_optical_frame", ros::Time(0), ros::Duration(10.0)));
  const ros::Time listening_since = ros::Time::now();
  ASSERT_TRUE(waitFor([&] { return ros::Time::now() > listening_since + ros::Duration(0.2); }, 5.0));
  retrieval_msgs::Capture cap;
  ASSERT_TRUE(capture.call(cap));
  ASSERT_TRUE(cap.response.success) << cap.response.message;
  const auto& cloud = cap.response.cloud;
  EXPECT_EQ(cloud.header.frame_id, "camera_depth_optical_frame");
  EXPECT_EQ(cap.response.camera_info.width, 320u);
  ASSERT_TRUE(buffer.canTransform("cabinet", cloud.header.frame_id, cloud.header.stamp, ros::Duration(5.0)));
  sensor_msgs::PointCloud2 in_cabinet;
  buffer.transform(cloud, in_cabinet, "cabinet");
  retrieval_msgs::GroundTruth gt;
  ASSERT_TRUE(truth.call(gt));
  const auto scene = retrieval_core::parseScene(gt.response.scene_yaml);

  const double tol = 0.01;
  std::set<uint32_t> labels;
  size_t object_points = 0, outside = 0;
  sensor_msgs::PointCloud2ConstIterator<float> x(in_cabinet, "x"), y(in_cabinet, "y"), z(in_cabinet, "z");
  sensor_msgs::PointCloud2ConstIterator<uint32_t> label(in_cabinet, "label");
  for (; x != x.end(); ++x, ++y, ++z, ++label) {
    if (*label == 0) continue;
    ASSERT_LE(*label, scene.objects.size());
    const auto& o = scene.objects[*label - 1];
    labels.insert(*label);
    ++object_points;
    const Eigen::Vector3d p = o.poseInCabinet().inverse() * Eigen::Vector3d(*x, *y, *z);
    const bool inside_xy = o.footprintContains(*x, *y, tol);
    if (!inside_xy || p.z() < -tol || p.z() > o.height() + tol) ++outside;
  }
  EXPECT_GT(object_points, 1000u);
  EXPECT_GE(labels.size(), 3u);
  EXPECT_EQ(outside, 0u) << "points labelled as an object lie away from it";
}

TEST_F(SimDriverTest, ABrokenSceneIsRefusedAndTheOldOneKept) {
  std::string broken;
  ASSERT_TRUE(ros::param::get("~broken_scene", broken));
  ros::ServiceClient load = nh_.serviceClient<retrieval_msgs::LoadScene>("sim/load_scene");
  ros::ServiceClient truth = nh_.serviceClient<retrieval_msgs::GroundTruth>("sim/ground_truth");
  retrieval_msgs::GroundTruth before, after;
  ASSERT_TRUE(truth.call(before));
  retrieval_msgs::LoadScene srv;
  srv.request.path = broken;
  ASSERT_TRUE(load.call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("objects[0].radius"), std::string::npos) << srv.response.message;
  srv.request.path = "/nonexistent/scene.yaml";
  ASSERT_TRUE(load.call(srv));
  EXPECT_FALSE(srv.response.success);
  ASSERT_TRUE(truth.call(after));
  EXPECT_EQ(before.response.scene_yaml, after.response.scene_yaml);
}

// ~load_scene reads, and ~generate_scene writes, only inside ~scene_roots (here test/data).
TEST_F(SimDriverTest, ScenePathsOutsideTheSceneFoldersAreRefused) {
  std::string outside;
  ASSERT_TRUE(ros::param::get("~outside_yaml", outside));
  ros::ServiceClient load = nh_.serviceClient<retrieval_msgs::LoadScene>("sim/load_scene");
  ros::ServiceClient generate = nh_.serviceClient<retrieval_msgs::GenerateScene>("sim/generate_scene");
  ros::ServiceClient truth = nh_.serviceClient<retrieval_msgs::GroundTruth>("sim/ground_truth");
  retrieval_msgs::GroundTruth before, after;
  ASSERT_TRUE(truth.call(before));
  for (const std::string& path : {outside, std::string("../../../../../../../etc/hostname.yaml"),
                                  std::string("/etc/passwd"), std::string("")}) {
    retrieval_msgs::LoadScene srv;
    srv.request.path = path;
    ASSERT_TRUE(load.call(srv));
    EXPECT_FALSE(srv.response.success) << path;
    EXPECT_NE(srv.response.message.find("previous scene kept"), std::string::npos) << srv.response.message;
  }
  retrieval_msgs::LoadScene real_file;  // a YAML file that exists, outside the roots
  real_file.request.path = outside;
  ASSERT_TRUE(load.call(real_file));
  EXPECT_NE(real_file.response.message.find("outside the scene folders"), std::string::npos)
      << real_file.response.message;
  retrieval_msgs::GenerateScene gen;
  gen.request.seed = 3;
  gen.request.size = "small";
  gen.request.save_path = "/tmp/sim_driver_rostest_escape.yaml";
  ASSERT_TRUE(generate.call(gen));
  EXPECT_FALSE(gen.response.success);
  EXPECT_NE(gen.response.message.find("outside the scene folders"), std::string::npos) << gen.response.message;
  EXPECT_FALSE(std::ifstream(gen.request.save_path).good()) << "the driver wrote outside its scene folders";
  ASSERT_TRUE(truth.call(after));
  EXPECT_EQ(before.response.scene_yaml, after.response.scene_yaml);
}

TEST_F(SimDriverTest, GraspFarFromAnyObjectFailsWithAReason) {
  ros::ServiceClient grasp = nh_.serviceClient<retrieval_msgs::Grasp>("sim/grasp");
  retrieval_msgs::Grasp srv;
  srv.request.label = 1;
  ASSERT_TRUE(grasp.call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("too far"), std::string::npos) << srv.response.message;
}

// ~cabinet answers with the cabinet of the scene loaded now, stamped with that load, as /cabinet
// (latched) carries it: a node can ask which scene is current. Last: it loads another scene.
TEST_F(SimDriverTest, TheCabinetServiceNamesTheSceneLoadedNow) {
  ros::ServiceClient cabinet = nh_.serviceClient<retrieval_msgs::GetCabinet>("sim/cabinet");
  ros::ServiceClient generate = nh_.serviceClient<retrieval_msgs::GenerateScene>("sim/generate_scene");
  ASSERT_TRUE(waitFor([this] { std::lock_guard<std::mutex> lock(mutex_); return have_cabinet_; }, 10.0));
  retrieval_msgs::GetCabinet before;
  ASSERT_TRUE(cabinet.call(before));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_EQ(before.response.cabinet.header.stamp, cabinet_.header.stamp);
    EXPECT_DOUBLE_EQ(before.response.cabinet.depth, cabinet_.depth);
  }
  retrieval_msgs::GenerateScene gen;
  gen.request.seed = 4;
  gen.request.size = "small";
  ASSERT_TRUE(generate.call(gen));
  ASSERT_TRUE(gen.response.success) << gen.response.message;
  retrieval_msgs::GetCabinet after;
  ASSERT_TRUE(cabinet.call(after));
  EXPECT_GT(after.response.cabinet.header.stamp, before.response.cabinet.header.stamp);
  EXPECT_TRUE(waitFor([&] {
    std::lock_guard<std::mutex> lock(mutex_);
    return cabinet_.header.stamp == after.response.cabinet.header.stamp;
  }, 5.0)) << "/cabinet does not carry the stamp ~cabinet reports";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "sim_driver_rostest");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  ros::shutdown();
  return result;
}
