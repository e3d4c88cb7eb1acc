// libFuzzer target: any PointCloud2 (sizes, fields, bytes all from the fuzzer; cloud_layout.h) through what the
// fusion node does with a cloud from /camera/depth/points: octomap_fusion::toLabelledCloud (the
// checks before a byte is read, then the copy), and for an accepted cloud Fusion::insert (filtering,
// ray insertion, segmentation and shape fitting) from fuzz_world.h's camera pose.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cloud_conversion.h"  // octomap_fusion's shell (private: through the octomap_fusion_server target)
#include "cloud_layout.h"
#include "fuzz_world.h"
#include "octomap_fusion/fusion.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  retrieval_fuzz::FuzzInput in(data, size);
  const sensor_msgs::PointCloud2 msg = retrieval_fuzz::decodeCloud(&in);
  retrieval_core::LabelledCloud cloud;
  std::string why;
  const octomap_fusion::CloudProblem problem = octomap_fusion::toLabelledCloud(msg, &cloud, &why);
  if (problem != octomap_fusion::CloudProblem::kNone) {
    FUZZ_CHECK(!why.empty());
    return 0;
  }
  const uint64_t points = static_cast<uint64_t>(msg.width) * msg.height;
  FUZZ_CHECK(cloud.points.size() == points);
  FUZZ_CHECK(cloud.labels.empty() || cloud.labels.size() == points);

  octomap_fusion::FusionParams params;  // the node's defaults, on a coarser grid (faster runs)
  params.resolution = 0.02;
  octomap_fusion::Fusion fusion(retrieval_fuzz::fuzzScene().cabinet, params);
  const octomap_fusion::InsertReport report = fusion.insert(cloud, retrieval_fuzz::cameraInCabinet());
  FUZZ_CHECK(report.accepted || !report.error.empty());
  const double coverage = fusion.map().coverage();
  FUZZ_CHECK(coverage >= 0.0 && coverage <= 1.0);
  return 0;
}
