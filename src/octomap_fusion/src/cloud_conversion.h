// PointCloud2 -> LabelledCloud with every check made before a byte is read (a malformed cloud
// segfaults pcl::fromROSMsg in several well-known packages). Part of the ROS shell.
#pragma once

#include <sensor_msgs/PointCloud2.h>

#include <string>

#include "retrieval_core/labelled_cloud.h"

namespace octomap_fusion {

enum class CloudProblem {
  kNone,
  kEmpty,           // width * height == 0 or no data
  kSizeMismatch,    // data.size() != row_step * height, or row_step < width * point_step
  kMissingFields,   // no FLOAT32 x, y, z (count 1) inside point_step
  kLabelWrongType,  // a `label` field that is not UINT32/INT32 with count 1 inside point_step
  kBigEndian,       // byte order other than this machine's
};

const char* problemName(CloudProblem problem);

// kNone when the cloud can be read safely; `why` says what is wrong otherwise.
CloudProblem checkCloud(const sensor_msgs::PointCloud2& msg, std::string* why = nullptr);

// Copies x, y, z (NaN/inf kept: the core filters and counts them) and, when present, the label
// field. Returns checkCloud's verdict; `out` is filled only when it is kNone.
CloudProblem toLabelledCloud(const sensor_msgs::PointCloud2& msg, retrieval_core::LabelledCloud* out,
                             std::string* why = nullptr);

}  // namespace octomap_fusion
