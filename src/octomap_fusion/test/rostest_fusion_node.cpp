// The node (or nodelet) in a live ROS graph: a good cloud makes a map; every bad input is refused
// or filtered with its counter on ~stats, the node stays up and the map is unchanged; the
// services answer. Clouds come from the synthetic camera through static tf.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <cstring>
#include <functional>
#include <limits>

#include "retrieval_msgs/Cabinet.h"
#include "retrieval_msgs/DetectedObjectArray.h"
#include "retrieval_msgs/FusionStats.h"
#include "retrieval_msgs/LabelTable.h"
#include "retrieval_msgs/ObjectPicked.h"
#include "retrieval_msgs/ObjectPlaced.h"
#include "retrieval_msgs/Octomap.h"
#include "retrieval_msgs/RegionCoverage.h"
#include "retrieval_msgs/SetFusionTarget.h"
#include "synthetic_camera.h"

using sensor_msgs::PointField;

namespace {

const std::string kNode = "/octomap_fusion/";

struct Graph {
  ros::NodeHandle nh;
  ros::Publisher cloud_pub, cabinet_pub, label_pub;
  ros::Subscriber stats_sub, map_sub, objects_sub;
  tf2_ros::StaticTransformBroadcaster tf;
  retrieval_msgs::FusionStats::ConstPtr stats;
  retrieval_msgs::Octomap::ConstPtr map;
  retrieval_msgs::DetectedObjectArray::ConstPtr objects;
  size_t maps = 0;
  retrieval_core::Scene scene = octomap_fusion_test::benchScene(false);
  Eigen::Isometry3d camera = octomap_fusion_test::lookAt({-0.15, 0.0, 0.35}, {0.35, 0.0, 0.05});
  retrieval_msgs::Cabinet cabinet;  // as published
  bool ready = false;

  void setUp() {
    if (ready) return;
    cloud_pub = nh.advertise<sensor_msgs::PointCloud2>("/camera/depth/points", 10);
    cabinet_pub = nh.advertise<retrieval_msgs::Cabinet>("/cabinet", 1, true);
    label_pub = nh.advertise<retrieval_msgs::LabelTable>("/label_table", 1, true);
    stats_sub = nh.subscribe<retrieval_msgs::FusionStats>(kNode + "stats", 10, [this](const auto& m) { stats = m; });
    map_sub = nh.subscribe<retrieval_msgs::Octomap>("/octomap_binary", 10, [this](const auto& m) { map = m, ++maps; });
    objects_sub = nh.subscribe<retrieval_msgs::DetectedObjectArray>("/detected_objects", 10, [this](const auto& m) { objects = m; });
    // world -> cabinet (the cabinet's pose) and cabinet -> the test camera.
    geometry_msgs::TransformStamped cab = tf2::eigenToTransform(scene.cabinet.pose());
    cab.header.frame_id = "world";
    cab.child_frame_id = "cabinet";
    geometry_msgs::TransformStamped cam = tf2::eigenToTransform(camera);
    cam.header.frame_id = "cabinet";
    cam.child_frame_id = "test_camera";
    cab.header.stamp = cam.header.stamp = ros::Time::now();
    tf.sendTransform(std::vector<geometry_msgs::TransformStamped>{cab, cam});
    retrieval_msgs::Cabinet c;
    c.header.frame_id = "cabinet";
    c.pose = tf2::toMsg(scene.cabinet.pose());
    c.depth = scene.cabinet.depth;
    c.width = scene.cabinet.width;
    c.height = scene.cabinet.height;
    c.wall_thickness = scene.cabinet.wall_thickness;
    cabinet_pub.publish(c);
    cabinet = c;
    retrieval_msgs::LabelTable t;
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      retrieval_msgs::ObjectLabel l;
      l.label = retrieval_core::Scene::labelOf(i);
      l.name = scene.objects[i].name;
      l.object_class = scene.objects[i].cls;
      t.labels.push_back(l);
    }
    label_pub.publish(t);
    ASSERT_TRUE(ros::service::waitForService(kNode + "coverage", ros::Duration(20.0)));
    ASSERT_TRUE(waitFor([&] { return map != nullptr && cloud_pub.getNumSubscribers() > 0; }, 20.0));
    ready = true;
  }

  bool waitFor(const std::function<bool()>& done, double timeout) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      if (done()) return true;
      ros::WallDuration(0.01).sleep();
    }
    return done();
  }

  double coverage() {
    retrieval_msgs::RegionCoverage srv;
    srv.request.whole_cabinet = true;
    EXPECT_TRUE(ros::service::call(kNode + "coverage", srv));
    EXPECT_TRUE(srv.response.success);
    return srv.response.coverage;
  }

  sensor_msgs::PointCloud2 cloud(const retrieval_core::LabelledCloud& lc, const std::string& frame = "test_camera") {
    sensor_msgs::PointCloud2 c;
    c.header.frame_id = frame;
    c.header.stamp = ros::Time::now();
    c.height = 1;
    c.width = static_cast<uint32_t>(lc.points.size());
    auto f = [](const char* name, uint32_t offset, uint8_t type) {
      PointField p;
      p.name = name, p.offset = offset, p.datatype = type, p.count = 1;
      return p;
    };
    c.fields = {f("x", 0, PointField::FLOAT32), f("y", 4, PointField::FLOAT32), f("z", 8, PointField::FLOAT32),
                f("label", 12, PointField::UINT32)};
    c.point_step = 16;
    c.row_step = c.point_step * c.width;
    c.data.resize(c.row_step);
    for (size_t i = 0; i < lc.points.size(); ++i) {
      std::memcpy(&c.data[16 * i], lc.points[i].data(), 12);
      std::memcpy(&c.data[16 * i + 12], &lc.labels[i], 4);
    }
    return c;
  }
  sensor_msgs::PointCloud2 goodCloud() { return cloud(octomap_fusion_test::render(scene, camera)); }

  // Publishes `msg` and waits until `counter` of the stats grows; the map must not change.
  void expectRefused(const sensor_msgs::PointCloud2& msg, uint64_t retrieval_msgs::FusionStats::*counter, int copies = 1) {
    ASSERT_TRUE(waitFor([&] { return stats != nullptr; }, 10.0));
    const uint64_t before = (*stats).*counter, inserted = stats->clouds_inserted;
    const size_t maps_before = maps;
    const double cov = coverage();
    for (int i = 0; i < copies; ++i) {
      cloud_pub.publish(msg);
      ros::WallDuration(0.05).sleep();
    }
    EXPECT_TRUE(waitFor([&] { return (*stats).*counter > before; }, 10.0));
    EXPECT_EQ(stats->clouds_inserted, inserted);
    EXPECT_EQ(maps, maps_before);
    EXPECT_DOUBLE_EQ(coverage(), cov);  // the node is up and the map unchanged
  }
};

Graph* g = nullptr;

}  // namespace

TEST(FusionNode, AGoodCloudMakesAMapAndObjects) {
  g->setUp();
  const size_t maps = g->maps;
  g->cloud_pub.publish(g->goodCloud());
  ASSERT_TRUE(g->waitFor([&] { return g->maps > maps && g->objects && !g->objects->objects.empty(); }, 20.0));
  EXPECT_TRUE(g->map->binary);
  EXPECT_EQ(g->map->header.frame_id, "cabinet");
  EXPECT_DOUBLE_EQ(g->map->resolution, 0.01);
  EXPECT_GT(g->map->data.size(), 1000u);
  EXPECT_GT(g->coverage(), 0.2);
  ASSERT_TRUE(g->waitFor([&] { return g->stats && g->stats->clouds_inserted >= 1; }, 10.0));
  for (const auto& o : g->objects->objects) {
    const auto& truth = g->scene.objects[o.label - 1];
    EXPECT_EQ(o.object_class, truth.cls);
    EXPECT_LT(std::hypot(o.pose.position.x - truth.pose.x, o.pose.position.y - truth.pose.y), 0.02) << truth.name;
  }
}

TEST(FusionNode, TheTargetIsFlaggedOnceEnoughOfItIsSeen) {
  g->setUp();
  retrieval_msgs::SetFusionTarget t;
  t.request.name_or_class = "soup_can";  // the bench scene's two cans, well in view
  ASSERT_TRUE(ros::service::call(kNode + "set_target", t));
  EXPECT_TRUE(t.response.success);
  ASSERT_TRUE(g->waitFor([&] {
    size_t flagged = 0;
    for (const auto& o : g->objects->objects) flagged += o.is_target && o.object_class == "soup_can";
    return flagged == 2;
  }, 10.0));
  t.request.name_or_class = "";
  ASSERT_TRUE(ros::service::call(kNode + "set_target", t));
  ASSERT_TRUE(g->waitFor([&] {
    for (const auto& o : g->objects->objects)
      if (o.is_target) return false;
    return true;
  }, 10.0));
}

TEST(FusionNode, SizeMismatchIsRefused) {
  g->setUp();
  sensor_msgs::PointCloud2 c = g->goodCloud();
  c.data.resize(c.data.size() - 7);
  g->expectRefused(c, &retrieval_msgs::FusionStats::refused_size_mismatch);
  c = g->goodCloud();
  c.row_step -= 16;
  g->expectRefused(c, &retrieval_msgs::FusionStats::refused_size_mismatch);
}

TEST(FusionNode, ACloudOverMaxCloudPointsIsRefused) {
  g->setUp();
  sensor_msgs::PointCloud2 c = g->goodCloud();
  const int max_points = 100000;  // fusion_node.test's octomap_fusion/max_cloud_points
  ASSERT_LE(static_cast<int>(c.width * c.height), max_points);
  c.height = 1;
  c.width = max_points + 1;
  c.row_step = c.point_step * c.width;
  c.data.assign(c.row_step, 0);
  g->expectRefused(c, &retrieval_msgs::FusionStats::refused_too_large);
}

TEST(FusionNode, MissingXyzIsRefused) {
  g->setUp();
  sensor_msgs::PointCloud2 c = g->goodCloud();
  c.fields.erase(c.fields.begin() + 2);
  g->expectRefused(c, &retrieval_msgs::FusionStats::refused_missing_fields);
}

TEST(FusionNode, LabelOfTheWrongTypeIsRefused) {
  g->setUp();
  sensor_msgs::PointCloud2 c = g->goodCloud();
  c.fields[3].datatype = PointField::FLOAT32;
  g->expectRefused(c, &retrieval_msgs::FusionStats::refused_label_type);
}

TEST(FusionNode, EmptyCloudIsRefused) {
  g->setUp();
  retrieval_core::LabelledCloud none;
  g->expectRefused(g->cloud(none), &retrieval_msgs::FusionStats::refused_empty);
}

TEST(FusionNode, AllNanCloudIsRefusedAndNanPointsAreCounted) {
  g->setUp();
  retrieval_core::LabelledCloud bad;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  bad.points = {{nan, 0.f, 1.f}, {0.f, inf, 1.f}, {nan, nan, nan}};
  bad.labels = {1, 1, 0};
  const uint64_t nonfinite = g->stats->points_non_finite;
  g->expectRefused(g->cloud(bad), &retrieval_msgs::FusionStats::refused_no_valid_points);
  EXPECT_EQ(g->stats->points_non_finite, nonfinite + 3);
  // Mixed in with good points they are filtered out and counted, and the rest is used.
  retrieval_core::LabelledCloud mixed = octomap_fusion_test::render(g->scene, g->camera);
  mixed.points.insert(mixed.points.end(), bad.points.begin(), bad.points.end());
  mixed.labels.insert(mixed.labels.end(), bad.labels.begin(), bad.labels.end());
  const uint64_t inserted = g->stats->clouds_inserted;
  g->cloud_pub.publish(g->cloud(mixed));
  EXPECT_TRUE(g->waitFor([&] { return g->stats->clouds_inserted > inserted; }, 10.0));
  EXPECT_EQ(g->stats->points_non_finite, nonfinite + 6);
}

TEST(FusionNode, UnknownFrameIsRefused) {
  g->setUp();
  // The tf filter holds clouds it cannot transform yet; a full queue drops them (queue size 1 here).
  g->expectRefused(g->cloud(octomap_fusion_test::render(g->scene, g->camera), "no_such_frame"),
                   &retrieval_msgs::FusionStats::refused_unknown_frame, 3);
  g->expectRefused(g->cloud(octomap_fusion_test::render(g->scene, g->camera), ""),
                   &retrieval_msgs::FusionStats::refused_unknown_frame);
}

TEST(FusionNode, ACloudWaitingForItsTransformIsReportedThenRefusedWithTheFramesNamed) {
  g->setUp();
  // Held by the tf filter (nothing knows the frame): ~stats says which transform it waits for.
  const sensor_msgs::PointCloud2 held = g->cloud(octomap_fusion_test::render(g->scene, g->camera), "camera_nowhere");
  g->cloud_pub.publish(held);
  EXPECT_TRUE(g->waitFor([&] { return g->stats->waiting_for.find("tf camera_nowhere -> cabinet") == 0; }, 10.0))
      << "~stats waiting_for: '" << g->stats->waiting_for << "'";
  // The next cloud pushes it out of the filter's queue (size 1 here): refused, frames and stamp named.
  g->expectRefused(g->cloud(octomap_fusion_test::render(g->scene, g->camera), "camera_nowhere"),
                   &retrieval_msgs::FusionStats::refused_unknown_frame);
  EXPECT_NE(g->stats->last_refusal.find("'camera_nowhere' to 'cabinet'"), std::string::npos) << g->stats->last_refusal;
  EXPECT_EQ(g->stats->last_refusal_stamp, held.header.stamp);
}

TEST(FusionNode, StaleStampIsRefused) {
  g->setUp();
  sensor_msgs::PointCloud2 c = g->goodCloud();
  c.header.stamp = ros::Time::now() - ros::Duration(60.0);  // max_cloud_age is 10 s
  g->expectRefused(c, &retrieval_msgs::FusionStats::refused_stale);
  EXPECT_NE(g->stats->last_refusal.find("max_cloud_age"), std::string::npos) << g->stats->last_refusal;
  EXPECT_EQ(g->stats->last_refusal_stamp, c.header.stamp);
}

TEST(FusionNode, PickAndPlaceServices) {
  g->setUp();
  retrieval_msgs::ObjectPicked pick;
  pick.request.label = 99;
  ASSERT_TRUE(ros::service::call(kNode + "object_picked", pick));
  EXPECT_FALSE(pick.response.success);
  EXPECT_NE(pick.response.message.find("99"), std::string::npos);
  pick.request.label = 1;
  ASSERT_TRUE(ros::service::call(kNode + "object_picked", pick));
  EXPECT_TRUE(pick.response.success) << pick.response.message;
  ASSERT_TRUE(g->waitFor([&] {
    for (const auto& o : g->objects->objects)
      if (o.label == 1) return false;
    return true;
  }, 10.0));
  retrieval_msgs::ObjectPlaced place;
  place.request.label = 1;
  place.request.pose.x = 5.0;  // outside the cabinet
  ASSERT_TRUE(ros::service::call(kNode + "object_placed", place));
  EXPECT_FALSE(place.response.success);
  place.request.pose.x = 0.12;
  place.request.pose.y = 0.3;
  ASSERT_TRUE(ros::service::call(kNode + "object_placed", place));
  EXPECT_TRUE(place.response.success) << place.response.message;
  ASSERT_TRUE(g->waitFor([&] {
    for (const auto& o : g->objects->objects)
      if (o.label == 1) return std::abs(o.pose.position.x - 0.12) < 1e-6;
    return false;
  }, 10.0));
  retrieval_msgs::RegionCoverage box;
  box.request.min.x = 0.0, box.request.min.y = -0.1, box.request.min.z = 0.0;
  box.request.max.x = 0.05, box.request.max.y = 0.1, box.request.max.z = 0.1;
  ASSERT_TRUE(ros::service::call(kNode + "coverage", box));
  EXPECT_TRUE(box.response.success);
  EXPECT_EQ(box.response.cells, 5u * 20u * 10u);
  box.request.max.x = -1.0;  // min > max
  ASSERT_TRUE(ros::service::call(kNode + "coverage", box));
  EXPECT_FALSE(box.response.success);
}

TEST(FusionNode, ResetClearsTheMap) {
  g->setUp();
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::call(kNode + "reset", reset));
  EXPECT_TRUE(reset.response.success);
  EXPECT_DOUBLE_EQ(g->coverage(), 0.0);
  EXPECT_TRUE(g->waitFor([&] { return g->objects && g->objects->objects.empty(); }, 10.0));
}

TEST(FusionNode, ACloudWithoutLabelsIsClustered) {
  g->setUp();
  sensor_msgs::PointCloud2 c = g->goodCloud();
  c.fields.pop_back();  // no label field (its bytes stay as padding)
  const uint64_t inserted = g->stats->clouds_inserted;
  g->cloud_pub.publish(c);
  ASSERT_TRUE(g->waitFor([&] { return g->stats->clouds_inserted > inserted && !g->objects->objects.empty(); }, 10.0));
  for (const auto& o : g->objects->objects) {
    EXPECT_GE(o.label, 1000000u);
    EXPECT_EQ(o.object_class, "unknown");
  }
  EXPECT_GE(g->objects->objects.size(), 4u);
}

// The driver stamps /cabinet at each scene load: a new scene in a cabinet of the same size resets
// the map (it was kept, and a goal right after ~load_scene ran on the old scene's map), the same
// message again (a latched repeat) keeps it, and ~stats names the cabinet the map is of.
TEST(FusionNode, ANewSceneInACabinetOfTheSameSizeResetsTheMap) {
  g->setUp();
  const uint64_t inserted = g->stats->clouds_inserted;
  g->cloud_pub.publish(g->goodCloud());
  ASSERT_TRUE(g->waitFor([&] { return g->stats->clouds_inserted > inserted; }, 10.0));
  ASSERT_GT(g->coverage(), 0.1);
  EXPECT_EQ(g->stats->cabinet_stamp, g->cabinet.header.stamp);
  const size_t maps = g->maps;
  g->cabinet_pub.publish(g->cabinet);  // the same message again: nothing happens
  retrieval_msgs::Cabinet next = g->cabinet;
  next.header.stamp = ros::Time::now();
  g->cabinet_pub.publish(next);
  ASSERT_TRUE(g->waitFor([&] { return g->stats->cabinet_stamp == next.header.stamp; }, 10.0));
  EXPECT_DOUBLE_EQ(g->coverage(), 0.0);
  EXPECT_TRUE(g->waitFor([&] { return g->maps > maps; }, 5.0));
  EXPECT_EQ(g->maps, maps + 1);  // the new cabinet's empty map; none for the repeat
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fusion_node_test");
  ros::NodeHandle nh;
  Graph graph;
  g = &graph;
  return RUN_ALL_TESTS();
}
