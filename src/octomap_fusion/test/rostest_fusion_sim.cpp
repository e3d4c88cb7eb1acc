// With the simulator: two views of the driver's scene (the arm moved between them through
// /arm/follow_joint_trajectory). /octomap_binary arrives, coverage grows with the second view,
// and every true object the camera saw enough of is detected with the right class within 2 cm
// (truth from /sim/ground_truth: tests may read it, fusion never does).
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <functional>
#include <map>

#include "retrieval_core/scene_file.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_msgs/Capture.h"
#include "retrieval_msgs/DetectedObjectArray.h"
#include "retrieval_msgs/FollowJointTrajectoryAction.h"
#include "retrieval_msgs/FusionStats.h"
#include "retrieval_msgs/GroundTruth.h"
#include "retrieval_msgs/Octomap.h"
#include "retrieval_msgs/RegionCoverage.h"

using retrieval_core::JointVector;

namespace {

bool waitFor(const std::function<bool()>& done, double timeout) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::spinOnce();
    if (done()) return true;
    ros::WallDuration(0.01).sleep();
  }
  return done();
}

// Optical frame at `eye` looking at `target` (base frame), image up = base z.
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << x, z.cross(x), z;
  t.translation() = eye;
  return t;
}

}  // namespace

TEST(FusionWithSimulator, TwoViewsMapTheSceneAndDetectItsObjects) {
  ros::NodeHandle nh;
  retrieval_msgs::FusionStats::ConstPtr stats;
  retrieval_msgs::Octomap::ConstPtr map;
  retrieval_msgs::DetectedObjectArray::ConstPtr objects;
  sensor_msgs::JointState::ConstPtr joints;
  std::map<uint32_t, size_t> points_per_label;  // over both views, counted straight from the camera
  auto s1 = nh.subscribe<retrieval_msgs::FusionStats>("/octomap_fusion/stats", 5, [&](const auto& m) { stats = m; });
  auto s2 = nh.subscribe<retrieval_msgs::Octomap>("/octomap_binary", 5, [&](const auto& m) { map = m; });
  auto s3 = nh.subscribe<retrieval_msgs::DetectedObjectArray>("/detected_objects", 5, [&](const auto& m) { objects = m; });
  auto s4 = nh.subscribe<sensor_msgs::JointState>("/joint_states", 5, [&](const auto& m) { joints = m; });
  auto s5 = nh.subscribe<sensor_msgs::PointCloud2>("/camera/depth/points", 5, [&](const sensor_msgs::PointCloud2ConstPtr& m) {
    for (sensor_msgs::PointCloud2ConstIterator<uint32_t> l(*m, "label"); l != l.end(); ++l)
      if (*l != 0) ++points_per_label[*l];
  });
  ASSERT_TRUE(ros::service::waitForService("/sim/capture", ros::Duration(60.0)));
  ASSERT_TRUE(ros::service::waitForService("/octomap_fusion/coverage", ros::Duration(60.0)));
  // The map exists once /cabinet came in: an (empty) map is published then.
  ASSERT_TRUE(waitFor([&] { return map && stats && joints; }, 30.0));

  const auto coverage = [] {
    retrieval_msgs::RegionCoverage c;
    c.request.whole_cabinet = true;
    EXPECT_TRUE(ros::service::call("/octomap_fusion/coverage", c));
    return c.response.coverage;
  };
  // A capture taken before the driver's first tf reaches fusion's buffer is refused
  // (no transform at that stamp), which is fusion doing its job; under load that can be the first
  // capture, so a refused capture is taken again, up to three times.
  const auto capture = [&] {
    bool inserted_one = false;
    for (int attempt = 0; attempt < 3 && !inserted_one; ++attempt) {
      const uint64_t inserted = stats->clouds_inserted, received = stats->clouds_received;
      retrieval_msgs::Capture cap;
      ASSERT_TRUE(ros::service::call("/sim/capture", cap));
      ASSERT_TRUE(cap.response.success) << cap.response.message;
      ASSERT_TRUE(waitFor([&] { return stats->clouds_received > received; }, 30.0)) << "cloud never reached fusion";
      inserted_one = waitFor([&] { return stats->clouds_inserted > inserted; }, 2.0);
      if (!inserted_one) ROS_WARN("capture %d refused by fusion; taking it again", attempt + 1);
    }
    ASSERT_TRUE(inserted_one) << "fusion refused three captures";
  };

  const double c0 = coverage();
  capture();
  const double c1 = coverage();
  EXPECT_GT(c1, c0 + 0.1);
  EXPECT_GT(map->data.size(), 1000u);

  // Second view: the camera moved sideways and lower, still looking into the cabinet.
  retrieval_msgs::GroundTruth gt;
  ASSERT_TRUE(ros::service::call("/sim/ground_truth", gt));
  const retrieval_core::Scene truth = retrieval_core::parseScene(gt.response.scene_yaml);
  retrieval_core::UR5eModel model;
  JointVector q0;
  for (int i = 0; i < retrieval_core::kNumJoints; ++i) q0[i] = joints->position[i];
  const Eigen::Isometry3d cam0 = model.forward(q0) * model.tool0ToCameraOptical();
  const Eigen::Vector3d focus = truth.cabinet.pose() * Eigen::Vector3d(0.4 * truth.cabinet.depth, 0.0, 0.05);
  actionlib::SimpleActionClient<retrieval_msgs::FollowJointTrajectoryAction> arm("/arm/follow_joint_trajectory", true);
  ASSERT_TRUE(arm.waitForServer(ros::Duration(30.0)));
  bool moved = false;
  for (const Eigen::Vector3d& shift : {Eigen::Vector3d(0.0, 0.18, -0.05), Eigen::Vector3d(0.0, -0.18, -0.05),
                                       Eigen::Vector3d(0.05, 0.12, 0.0), Eigen::Vector3d(0.05, -0.12, 0.0)}) {
    const Eigen::Vector3d eye = cam0.translation() + truth.cabinet.pose().linear() * shift;
    const auto solutions = model.inverse(lookAt(eye, focus) * model.tool0ToCameraOptical().inverse(), q0);
    for (const JointVector& q : solutions) {
      if ((q - q0).cwiseAbs().maxCoeff() > 1.5) continue;  // stay near the home posture
      retrieval_msgs::FollowJointTrajectoryGoal goal;
      for (const auto& n : retrieval_core::UR5eModel::jointNames()) goal.trajectory.joint_names.push_back(n);
      trajectory_msgs::JointTrajectoryPoint p;
      p.positions.assign(q.data(), q.data() + q.size());
      p.time_from_start = ros::Duration(3.0);
      goal.trajectory.points.push_back(p);
      arm.sendGoal(goal);
      ASSERT_TRUE(arm.waitForResult(ros::Duration(30.0)));
      if (arm.getState() == actionlib::SimpleClientGoalState::SUCCEEDED) {
        moved = true;
        break;
      }
      ROS_INFO("second view rejected: %s", arm.getResult()->error_string.c_str());
    }
    if (moved) break;
  }
  ASSERT_TRUE(moved) << "no second view reachable";
  capture();
  const double c2 = coverage();
  EXPECT_GT(c2, c1 + 0.01) << "coverage " << c1 << " -> " << c2;

  ASSERT_TRUE(waitFor([&] { return objects && !objects->objects.empty(); }, 10.0));
  EXPECT_EQ(objects->header.frame_id, "cabinet");
  size_t checked = 0;
  for (size_t i = 0; i < truth.objects.size(); ++i) {
    const uint32_t label = retrieval_core::Scene::labelOf(i);
    if (points_per_label[label] < 300) continue;  // not in the seen region
    const auto& o = truth.objects[i];
    const retrieval_msgs::DetectedObject* found = nullptr;
    for (const auto& d : objects->objects)
      if (d.label == label) found = &d;
    ASSERT_NE(found, nullptr) << o.name << " seen (" << points_per_label[label] << " points) but not detected";
    EXPECT_EQ(found->object_class, o.cls) << o.name;
    const double err = std::hypot(found->pose.position.x - o.pose.x, found->pose.position.y - o.pose.y);
    EXPECT_LT(err, 0.02) << o.name << " (" << found->shape << ", seen " << found->seen_fraction << ")";
    ROS_INFO("%s: %s, centre error %.4f m, seen %.2f, %zu camera points", o.name.c_str(), found->shape.c_str(), err,
             found->seen_fraction, points_per_label[label]);
    ++checked;
  }
  EXPECT_GE(checked, truth.objects.size() / 2);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fusion_sim_test");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
