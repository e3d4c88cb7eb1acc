// With the simulator and fusion: a region view selected by the nodelet, reached through the
// driver's trajectory action, raises the coverage of that region once captured and fused.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <functional>

#include "retrieval_msgs/Cabinet.h"
#include "retrieval_msgs/Capture.h"
#include "retrieval_msgs/FollowJointTrajectoryAction.h"
#include "retrieval_msgs/FusionStats.h"
#include "retrieval_msgs/Octomap.h"
#include "retrieval_msgs/RegionCoverage.h"
#include "retrieval_msgs/SelectViewpoint.h"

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

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

}  // namespace

TEST(PipelineWithSimulator, ASelectedRegionViewRaisesTheRegionsCoverage) {
  ros::NodeHandle nh;
  retrieval_msgs::FusionStats::ConstPtr stats;
  retrieval_msgs::Cabinet::ConstPtr cabinet;
  ros::Time map_stamp;
  auto s1 = nh.subscribe<retrieval_msgs::FusionStats>("/octomap_fusion/stats", 5, [&](const auto& m) { stats = m; });
  auto s2 = nh.subscribe<retrieval_msgs::Cabinet>("/cabinet", 1, [&](const auto& m) { cabinet = m; });
  auto s3 = nh.subscribe<retrieval_msgs::Octomap>("/octomap_binary", 5, [&](const auto& m) { map_stamp = m->header.stamp; });
  ASSERT_TRUE(ros::service::waitForService("/sim/capture", ros::Duration(60.0)));
  ASSERT_TRUE(ros::service::waitForService("/octomap_fusion/coverage", ros::Duration(60.0)));
  ASSERT_TRUE(ros::service::waitForService("/viewpoint_selection/select_viewpoint", ros::Duration(60.0)));
  ASSERT_TRUE(waitFor([&] { return stats && cabinet; }, 30.0));

  // A capture can be refused by fusion while tf is still filling its buffer at start-up: retry.
  const auto capture = [&] {
    bool fused = false;
    for (int attempt = 0; attempt < 5 && !fused; ++attempt) {
      const uint64_t inserted = stats->clouds_inserted;
      const ros::Time before = map_stamp;
      retrieval_msgs::Capture cap;
      ASSERT_TRUE(ros::service::call("/sim/capture", cap));
      ASSERT_TRUE(cap.response.success) << cap.response.message;
      fused = waitFor([&] { return stats->clouds_inserted > inserted && map_stamp > before; }, 10.0);
    }
    ASSERT_TRUE(fused) << "no capture was fused";
    ros::WallDuration(0.5).sleep();  // the nodelet's subscriber gets the same map
  };
  geometry_msgs::Point lo, hi;
  const auto coverageOf = [&](const geometry_msgs::Point& a, const geometry_msgs::Point& b) {
    retrieval_msgs::RegionCoverage c;
    c.request.whole_cabinet = false;
    c.request.min = a;
    c.request.max = b;
    EXPECT_TRUE(ros::service::call("/octomap_fusion/coverage", c));
    EXPECT_TRUE(c.response.success) << c.response.message;
    return c.response.coverage;
  };
  const auto coverage = [&] { return coverageOf(lo, hi); };

  capture();  // the view from home
  // The region: the quarter of the cabinet's low layer (front/back x left/right) the view from home
  // sees least.
  double c0 = 2.0;
  for (int front = 0; front < 2; ++front) {
    for (int left = 0; left < 2; ++left) {
      const double y0 = (left - 1) * 0.35 * cabinet->width;  // -0.35 w .. 0, or 0 .. 0.35 w
      const geometry_msgs::Point a = point(0.5 * front * cabinet->depth, y0, 0.0);
      const geometry_msgs::Point b = point(0.5 * (front + 1) * cabinet->depth, y0 + 0.35 * cabinet->width, 0.15);
      const double c = coverageOf(a, b);
      if (c < c0) c0 = c, lo = a, hi = b;
    }
  }
  ASSERT_LT(c0, 0.95) << "every quarter of the low layer is already observed from home";

  actionlib::SimpleActionClient<retrieval_msgs::FollowJointTrajectoryAction> arm("/arm/follow_joint_trajectory", true);
  ASSERT_TRUE(arm.waitForServer(ros::Duration(30.0)));
  bool moved = false;
  double predicted = 0.0;
  // The driver checks the straight joint-space path for collisions; another request (the selector
  // draws new candidates each time) is tried when it refuses one.
  for (int attempt = 0; attempt < 4 && !moved; ++attempt) {
    retrieval_msgs::SelectViewpoint sel;
    sel.request.mode = "region";
    sel.request.box_min.push_back(lo);
    sel.request.box_max.push_back(hi);
    ASSERT_TRUE(ros::service::call("/viewpoint_selection/select_viewpoint", sel));
    ASSERT_TRUE(sel.response.success) << sel.response.message;
    EXPECT_GT(sel.response.predicted_gain, 0.0);
    predicted = sel.response.predicted_gain;
    retrieval_msgs::FollowJointTrajectoryGoal goal;
    goal.trajectory.joint_names = sel.response.joint_solution.name;
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions = sel.response.joint_solution.position;
    p.time_from_start = ros::Duration(4.0);
    goal.trajectory.points.push_back(p);
    arm.sendGoal(goal);
    ASSERT_TRUE(arm.waitForResult(ros::Duration(60.0)));
    moved = arm.getState() == actionlib::SimpleClientGoalState::SUCCEEDED;
    if (!moved) ROS_INFO("view %d refused by the driver: %s", attempt, arm.getResult()->error_string.c_str());
  }
  ASSERT_TRUE(moved) << "the driver refused every selected view";
  capture();
  const double c1 = coverage();
  EXPECT_GT(c1, c0 + 0.05) << "region coverage " << c0 << " -> " << c1 << " (predicted gain " << predicted << " cells)";
  // Kept in the JUnit file, where rostest's output does not go.
  RecordProperty("region_coverage_before", std::to_string(c0));
  RecordProperty("region_coverage_after", std::to_string(c1));
  RecordProperty("predicted_gain_cells", std::to_string(predicted));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "vs_pipeline_rostest");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
