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

// The tree's resolution is the grid's. Cells whose centres do not fall on the octree's key grid
// (grid origin not a multiple of the resolution) land in the octree cell holding their centre.
std::unique_ptr<octomap::OcTree> toOcTree(const retrieval_core::WorldModel& map);

// octomap's binary stream (as octomap_msgs::binaryMapToMsg fills `data`).
std::vector<int8_t> binaryData(const octomap::OcTree& tree);

}  // namespace octomap_fusion
