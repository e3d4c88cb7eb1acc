#include "cloud_conversion.h"

#include <cstring>

namespace octomap_fusion {

namespace {

const sensor_msgs::PointField* field(const sensor_msgs::PointCloud2& msg, const std::string& name) {
  for (const auto& f : msg.fields)
    if (f.name == name) return &f;
  return nullptr;
}

bool fits(const sensor_msgs::PointField& f, uint32_t point_step) {
  return f.count == 1 && static_cast<uint64_t>(f.offset) + 4 <= point_step;
}

bool hostIsBigEndian() {
  const uint16_t one = 1;
  uint8_t first;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

}  // namespace

const char* problemName(CloudProblem p) {
  switch (p) {
    case CloudProblem::kNone: return "ok";
    case CloudProblem::kEmpty: return "empty cloud";
    case CloudProblem::kSizeMismatch: return "size mismatch";
    case CloudProblem::kMissingFields: return "missing x/y/z fields";
    case CloudProblem::kLabelWrongType: return "label field of the wrong type";
    case CloudProblem::kBigEndian: return "foreign byte order";
  }
  return "unknown";
}

CloudProblem checkCloud(const sensor_msgs::PointCloud2& msg, std::string* why) {
  const auto fail = [why](CloudProblem p, const std::string& text) {
    if (why) *why = text;
    return p;
  };
  const uint64_t width = msg.width, height = msg.height;
  if (width * height == 0 || msg.data.empty()) return fail(CloudProblem::kEmpty, "empty cloud (no points)");
  if (static_cast<uint64_t>(msg.row_step) * height != msg.data.size())
    return fail(CloudProblem::kSizeMismatch, "data has " + std::to_string(msg.data.size()) + " bytes but row_step * height = " +
                                                 std::to_string(static_cast<uint64_t>(msg.row_step) * height));
  if (msg.point_step == 0 || static_cast<uint64_t>(msg.point_step) * width > msg.row_step)
    return fail(CloudProblem::kSizeMismatch, "row_step " + std::to_string(msg.row_step) + " < width * point_step = " +
                                                 std::to_string(static_cast<uint64_t>(msg.point_step) * width));
  for (const char* name : {"x", "y", "z"}) {
    const sensor_msgs::PointField* f = field(msg, name);
    if (!f || f->datatype != sensor_msgs::PointField::FLOAT32 || !fits(*f, msg.point_step))
      return fail(CloudProblem::kMissingFields, std::string("no float32 field '") + name + "' inside point_step");
  }
  if (const sensor_msgs::PointField* f = field(msg, "label")) {
    if ((f->datatype != sensor_msgs::PointField::UINT32 && f->datatype != sensor_msgs::PointField::INT32) ||
        !fits(*f, msg.point_step))
      return fail(CloudProblem::kLabelWrongType, "field 'label' must be a single uint32 or int32 (datatype " +
                                                     std::to_string(f->datatype) + ", count " + std::to_string(f->count) + ")");
  }
  if (static_cast<bool>(msg.is_bigendian) != hostIsBigEndian())
    return fail(CloudProblem::kBigEndian, "cloud byte order differs from this machine's");
  return CloudProblem::kNone;
}

CloudProblem toLabelledCloud(const sensor_msgs::PointCloud2& msg, retrieval_core::LabelledCloud* out, std::string* why) {
  const CloudProblem p = checkCloud(msg, why);
  if (p != CloudProblem::kNone) return p;
  const uint32_t ox = field(msg, "x")->offset, oy = field(msg, "y")->offset, oz = field(msg, "z")->offset;
  const sensor_msgs::PointField* label = field(msg, "label");
  out->points.clear();
  out->labels.clear();
  out->points.reserve(static_cast<size_t>(msg.width) * msg.height);
  if (label) out->labels.reserve(out->points.capacity());
  for (uint32_t r = 0; r < msg.height; ++r)
    for (uint32_t c = 0; c < msg.width; ++c) {
      const uint8_t* pt = msg.data.data() + static_cast<size_t>(r) * msg.row_step + static_cast<size_t>(c) * msg.point_step;
      float x, y, z;
      std::memcpy(&x, pt + ox, 4);
      std::memcpy(&y, pt + oy, 4);
      std::memcpy(&z, pt + oz, 4);
      out->points.emplace_back(x, y, z);
      if (label) {
        uint32_t l;
        std::memcpy(&l, pt + label->offset, 4);  // int32 labels are never negative in practice; kept bitwise
        out->labels.push_back(l);
      }
    }
  return CloudProblem::kNone;
}

}  // namespace octomap_fusion
