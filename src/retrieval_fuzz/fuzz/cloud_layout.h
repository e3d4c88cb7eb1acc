// How fuzz_cloud reads a PointCloud2 from the fuzzer's bytes, and the inverse the seed writer uses:
// height, width, point_step, row_step (uint32 each), is_bigendian, is_dense, the number of fields
// (uint8 each), per field a name (a byte picking x/y/z/label/rgb, or 200+ then a short string),
// offset, datatype, count; then the data bytes.
#pragma once

#include <sensor_msgs/PointCloud2.h>

#include <cstring>
#include <string>

#include "fuzz_input.h"

namespace retrieval_fuzz {

inline const char* const kCloudFieldNames[] = {"x", "y", "z", "label", "rgb"};
constexpr uint8_t kFirstFreeFieldName = 200;  // name bytes below pick a known name (byte % 5)

inline sensor_msgs::PointCloud2 decodeCloud(FuzzInput* in) {
  sensor_msgs::PointCloud2 msg;
  msg.header.frame_id = "camera_depth_optical_frame";
  msg.height = in->take<uint32_t>();
  msg.width = in->take<uint32_t>();
  msg.point_step = in->take<uint32_t>();
  msg.row_step = in->take<uint32_t>();
  msg.is_bigendian = in->take<uint8_t>() & 1;
  msg.is_dense = in->take<uint8_t>() & 1;
  const int fields = in->take<uint8_t>() % 8;
  for (int i = 0; i < fields; ++i) {
    sensor_msgs::PointField f;
    const uint8_t pick = in->take<uint8_t>();
    f.name = pick < kFirstFreeFieldName ? kCloudFieldNames[pick % 5] : in->takeString(8);
    f.offset = in->take<uint32_t>();
    f.datatype = in->take<uint8_t>();
    f.count = in->take<uint32_t>();
    msg.fields.push_back(f);
  }
  const std::string bytes = in->rest();
  msg.data.assign(bytes.begin(), bytes.end());
  return msg;
}

// Fields must be named from kCloudFieldNames, at most 7 of them.
inline std::string encodeCloud(const sensor_msgs::PointCloud2& msg) {
  std::string out;
  const auto put = [&out](const auto& value) { out.append(reinterpret_cast<const char*>(&value), sizeof(value)); };
  put(msg.height);
  put(msg.width);
  put(msg.point_step);
  put(msg.row_step);
  put(msg.is_bigendian);
  put(msg.is_dense);
  put(static_cast<uint8_t>(msg.fields.size()));
  for (const auto& f : msg.fields) {
    uint8_t pick = 0;
    while (pick < 5 && f.name != kCloudFieldNames[pick]) ++pick;
    put(pick);
    put(f.offset);
    put(f.datatype);
    put(f.count);
  }
  out.append(msg.data.begin(), msg.data.end());
  return out;
}

}  // namespace retrieval_fuzz
