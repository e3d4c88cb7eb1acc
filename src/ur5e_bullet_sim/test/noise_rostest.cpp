// rostest (sim_noise.test): the driver's ~noise/* parameters give the clouds the in-process
// simulator gives with the same CameraNoise, bit for bit, capture after capture.
#include <gtest/gtest.h>
#include <retrieval_msgs/Capture.h>
#include <ros/ros.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <memory>

#include "retrieval_core/scene_file.h"
#include "ur5e_bullet_sim/sim_world.h"
#include "ur5e_bullet_sim/ur5e_arm.h"

using namespace ur5e_bullet_sim;

TEST(SimNoise, DriverCloudsAreTheInProcessNoisyClouds) {
  ros::NodeHandle nh;
  CameraNoise noise;
  int seed = 0;
  ASSERT_TRUE(nh.getParam("sim/noise/depth_sigma", noise.depth_sigma));
  ASSERT_TRUE(nh.getParam("sim/noise/dropout", noise.dropout));
  ASSERT_TRUE(nh.getParam("sim/noise/label_error", noise.label_error));
  ASSERT_TRUE(nh.getParam("sim/noise/seed", seed));
  noise.seed = static_cast<uint64_t>(seed);
  std::string scene_file;
  ASSERT_TRUE(ros::param::get("~scene_file", scene_file));
  SimWorld world(retrieval_core::loadSceneFile(scene_file), std::make_shared<UR5eArm>());  // at home, as the driver
  world.setCameraNoise(noise);
  const auto k = retrieval_core::CameraIntrinsics::wristCamera(0.25);  // the driver's ~resolution_scale default
  const auto exact = world.render(k);
  size_t exact_returns = 0;
  for (float z : exact.depth) exact_returns += z > 0.0f;

  ros::ServiceClient capture = nh.serviceClient<retrieval_msgs::Capture>("sim/capture");
  ASSERT_TRUE(capture.waitForExistence(ros::Duration(30.0)));
  for (int shot = 0; shot < 2; ++shot) {
    SCOPED_TRACE("capture " + std::to_string(shot));
    retrieval_msgs::Capture srv;
    ASSERT_TRUE(capture.call(srv));
    ASSERT_TRUE(srv.response.success) << srv.response.message;
    const auto expected = world.capture(k);
    const auto& cloud = srv.response.cloud;
    ASSERT_EQ(static_cast<size_t>(cloud.width) * cloud.height, expected.points.size());
    // About 20 % of the returns dropped: the noise is on.
    EXPECT_NEAR(static_cast<double>(expected.points.size()) / exact_returns, 0.8, 0.02);
    sensor_msgs::PointCloud2ConstIterator<float> x(cloud, "x");
    sensor_msgs::PointCloud2ConstIterator<uint32_t> label(cloud, "label");
    for (size_t i = 0; i < expected.points.size(); ++i, ++x, ++label) {
      ASSERT_EQ(Eigen::Vector3f(x[0], x[1], x[2]), expected.points[i]) << "point " << i;
      ASSERT_EQ(*label, expected.labels[i]) << "point " << i;
    }
  }
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "sim_noise_rostest");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const int result = RUN_ALL_TESTS();
  ros::shutdown();
  return result;
}
