// The nodelet's service contract, with this test standing in for the driver and fusion.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <mutex>
#include <sstream>
#include <thread>

#include "retrieval_core/scene_file.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_msgs/Cabinet.h"
#include "retrieval_msgs/Octomap.h"
#include "retrieval_msgs/SelectViewpoint.h"
#include "retrieval_ros/cabinet_conversion.h"
#include "retrieval_ros/octree_conversion.h"
#include "viewpoint_selection/viewpoint_selector.h"

using retrieval_core::CellState;
using retrieval_msgs::SelectViewpoint;

namespace {

retrieval_core::Cabinet cabinet() {
  retrieval_core::Cabinet c;
  c.depth = 0.8;
  c.width = 1.0;
  c.height = 0.5;
  return retrieval_core::defaultCabinetPlacement(c);
}

bool call(SelectViewpoint& srv) {
  return ros::service::call("/viewpoint_selection/select_viewpoint", srv);
}

geometry_msgs::Point point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

// The tree as fusion publishes it on /octomap_binary (cabinet frame, 2 cm).
retrieval_msgs::Octomap octomapMsg(const octomap::OcTree& tree) {
  std::ostringstream data;
  tree.writeBinaryData(data);
  retrieval_msgs::Octomap octo;
  octo.header.frame_id = "cabinet";
  octo.binary = true;
  octo.id = "OcTree";
  octo.resolution = 0.02;
  const std::string bytes = data.str();
  octo.data.assign(bytes.begin(), bytes.end());
  return octo;
}

// Repeats a request until the nodelet has the published inputs (delivery is asynchronous).
SelectViewpoint callUntilMapped(SelectViewpoint srv) {
  for (int i = 0; i < 100; ++i) {
    SelectViewpoint copy = srv;
    if (call(copy) && copy.response.message.find("no map") == std::string::npos &&
        copy.response.message.find("no cabinet") == std::string::npos)
      return copy;
    ros::Duration(0.1).sleep();
  }
  return srv;
}

class NodeletTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ASSERT_TRUE(ros::service::waitForService("/viewpoint_selection/select_viewpoint", 30000)); }
};

TEST_F(NodeletTest, RequestsBeforeTheFirstMapAndBadRequestsAnswerWithAClearError) {
  SelectViewpoint srv;
  srv.request.mode = "coverage";
  ASSERT_TRUE(call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("no map received yet"), std::string::npos) << srv.response.message;
  srv.request.mode = "everything";
  ASSERT_TRUE(call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("mode must be"), std::string::npos) << srv.response.message;
}

TEST_F(NodeletTest, SelectsReachableViewsOnAPublishedMap) {
  ros::NodeHandle nh;
  ros::Publisher cab_pub = nh.advertise<retrieval_msgs::Cabinet>("/cabinet", 1, true);
  ros::Publisher map_pub = nh.advertise<retrieval_msgs::Octomap>("/octomap_binary", 1, true);
  ros::Publisher joint_pub = nh.advertise<sensor_msgs::JointState>("/joint_states", 1, true);
  std::mutex marker_mutex;
  bool frontier = false;  // a marker array holding non-empty frontier clusters arrived
  ros::Subscriber marker_sub = nh.subscribe<visualization_msgs::MarkerArray>(
      "/viewpoint_selection/markers", 5, [&](const visualization_msgs::MarkerArray::ConstPtr& m) {
        std::lock_guard<std::mutex> lock(marker_mutex);
        for (const auto& marker : m->markers) frontier |= marker.ns == "frontiers" && !marker.points.empty();
      });

  const retrieval_core::Cabinet c = cabinet();
  retrieval_msgs::Cabinet cab;
  cab.header.frame_id = "cabinet";
  cab.pose.position.x = c.x;
  cab.pose.position.y = c.y;
  cab.pose.position.z = c.z;
  cab.pose.orientation.w = 1.0;
  cab.depth = c.depth;
  cab.width = c.width;
  cab.height = c.height;
  cab.wall_thickness = c.wall_thickness;
  cab_pub.publish(cab);

  // Front half known free, back half unobserved.
  retrieval_core::WorldModel map(c, 0.02);
  for (uint32_t i = 0; i < map.grid().size(); ++i)
    if (map.grid().centre(i).x() < 0.4) map.setState(i, CellState::kFree);
  const auto tree = retrieval_ros::ocTreeFromWorldModel(map);
  const retrieval_msgs::Octomap octo = octomapMsg(*tree);
  map_pub.publish(octo);

  const retrieval_core::UR5eModel model;
  sensor_msgs::JointState js;
  for (int j = 0; j < 6; ++j) {
    js.name.push_back(retrieval_core::UR5eModel::jointNames()[j]);
    js.position.push_back(model.homeConfiguration()[j]);
  }
  joint_pub.publish(js);

  SelectViewpoint cov;
  cov.request.mode = "coverage";
  cov = callUntilMapped(cov);
  ASSERT_TRUE(cov.response.success) << cov.response.message;
  EXPECT_GT(cov.response.predicted_gain, 0.0);
  EXPECT_GT(cov.response.candidates, 0u);
  ASSERT_EQ(cov.response.joint_solution.position.size(), 6u);
  EXPECT_EQ(cov.response.joint_solution.name[0], "shoulder_pan_joint");
  retrieval_core::JointVector q;
  for (int j = 0; j < 6; ++j) q[j] = cov.response.joint_solution.position[j];
  const Eigen::Vector3d cam = (model.forward(q) * model.tool0ToCameraOptical()).translation();
  const auto& p = cov.response.camera_pose.pose.position;
  EXPECT_LT((cam - Eigen::Vector3d(p.x, p.y, p.z)).norm(), 1e-6);
  EXPECT_EQ(cov.response.camera_pose.header.frame_id, "world");

  SelectViewpoint reg;
  reg.request.mode = "region";
  reg.request.box_min.push_back(point(0.5, -0.2, 0.0));
  reg.request.box_max.push_back(point(0.7, 0.2, 0.2));
  ASSERT_TRUE(call(reg));
  ASSERT_TRUE(reg.response.success) << reg.response.message;
  EXPECT_GT(reg.response.focus.x, 0.5);
  EXPECT_LT(reg.response.focus.x, 0.7);
  EXPECT_GT(reg.response.predicted_gain, 0.0);

  // A region in the known free half gains nothing, and says so.
  SelectViewpoint known = reg;
  known.request.box_min[0] = point(0.05, -0.2, 0.0);
  known.request.box_max[0] = point(0.3, 0.2, 0.2);
  ASSERT_TRUE(call(known));
  EXPECT_FALSE(known.response.success);
  EXPECT_NE(known.response.message.find("no view gains anything"), std::string::npos) << known.response.message;

  SelectViewpoint bad = reg;
  bad.request.box_max[0] = point(0.4, -0.3, 0.2);  // max below min in y
  ASSERT_TRUE(call(bad));
  EXPECT_FALSE(bad.response.success);
  EXPECT_NE(bad.response.message.find("min must be <= max"), std::string::npos) << bad.response.message;
  SelectViewpoint outside;
  outside.request.mode = "region";
  outside.request.cell_centres.push_back(point(2.0, 0.0, 0.1));
  ASSERT_TRUE(call(outside));
  EXPECT_FALSE(outside.response.success);
  EXPECT_NE(outside.response.message.find("outside the cabinet grid"), std::string::npos) << outside.response.message;
  SelectViewpoint empty;
  empty.request.mode = "region";
  ASSERT_TRUE(call(empty));
  EXPECT_FALSE(empty.response.success);

  // A coverage request publishes its frontier clusters.
  SelectViewpoint again;
  again.request.mode = "coverage";
  ASSERT_TRUE(call(again));
  bool seen = false;
  for (int i = 0; i < 50 && !seen; ++i) {
    ros::Duration(0.1).sleep();
    std::lock_guard<std::mutex> lock(marker_mutex);
    seen = frontier;
  }
  EXPECT_TRUE(seen);
}

// What the retrieval server relies on: a request naming a map (by stamp), the arm's joints and a
// seed is answered on that map, waiting for it, exactly as the in-process selector with the
// nodelet's parameters answers on the same map; a map that never comes or was replaced is named.
TEST_F(NodeletTest, ARequestNamingItsMapJointsAndSeedAnswersAsTheInProcessSelector) {
  ros::NodeHandle nh;
  ros::Publisher cab_pub = nh.advertise<retrieval_msgs::Cabinet>("/cabinet", 1, true);
  ros::Publisher map_pub = nh.advertise<retrieval_msgs::Octomap>("/octomap_binary", 1, true);
  const retrieval_core::Cabinet c = cabinet();
  const retrieval_msgs::Cabinet cab = retrieval_ros::toCabinetMsg(c, ros::Time::now());
  cab_pub.publish(cab);
  retrieval_core::WorldModel truth(c, 0.02);  // the front third known free
  for (uint32_t i = 0; i < truth.grid().size(); ++i)
    if (truth.grid().centre(i).x() < 0.25) truth.setState(i, CellState::kFree);
  const auto tree = retrieval_ros::ocTreeFromWorldModel(truth);
  retrieval_msgs::Octomap octo = octomapMsg(*tree);
  // The map as the nodelet reads it, and the selector with the nodelet's parameters (nodelet.test).
  const retrieval_core::WorldModel map = retrieval_ros::worldModelFromOcTree(
      *tree, retrieval_ros::fromCabinetMsg(cab), Eigen::Isometry3d::Identity(), 0.02);
  const retrieval_core::UR5eModel model;
  viewpoint_selection::SelectorParams params;
  params.sampler.candidates = 40;
  params.seed = 7;
  viewpoint_selection::ViewpointSelector local(model, retrieval_core::CameraIntrinsics::wristCamera(0.25), params);
  retrieval_core::JointVector q = model.homeConfiguration();
  q[0] += 0.1;  // not the joints on /joint_states (none are published here)

  SelectViewpoint srv;
  srv.request.mode = "coverage";
  for (int j = 0; j < 6; ++j) {
    srv.request.current_joints.name.push_back(retrieval_core::UR5eModel::jointNames()[j]);
    srv.request.current_joints.position.push_back(q[j]);
  }
  srv.request.seed = 7;
  octo.header.stamp = srv.request.map_stamp = ros::Time::now();
  // Asked before the map is published: the request waits for it.
  SelectViewpoint waited = srv;
  std::thread asker([&] { EXPECT_TRUE(call(waited)); });
  ros::WallDuration(0.5).sleep();
  map_pub.publish(octo);
  asker.join();
  ASSERT_TRUE(waited.response.success) << waited.response.message;
  const viewpoint_selection::Selection expected = local.selectCoverage(map, q);
  ASSERT_TRUE(expected.ok) << expected.message;
  retrieval_core::JointVector got;
  ASSERT_TRUE(retrieval_core::UR5eModel::jointsFromNamed(waited.response.joint_solution.name,
                                                        waited.response.joint_solution.position, &got));
  EXPECT_EQ(got, expected.best.joints);
  EXPECT_EQ(waited.response.predicted_gain, expected.best.gain);
  const auto& pc = waited.response.camera_in_cabinet.position;
  EXPECT_LT((Eigen::Vector3d(pc.x, pc.y, pc.z) - expected.best.camera_in_cabinet.translation()).norm(), 1e-9);

  // The same seed restarts the stream: the same answer again.
  SelectViewpoint again = srv;
  ASSERT_TRUE(call(again));
  ASSERT_TRUE(again.response.success) << again.response.message;
  EXPECT_EQ(again.response.joint_solution.position, waited.response.joint_solution.position);

  // Refused cameras are the request's own: the answer is the in-process selector's with the same
  // refusal, away from the refused camera; the next request without them answers as before.
  SelectViewpoint refused = srv;
  refused.request.refused_cameras.push_back(waited.response.camera_in_cabinet.position);
  ASSERT_TRUE(call(refused));
  ASSERT_TRUE(refused.response.success) << refused.response.message;
  local.refuse(expected.best);
  local.reseed(7);
  const viewpoint_selection::Selection elsewhere = local.selectCoverage(map, q);
  ASSERT_TRUE(elsewhere.ok) << elsewhere.message;
  const auto& rc = refused.response.camera_in_cabinet.position;
  EXPECT_LT((Eigen::Vector3d(rc.x, rc.y, rc.z) - elsewhere.best.camera_in_cabinet.translation()).norm(), 1e-9);
  EXPECT_GE((Eigen::Vector3d(rc.x, rc.y, rc.z) - Eigen::Vector3d(pc.x, pc.y, pc.z)).norm(), params.refused_radius);
  SelectViewpoint forgotten = srv;
  ASSERT_TRUE(call(forgotten));
  EXPECT_EQ(forgotten.response.joint_solution.position, waited.response.joint_solution.position);
  SelectViewpoint not_finite = srv;
  not_finite.request.refused_cameras.resize(1);
  not_finite.request.refused_cameras[0].y = std::nan("");
  ASSERT_TRUE(call(not_finite));
  EXPECT_FALSE(not_finite.response.success);
  EXPECT_NE(not_finite.response.message.find("refused_cameras[0]"), std::string::npos) << not_finite.response.message;

  // A map that never comes, and one that was replaced, are named; bad joints are refused.
  SelectViewpoint future = srv;
  future.request.map_stamp = octo.header.stamp + ros::Duration(100.0);
  ASSERT_TRUE(call(future));
  EXPECT_FALSE(future.response.success);
  EXPECT_NE(future.response.message.find("no map stamped"), std::string::npos) << future.response.message;
  SelectViewpoint old = srv;
  old.request.map_stamp = octo.header.stamp - ros::Duration(1.0);
  ASSERT_TRUE(call(old));
  EXPECT_FALSE(old.response.success);
  EXPECT_NE(old.response.message.find("was replaced"), std::string::npos) << old.response.message;
  SelectViewpoint bad_joints = srv;
  bad_joints.request.current_joints.position.pop_back();
  ASSERT_TRUE(call(bad_joints));
  EXPECT_FALSE(bad_joints.response.success);
  EXPECT_NE(bad_joints.response.message.find("current_joints"), std::string::npos) << bad_joints.response.message;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "vs_nodelet_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
