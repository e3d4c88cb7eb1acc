// libFuzzer target: any retrieval_msgs/Octomap resolution and data through the decoding the
// viewpoint nodelet and the retrieval server apply to /octomap_binary (readBinaryTree, then the
// tree sampled onto the cabinet grid). Kept to those two calls so it follows them if they move.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.h"
#include "fuzz_world.h"
#include "retrieval_ros/octree_conversion.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  retrieval_fuzz::FuzzInput in(data, size);
  const double resolution = in.take<double>();  // Octomap.resolution, as sent
  const std::string bytes = in.rest();          // Octomap.data
  std::string error;
  const auto tree = retrieval_ros::readBinaryTree(bytes, resolution, &error);
  if (!tree) {
    FUZZ_CHECK(!error.empty());
    return 0;
  }
  const retrieval_core::WorldModel map = retrieval_ros::worldModelFromOcTree(
      *tree, retrieval_fuzz::fuzzScene().cabinet, Eigen::Isometry3d::Identity(), 0.05);  // coarse: fast runs
  const double coverage = map.coverage();
  FUZZ_CHECK(coverage >= 0.0 && coverage <= 1.0);
  return 0;
}
