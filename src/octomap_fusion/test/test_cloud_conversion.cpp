// The shell's checks on incoming PointCloud2 messages, before a byte is read.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "cloud_conversion.h"

using namespace octomap_fusion;
using sensor_msgs::PointField;

namespace {

PointField field(const std::string& name, uint32_t offset, uint8_t type) {
  PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  return f;
}

// A 3 x 2 organised cloud with x, y, z, label (16 bytes a point).
sensor_msgs::PointCloud2 goodCloud(bool labels = true) {
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = "camera_depth_optical_frame";
  c.width = 3;
  c.height = 2;
  c.fields = {field("x", 0, PointField::FLOAT32), field("y", 4, PointField::FLOAT32), field("z", 8, PointField::FLOAT32)};
  if (labels) c.fields.push_back(field("label", 12, PointField::UINT32));
  c.point_step = 16;
  c.row_step = c.point_step * c.width;
  c.data.resize(c.row_step * c.height);
  for (uint32_t i = 0; i < 6; ++i) {
    const float xyz[3] = {0.1f * i, -0.1f * i, 1.0f + i};
    const uint32_t label = i % 3;
    std::memcpy(&c.data[16 * i], xyz, 12);
    std::memcpy(&c.data[16 * i + 12], &label, 4);
  }
  return c;
}

}  // namespace

TEST(CloudConversion, GoodCloudConvertsWithLabels) {
  retrieval_core::LabelledCloud out;
  ASSERT_EQ(toLabelledCloud(goodCloud(), &out), CloudProblem::kNone);
  ASSERT_EQ(out.points.size(), 6u);
  ASSERT_EQ(out.labels.size(), 6u);
  EXPECT_FLOAT_EQ(out.points[4].x(), 0.4f);
  EXPECT_FLOAT_EQ(out.points[4].z(), 5.0f);
  EXPECT_EQ(out.labels[4], 1u);
  ASSERT_EQ(toLabelledCloud(goodCloud(false), &out), CloudProblem::kNone);
  EXPECT_TRUE(out.labels.empty());  // no label field: the core clusters instead
}

TEST(CloudConversion, RowPaddingIsRespected) {
  sensor_msgs::PointCloud2 c = goodCloud();
  // Re-pack with 8 bytes of padding at the end of every row.
  sensor_msgs::PointCloud2 p = c;
  p.row_step = c.row_step + 8;
  p.data.assign(p.row_step * p.height, 0);
  for (uint32_t r = 0; r < 2; ++r) std::memcpy(&p.data[r * p.row_step], &c.data[r * c.row_step], c.row_step);
  retrieval_core::LabelledCloud out;
  ASSERT_EQ(toLabelledCloud(p, &out), CloudProblem::kNone);
  EXPECT_FLOAT_EQ(out.points[5].z(), 6.0f);
}

TEST(CloudConversion, SizeMismatchIsRefused) {
  std::string why;
  sensor_msgs::PointCloud2 c = goodCloud();
  c.data.pop_back();
  EXPECT_EQ(checkCloud(c, &why), CloudProblem::kSizeMismatch);
  EXPECT_NE(why.find("row_step"), std::string::npos);
  c = goodCloud();
  c.row_step = 40;  // < width * point_step
  c.data.resize(c.row_step * c.height);
  EXPECT_EQ(checkCloud(c), CloudProblem::kSizeMismatch);
  c = goodCloud();
  c.point_step = 0;
  EXPECT_EQ(checkCloud(c), CloudProblem::kSizeMismatch);
  c = goodCloud();
  c.height = 1000000;  // data far too small for the claimed size
  EXPECT_EQ(checkCloud(c), CloudProblem::kSizeMismatch);
}

TEST(CloudConversion, MissingOrMistypedXyzIsRefused) {
  sensor_msgs::PointCloud2 c = goodCloud();
  c.fields.erase(c.fields.begin() + 1);  // no y
  EXPECT_EQ(checkCloud(c), CloudProblem::kMissingFields);
  c = goodCloud();
  c.fields[2].datatype = PointField::FLOAT64;
  EXPECT_EQ(checkCloud(c), CloudProblem::kMissingFields);
  c = goodCloud();
  c.fields[0].offset = 14;  // runs past point_step
  EXPECT_EQ(checkCloud(c), CloudProblem::kMissingFields);
  c = goodCloud();
  c.fields[0].count = 3;
  EXPECT_EQ(checkCloud(c), CloudProblem::kMissingFields);
}

TEST(CloudConversion, LabelOfTheWrongTypeIsRefused) {
  sensor_msgs::PointCloud2 c = goodCloud();
  c.fields[3].datatype = PointField::FLOAT32;
  std::string why;
  EXPECT_EQ(checkCloud(c, &why), CloudProblem::kLabelWrongType);
  EXPECT_NE(why.find("label"), std::string::npos);
  c.fields[3].datatype = PointField::UINT16;
  EXPECT_EQ(checkCloud(c), CloudProblem::kLabelWrongType);
  c = goodCloud();
  c.fields[3].datatype = PointField::INT32;
  EXPECT_EQ(checkCloud(c), CloudProblem::kNone);
}

TEST(CloudConversion, EmptyCloudAndForeignByteOrderAreRefused) {
  sensor_msgs::PointCloud2 c = goodCloud();
  c.width = 0;
  c.row_step = 0;
  c.data.clear();
  EXPECT_EQ(checkCloud(c), CloudProblem::kEmpty);
  c = goodCloud();
  c.is_bigendian = !c.is_bigendian;
  EXPECT_EQ(checkCloud(c), CloudProblem::kBigEndian);
}

TEST(CloudConversion, NanAndInfPointsAreCopiedForTheCoreToCount) {
  sensor_msgs::PointCloud2 c = goodCloud();
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::memcpy(&c.data[0], &nan, 4);
  std::memcpy(&c.data[16 + 8], &inf, 4);
  retrieval_core::LabelledCloud out;
  ASSERT_EQ(toLabelledCloud(c, &out), CloudProblem::kNone);
  EXPECT_TRUE(std::isnan(out.points[0].x()));
  EXPECT_TRUE(std::isinf(out.points[1].z()));
}
