// The world model as a stock octomap::OcTree (cabinet frame): observed cells only, so unobserved
// space stays unknown as in any octomap; serialised with writeBinaryData for /octomap_binary.
#pragma once

#include <memory>
#include <vector>

#include "retrieval_core/world_model.h"

namespace octomap {
class OcTree;
}

namespace octomap_fusion {

// The tree's resolution is the grid's. Each cell goes to the octree cell at
// CabinetGrid::octreeCellCentre (its own centre when the grid lies on the octree's key lattice,
// else shifted by less than half a cell), so no two cells share an octree cell; read it back with
// retrieval_ros::worldModelFromOcTree.
std::unique_ptr<octomap::OcTree> toOcTree(const retrieval_core::WorldModel& map);

// octomap's binary stream (as octomap_msgs::binaryMapToMsg fills `data`).
std::vector<int8_t> binaryData(const octomap::OcTree& tree);

}  // namespace octomap_fusion
