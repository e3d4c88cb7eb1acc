// Writes the binary seed corpora of the cloud and map targets (and generated scene files) into
// corpus/<target>/: clouds as the driver publishes them (x, y, z, label, unorganised) and in other
// legal layouts, rendered by the simulator's camera from fuzz_world.h's pose; the map fusion makes
// of them, as /octomap_binary carries it. Usage: retrieval_fuzz_write_seeds CORPUS_DIR
#include <octomap/OcTree.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "cloud_layout.h"
#include "fuzz_world.h"
#include "octomap_fusion/fusion.h"
#include "octomap_fusion/octree_export.h"
#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"
#include "ur5e_bullet_sim/ray_caster.h"
#include "ur5e_bullet_sim/sim_world.h"
#include "ur5e_bullet_sim/ur5e_arm.h"

namespace {

namespace fs = std::filesystem;
using sensor_msgs::PointField;

void write(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  std::printf("%s: %zu bytes\n", file.c_str(), bytes.size());
}

PointField field(const std::string& name, uint32_t offset, uint8_t type) {
  PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  return f;
}

// The cloud packed `point_step` bytes a point (x, y, z first, then the label when `labels`), rows of
// `width` points padded by `row_padding` bytes.
sensor_msgs::PointCloud2 pack(const retrieval_core::LabelledCloud& cloud, uint32_t width, bool labels,
                              uint32_t point_step, uint32_t row_padding) {
  sensor_msgs::PointCloud2 msg;
  msg.width = width;
  msg.height = static_cast<uint32_t>(cloud.points.size() / width);
  msg.fields = {field("x", 0, PointField::FLOAT32), field("y", 4, PointField::FLOAT32),
                field("z", 8, PointField::FLOAT32)};
  if (labels) msg.fields.push_back(field("label", 12, PointField::UINT32));
  msg.point_step = point_step;
  msg.row_step = point_step * width + row_padding;
  msg.data.assign(static_cast<size_t>(msg.row_step) * msg.height, 0);
  for (uint32_t i = 0; i < msg.width * msg.height; ++i) {
    uint8_t* p = &msg.data[(i / width) * msg.row_step + (i % width) * point_step];
    std::memcpy(p, cloud.points[i].data(), 12);
    if (labels) std::memcpy(p + 12, &cloud.labels[i], 4);
  }
  return msg;
}

std::string withResolution(double resolution, const std::string& data) {
  std::string out(reinterpret_cast<const char*>(&resolution), sizeof(resolution));
  return out + data;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR\n", argv[0]);
    return 2;
  }
  const fs::path root(argv[1]);
  for (const char* target : {"scene_file", "cloud", "octomap"}) fs::create_directories(root / target);

  const retrieval_core::Scene& scene = retrieval_fuzz::fuzzScene();
  write(root / "scene_file" / "fuzz_world.yaml", retrieval_core::sceneToYaml(scene));
  using retrieval_core::SceneSize;
  const auto generated = [](uint64_t seed, SceneSize size) {
    return retrieval_core::sceneToYaml(retrieval_core::generateScene(seed, size, retrieval_core::SceneStyle::kPaper));
  };
  write(root / "scene_file" / "generated_small_3.yaml", generated(3, SceneSize::kSmall));
  write(root / "scene_file" / "generated_large_4.yaml", generated(4, SceneSize::kLarge));

  // A 24 x 14 capture: small seeds keep the fuzzer fast, and every object is in view.
  const ur5e_bullet_sim::SimWorld world(scene, std::make_shared<ur5e_bullet_sim::UR5eArm>());
  const retrieval_core::CameraIntrinsics k = retrieval_core::CameraIntrinsics::wristCamera(24.0 / 1280.0);
  const Eigen::Isometry3d camera_in_base = scene.cabinet.pose() * retrieval_fuzz::cameraInCabinet();
  const ur5e_bullet_sim::DepthImage image = ur5e_bullet_sim::castPrimitives(world.primitives(), camera_in_base, k, 1);
  const retrieval_core::LabelledCloud cloud = ur5e_bullet_sim::toCloud(image, k, camera_in_base);
  const auto size = static_cast<uint32_t>(cloud.points.size());
  write(root / "cloud" / "driver_layout", retrieval_fuzz::encodeCloud(pack(cloud, size, true, 16, 0)));
  write(root / "cloud" / "no_labels_padded", retrieval_fuzz::encodeCloud(pack(cloud, size, false, 20, 0)));
  const uint32_t width = size % 2 == 0 ? size / 2 : size;
  write(root / "cloud" / "two_rows_row_padding", retrieval_fuzz::encodeCloud(pack(cloud, width, true, 16, 8)));

  octomap_fusion::FusionParams params;
  params.resolution = 0.02;
  octomap_fusion::Fusion fusion(scene.cabinet, params);
  fusion.insert(cloud, retrieval_fuzz::cameraInCabinet());
  const auto tree = octomap_fusion::toOcTree(fusion.map());
  const std::vector<int8_t> data = octomap_fusion::binaryData(*tree);
  write(root / "octomap" / "fused_capture", withResolution(0.02, std::string(data.begin(), data.end())));
  write(root / "octomap" / "empty_map", withResolution(0.02, ""));
  std::ostringstream file;
  tree->writeBinary(file);
  write(root / "octomap" / "whole_binary_file", withResolution(0.02, file.str()));
  return 0;
}
