#include "ros_conversions.h"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <cmath>

namespace ur5e_bullet_sim {

sensor_msgs::PointCloud2 toPointCloud2(const retrieval_core::LabelledCloud& cloud, const std_msgs::Header& header) {
  sensor_msgs::PointCloud2 msg;
  msg.header = header;
  sensor_msgs::PointCloud2Modifier modifier(msg);
  modifier.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                                "z", 1, sensor_msgs::PointField::FLOAT32, "label", 1, sensor_msgs::PointField::UINT32);
  modifier.resize(cloud.points.size());
  msg.height = 1;
  msg.width = static_cast<uint32_t>(cloud.points.size());
  msg.is_dense = true;
  sensor_msgs::PointCloud2Iterator<float> x(msg, "x"), y(msg, "y"), z(msg, "z");
  sensor_msgs::PointCloud2Iterator<uint32_t> label(msg, "label");
  for (size_t i = 0; i < cloud.points.size(); ++i, ++x, ++y, ++z, ++label) {
    *x = cloud.points[i].x();
    *y = cloud.points[i].y();
    *z = cloud.points[i].z();
    *label = cloud.labels[i];
  }
  return msg;
}

sensor_msgs::CameraInfo toCameraInfo(const retrieval_core::CameraIntrinsics& k, const std_msgs::Header& header) {
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = k.width;
  info.height = k.height;
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
  return info;
}

retrieval_msgs::LabelTable toLabelTable(const retrieval_core::Scene& scene, const std_msgs::Header& header) {
  retrieval_msgs::LabelTable table;
  table.header = header;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    retrieval_msgs::ObjectLabel row;
    row.label = static_cast<uint32_t>(retrieval_core::Scene::labelOf(i));
    row.name = scene.objects[i].name;
    row.object_class = scene.objects[i].cls;
    table.labels.push_back(row);
  }
  return table;
}

}  // namespace ur5e_bullet_sim
