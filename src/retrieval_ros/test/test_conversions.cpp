// Messages <-> core types: yaw and quaternions, the cabinet and its check, detected objects in the
// cabinet and the world frame, fusion's octomap through the wire format, and the OcTree <-> grid
// sampling it rests on.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "retrieval_core/random.h"
#include "retrieval_ros/cabinet_conversion.h"
#include "retrieval_ros/object_conversion.h"
#include "retrieval_ros/octomap_conversion.h"
#include "retrieval_ros/octree_conversion.h"
#include "retrieval_ros/pose_conversion.h"

using retrieval_core::CellState;
using retrieval_core::WorldModel;
using namespace retrieval_ros;

namespace {

retrieval_core::Cabinet cabinet() {
  retrieval_core::Cabinet c;
  c.x = 0.3, c.y = -0.05, c.z = 0.05, c.yaw = 0.4;
  c.depth = 0.2, c.width = 0.3, c.height = 0.1;
  return c;
}

std::vector<int8_t> bytesOf(const WorldModel& map) {
  std::ostringstream s;
  ocTreeFromWorldModel(map)->writeBinaryData(s);
  const std::string b = s.str();
  return std::vector<int8_t>(b.begin(), b.end());
}

WorldModel mixedMap() {
  WorldModel map(cabinet(), 0.02);
  for (uint32_t c = 0; c < map.grid().size(); ++c) map.setState(c, static_cast<CellState>(c % 3));
  return map;
}

retrieval_core::ObjectEstimate can() {
  retrieval_core::ObjectEstimate e;
  e.label = 2;
  e.model.name = "can_1";
  e.model.cls = "soup_can";
  e.model.shape = retrieval_core::ShapeType::kCylinder;
  e.model.size = {0.06, 0.06, 0.1};
  e.model.pose = {0.1, 0.02, -0.3};
  e.model.target = true;
  e.seen_fraction = 0.5;
  e.num_points = 40;
  return e;
}

}  // namespace

TEST(PoseConversion, YawSurvivesTheQuaternion) {
  for (double yaw = -3.1; yaw < 3.14; yaw += 0.37) {
    const auto q = yawToQuaternion(yaw);
    EXPECT_NEAR(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, 1e-12);
    EXPECT_NEAR(quaternionToYaw(q), yaw, 1e-12);
  }
  // Roll and pitch are ignored: a quaternion with some roll keeps its yaw.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  geometry_msgs::Quaternion m;
  m.x = q.x(), m.y = q.y(), m.z = q.z(), m.w = q.w();
  EXPECT_NEAR(quaternionToYaw(m), 0.8, 1e-12);
  Eigen::Isometry3d pose;
  geometry_msgs::Pose bad;
  bad.orientation.w = std::nan("");
  EXPECT_FALSE(fromPoseMsg(bad, &pose));
}

TEST(CabinetConversion, RoundTripAndTheCheck) {
  const auto msg = toCabinetMsg(cabinet(), ros::Time(2.0));
  EXPECT_EQ(msg.header.frame_id, "cabinet");
  EXPECT_EQ(checkCabinetMsg(msg), "");
  const retrieval_core::Cabinet back = fromCabinetMsg(msg);
  EXPECT_DOUBLE_EQ(back.x, 0.3);
  EXPECT_NEAR(back.yaw, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(back.width, 0.3);
  auto bad = msg;
  bad.depth = 0.0;
  EXPECT_NE(checkCabinetMsg(bad).find("sizes must be > 0"), std::string::npos);
  bad = msg;
  bad.wall_thickness = -0.01;
  EXPECT_NE(checkCabinetMsg(bad), "");
  bad = msg;
  bad.height = std::numeric_limits<double>::infinity();
  EXPECT_NE(checkCabinetMsg(bad), "");
  bad = msg;
  bad.pose.position.x = std::nan("");
  EXPECT_NE(checkCabinetMsg(bad).find("pose"), std::string::npos);
  bad = msg;
  bad.header.frame_id = "";
  EXPECT_EQ(cabinetFrame(bad), "cabinet");
  bad.header.frame_id = "shelf";
  EXPECT_EQ(cabinetFrame(bad), "shelf");
}

TEST(ObjectConversion, GlimpsesTravelApartFromTheObjects) {
  std_msgs::Header header;
  header.frame_id = "cabinet";
  retrieval_core::ObjectEstimate glimpse = can();
  glimpse.label = 7;
  glimpse.seen_fraction = 0.12;
  const auto msg = toDetectedObjectArray({}, header, {glimpse});
  EXPECT_TRUE(msg.objects.empty());
  ASSERT_EQ(msg.glimpses.size(), 1u);
  std::vector<retrieval_core::ObjectEstimate> objects, glimpses;
  std::string error;
  ASSERT_TRUE(fromDetectedObjectArray(msg, Eigen::Isometry3d::Identity(), &objects, &error, &glimpses)) << error;
  EXPECT_TRUE(objects.empty());
  ASSERT_EQ(glimpses.size(), 1u);
  EXPECT_EQ(glimpses[0].label, 7);
  EXPECT_DOUBLE_EQ(glimpses[0].seen_fraction, 0.12);
  EXPECT_NEAR(glimpses[0].model.pose.yaw, -0.3, 1e-12);
  // A glimpse of an unknown shape is refused like an object, and nothing is written.
  auto odd = msg;
  odd.glimpses[0].shape = "torus";
  glimpses.clear();
  EXPECT_FALSE(fromDetectedObjectArray(odd, Eigen::Isometry3d::Identity(), &objects, &error, &glimpses));
  EXPECT_NE(error.find("torus"), std::string::npos);
  EXPECT_TRUE(glimpses.empty());
}

TEST(ObjectConversion, RoundTripInTheCabinetFrameAndFromTheWorldFrame) {
  std_msgs::Header header;
  header.frame_id = "cabinet";
  const auto msg = toDetectedObjectArray({can()}, header);
  ASSERT_EQ(msg.objects.size(), 1u);
  EXPECT_EQ(msg.objects[0].shape, "cylinder");
  EXPECT_TRUE(msg.objects[0].is_target);
  std::vector<retrieval_core::ObjectEstimate> back;
  std::string error;
  ASSERT_TRUE(fromDetectedObjectArray(msg, Eigen::Isometry3d::Identity(), &back, &error)) << error;
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].label, 2);
  EXPECT_EQ(back[0].model.cls, "soup_can");
  EXPECT_NEAR(back[0].model.pose.yaw, -0.3, 1e-12);
  EXPECT_EQ(back[0].num_points, 40u);
  // The same object given in the world frame lands where it was in the cabinet frame.
  const retrieval_core::Cabinet cab = cabinet();
  auto world = msg;
  const Eigen::Vector3d p = cab.pose() * Eigen::Vector3d(0.1, 0.02, 0.0);
  world.objects[0].pose.position.x = p.x();
  world.objects[0].pose.position.y = p.y();
  world.objects[0].pose.orientation = yawToQuaternion(-0.3 + cab.yaw);
  ASSERT_TRUE(fromDetectedObjectArray(world, cab.pose().inverse(), &back, &error)) << error;
  EXPECT_NEAR(back[0].model.pose.x, 0.1, 1e-12);
  EXPECT_NEAR(back[0].model.pose.y, 0.02, 1e-12);
  EXPECT_NEAR(back[0].model.pose.yaw, -0.3, 1e-12);
  auto odd = msg;
  odd.objects[0].shape = "torus";
  EXPECT_FALSE(fromDetectedObjectArray(odd, Eigen::Isometry3d::Identity(), &back, &error));
  EXPECT_NE(error.find("torus"), std::string::npos);
}

TEST(OctomapConversion, MapSurvivesTheMessageInTheCabinetFrame) {
  const WorldModel map = mixedMap();
  MapFrames frames;
  frames.cabinet = cabinet();
  const auto msg = toOctomapMsg(bytesOf(map), 0.02, "cabinet", ros::Time(3.0));
  EXPECT_TRUE(msg.binary);
  EXPECT_EQ(msg.id, "OcTree");
  WorldModel back;
  std::string error;
  ASSERT_TRUE(worldModelFromOctomapMsg(msg, frames, 0.02, &back, &error)) << error;
  for (uint32_t c = 0; c < map.grid().size(); ++c) ASSERT_EQ(back.state(c), map.state(c)) << c;
  // No bytes: nothing observed yet.
  ASSERT_TRUE(worldModelFromOctomapMsg(toOctomapMsg({}, 0.02, "", ros::Time(3.0)), frames, 0.02, &back, &error))
      << error;
  EXPECT_EQ(back.count(CellState::kUnobserved), back.grid().size());
}

TEST(OctomapConversion, FramesAndBadTreesAreCheckedAndTheMapLeftAlone) {
  MapFrames frames;
  frames.cabinet = cabinet();
  Eigen::Isometry3d in_cabinet;
  std::string error;
  ASSERT_TRUE(frameInCabinet("world", frames, &in_cabinet, &error));
  EXPECT_TRUE(in_cabinet.isApprox(cabinet().pose().inverse()));
  ASSERT_TRUE(frameInCabinet("base_link", frames, &in_cabinet, &error));
  EXPECT_FALSE(frameInCabinet("camera_link", frames, &in_cabinet, &error));
  EXPECT_NE(error.find("camera_link"), std::string::npos);

  const WorldModel map = mixedMap();
  WorldModel kept = map;
  auto msg = toOctomapMsg(bytesOf(map), 0.02, "camera_link", ros::Time(1.0));
  EXPECT_FALSE(worldModelFromOctomapMsg(msg, frames, 0.02, &kept, &error));
  EXPECT_NE(error.find("octomap frame 'camera_link'"), std::string::npos) << error;
  msg.header.frame_id = "cabinet";
  msg.id = "ColorOcTree";
  EXPECT_FALSE(worldModelFromOctomapMsg(msg, frames, 0.02, &kept, &error));
  msg.id = "OcTree";
  msg.binary = false;
  EXPECT_FALSE(worldModelFromOctomapMsg(msg, frames, 0.02, &kept, &error));
  msg.binary = true;
  const std::string garbage = "# Octomap OcTree binary file\ngarbage";
  msg.data.assign(garbage.begin(), garbage.end());
  EXPECT_FALSE(worldModelFromOctomapMsg(msg, frames, 0.02, &kept, &error));
  EXPECT_EQ(kept.cellsInState(CellState::kOccupied), map.cellsInState(CellState::kOccupied));
}

TEST(OctomapConversion, MapWithObjectsNeedsBothInOneFrame) {
  const WorldModel map = mixedMap();
  MapFrames frames;
  frames.cabinet = cabinet();
  const auto octo = toOctomapMsg(bytesOf(map), 0.02, "cabinet", ros::Time(1.0));
  std_msgs::Header header = octo.header;
  auto objects = toDetectedObjectArray({can()}, header);
  WorldModel back;
  std::string error;
  ASSERT_TRUE(worldModelFromMapMsgs(octo, objects, frames, 0.02, &back, &error)) << error;
  ASSERT_EQ(back.objects.size(), 1u);
  EXPECT_EQ(back.objects[0].model.name, "can_1");
  EXPECT_EQ(back.cellsInState(CellState::kFree), map.cellsInState(CellState::kFree));
  objects.header.frame_id = "world";
  EXPECT_FALSE(worldModelFromMapMsgs(octo, objects, frames, 0.02, &back, &error));
  EXPECT_NE(error.find("differs"), std::string::npos);
}

// The tree <-> grid sampling underneath (moved here with the code from viewpoint_selection).
TEST(OctreeConversion, RoundTripKeepsAllThreeStates) {
  const WorldModel map = mixedMap();
  const auto tree = ocTreeFromWorldModel(map);
  const WorldModel back = worldModelFromOcTree(*tree, map.cabinet(), Eigen::Isometry3d::Identity(), 0.02);
  for (uint32_t c = 0; c < map.grid().size(); ++c) ASSERT_EQ(map.state(c), back.state(c)) << "cell " << c;
  // Through the wire format, bare node stream and whole file alike.
  std::ostringstream data, file;
  tree->writeBinaryData(data);
  tree->writeBinary(file);
  for (const std::string& bytes : {data.str(), file.str()}) {
    std::string error;
    const auto read = readBinaryTree(bytes, 0.02, &error);
    ASSERT_TRUE(read) << error;
    const WorldModel again = worldModelFromOcTree(*read, map.cabinet(), Eigen::Isometry3d::Identity(), 0.02);
    EXPECT_EQ(again.cellsInState(CellState::kOccupied), map.cellsInState(CellState::kOccupied));
    EXPECT_EQ(again.cellsInState(CellState::kFree), map.cellsInState(CellState::kFree));
  }
  std::string error;
  EXPECT_FALSE(readBinaryTree("", -1.0, &error));
  EXPECT_NE(error.find("resolution"), std::string::npos);
}

// Widths of an odd number of cells put the cell centres on octree cell borders, widths of no whole
// number of cells put the grid off the octree's lattice: still one octree cell per grid cell.
TEST(OctreeConversion, RoundTripHoldsForAnyCabinetWidth) {
  retrieval_core::Random rng(3);
  for (const double width : {0.50, 0.51, 0.515}) {
    retrieval_core::Cabinet cab = cabinet();
    cab.width = width;
    WorldModel map(cab, 0.02);
    for (uint32_t c = 0; c < map.grid().size(); ++c) map.setState(c, static_cast<CellState>(rng.uniformInt(0, 2)));
    const auto tree = ocTreeFromWorldModel(map);
    const WorldModel back = worldModelFromOcTree(*tree, cab, Eigen::Isometry3d::Identity(), 0.02);
    size_t differ = 0;
    for (uint32_t c = 0; c < map.grid().size(); ++c) differ += map.state(c) != back.state(c);
    EXPECT_EQ(differ, 0u) << "width " << width;
  }
  // Fusion's map before its first capture is published as no bytes: an empty tree, all unobserved.
  std::string error;
  const auto empty = readBinaryTree("", 0.02, &error);
  ASSERT_TRUE(empty) << error;
  const WorldModel none = worldModelFromOcTree(*empty, cabinet(), Eigen::Isometry3d::Identity(), 0.02);
  EXPECT_EQ(none.cellsInState(CellState::kUnobserved).size(), none.grid().size());
}

// The leaf-by-leaf conversion equals searching the tree at every cell's octree centre, also for a
// pruned tree (large free leaves, as a fused map has) and grids off the octree's lattice.
TEST(OctreeConversion, LeafCopyEqualsSearchingEveryCell) {
  retrieval_core::Random rng(11);
  for (const double width : {0.50, 0.51, 0.515}) {
    retrieval_core::Cabinet cab = cabinet();
    cab.width = width;
    WorldModel map(cab, 0.02);
    for (uint32_t c = 0; c < map.grid().size(); ++c) {
      const Eigen::Vector3d p = map.grid().centre(c);
      // Free blocks in front, a few occupied cells, unobserved at the back: prunes into big leaves.
      if (p.x() < 0.5 * cab.depth) map.setState(c, rng.uniform() < 0.02 ? CellState::kOccupied : CellState::kFree);
    }
    const auto tree = ocTreeFromWorldModel(map);
    tree->prune();
    size_t big_leaves = 0;
    for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) big_leaves += it.getDepth() < 16;
    EXPECT_GT(big_leaves, 0u) << "the tree was not pruned: no leaf larger than a cell";
    WorldModel searched(cab, 0.02);
    for (uint32_t c = 0; c < searched.grid().size(); ++c) {
      const Eigen::Vector3d p = searched.grid().octreeCellCentre(c);
      if (const octomap::OcTreeNode* node = tree->search(p.x(), p.y(), p.z()))
        searched.setState(c, tree->isNodeOccupied(node) ? CellState::kOccupied : CellState::kFree);
    }
    const WorldModel copied = worldModelFromOcTree(*tree, cab, Eigen::Isometry3d::Identity(), 0.02);
    size_t differ = 0;
    for (uint32_t c = 0; c < map.grid().size(); ++c) differ += copied.state(c) != searched.state(c);
    EXPECT_EQ(differ, 0u) << "width " << width;
    EXPECT_EQ(copied.cellsInState(CellState::kOccupied), map.cellsInState(CellState::kOccupied));
    EXPECT_GT(copied.cellsInState(CellState::kFree).size(), 0u);
    EXPECT_GT(copied.cellsInState(CellState::kUnobserved).size(), 0u);
  }
}

TEST(OctreeConversion, GarbageBytesNeverCrashAndAWrongHeaderIsRefused) {
  retrieval_core::Random rng(5);
  for (size_t n : {1u, 7u, 100u, 5000u}) {
    std::string bytes(n, '\0');
    for (char& c : bytes) c = static_cast<char>(rng.uniformInt(0, 255));
    std::string error;
    const auto tree = readBinaryTree(bytes, 0.01, &error);
    if (tree) {  // some byte strings are valid node streams; the tree must still be usable
      const WorldModel m = worldModelFromOcTree(*tree, cabinet(), Eigen::Isometry3d::Identity(), 0.02);
      EXPECT_EQ(m.grid().size(), retrieval_core::CabinetGrid::forCabinet(cabinet(), 0.02).size());
    } else {
      EXPECT_FALSE(error.empty());
    }
  }
  std::string error;
  EXPECT_FALSE(readBinaryTree("# Octomap OcTree binary file\ngarbage", 0.01, &error));
  EXPECT_FALSE(error.empty());
}

// Found by fuzz_octomap: a denormal resolution (any double arrives in Octomap.resolution) made the
// tree's key computation cast inf to int. Resolutions outside the key range are refused.
TEST(OctreeConversion, ResolutionsOutsideTheTreeKeyRangeAreRefused) {
  const std::string bytes = [] {
    std::ostringstream data;
    ocTreeFromWorldModel(WorldModel(cabinet(), 0.02))->writeBinaryData(data);
    return data.str();
  }();
  for (const double bad : {4.9e-323, 1e-300, 0.0, -0.02, 9e-4, 1.5, 1e300, std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()}) {
    std::string error;
    EXPECT_FALSE(readBinaryTree(bytes, bad, &error)) << bad;
    EXPECT_NE(error.find("resolution must be in"), std::string::npos) << bad << ": " << error;
  }
  for (const double good : {kMinTreeResolution, 0.02, kMaxTreeResolution}) {
    std::string error;
    EXPECT_TRUE(readBinaryTree(bytes, good, &error)) << good << ": " << error;
  }
}
