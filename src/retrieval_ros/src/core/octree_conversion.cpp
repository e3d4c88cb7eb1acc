#include "retrieval_ros/octree_conversion.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace retrieval_ros {

using retrieval_core::CellState;
using retrieval_core::WorldModel;

namespace {

// The tree in the cabinet frame at the grid's resolution (as fusion publishes it): each leaf covers
// a cube of octree cells, and grid cell (i, j, k) is octree cell shift + (i, j, k) (see
// CabinetGrid::octreeCellCentre), so the leaves are written into the grid directly, cube by cube.
// The same states as searching the tree at every cell's octree centre (search finds the leaf that
// holds it), in time proportional to the leaves and observed cells instead of every cell times the
// tree's depth.
void copyLeaves(const octomap::OcTree& tree, WorldModel* map) {
  const retrieval_core::CabinetGrid& g = map->grid();
  const Eigen::Vector3i shift = (g.origin / g.resolution).array().round().cast<int>();
  const Eigen::Vector3i n(g.nx, g.ny, g.nz);
  const int centre_key = 1 << (tree.getTreeDepth() - 1);  // the key of coordinate 0 (octomap's tree_max_val)
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey low = it.getIndexKey();
    const int side = 1 << (tree.getTreeDepth() - it.getDepth());
    Eigen::Vector3i from, to;  // grid cells [from, to) the leaf covers
    for (int a = 0; a < 3; ++a) {
      from[a] = std::max(0, static_cast<int>(low[a]) - centre_key - shift[a]);
      to[a] = std::min(n[a], static_cast<int>(low[a]) - centre_key - shift[a] + side);
    }
    if ((from.array() >= to.array()).any()) continue;
    const CellState state = tree.isNodeOccupied(*it) ? CellState::kOccupied : CellState::kFree;
    for (int k = from.z(); k < to.z(); ++k)
      for (int j = from.y(); j < to.y(); ++j)
        for (int i = from.x(); i < to.x(); ++i) map->setState(g.linear(i, j, k), state);
  }
}

}  // namespace

WorldModel worldModelFromOcTree(const octomap::OcTree& tree, const retrieval_core::Cabinet& cabinet,
                                const Eigen::Isometry3d& tree_in_cabinet, double resolution) {
  WorldModel map(cabinet, resolution);
  if (tree_in_cabinet.isApprox(Eigen::Isometry3d::Identity(), 1e-12) &&
      std::abs(tree.getResolution() - resolution) < 1e-9 * resolution) {
    copyLeaves(tree, &map);
    return map;
  }
  const Eigen::Isometry3d cabinet_to_tree = tree_in_cabinet.inverse();
  for (uint32_t c = 0; c < map.grid().size(); ++c) {
    const Eigen::Vector3d p = cabinet_to_tree * map.grid().octreeCellCentre(c);
    const octomap::OcTreeNode* node = tree.search(p.x(), p.y(), p.z());
    if (node != nullptr) map.setState(c, tree.isNodeOccupied(node) ? CellState::kOccupied : CellState::kFree);
  }
  return map;
}

std::unique_ptr<octomap::OcTree> ocTreeFromWorldModel(const WorldModel& map) {
  auto tree = std::make_unique<octomap::OcTree>(map.grid().resolution);
  for (uint32_t c = 0; c < map.grid().size(); ++c) {
    const CellState s = map.state(c);
    if (s == CellState::kUnobserved) continue;
    const Eigen::Vector3d p = map.grid().octreeCellCentre(c);
    tree->updateNode(octomap::point3d(p.x(), p.y(), p.z()), s == CellState::kOccupied, true);
  }
  tree->updateInnerOccupancy();
  return tree;
}

std::unique_ptr<octomap::OcTree> readBinaryTree(const std::string& bytes, double resolution, std::string* error) {
  // A tree's key arithmetic scales coordinates by 1 / resolution into 16-bit keys: a denormal or
  // huge resolution (any double arrives over the wire) overflows it. Maps of a cabinet lie far inside.
  if (!(resolution >= kMinTreeResolution && resolution <= kMaxTreeResolution)) {
    std::ostringstream why;
    why << "octomap resolution must be in [" << kMinTreeResolution << ", " << kMaxTreeResolution << "] m (got "
        << resolution << ")";
    *error = why.str();
    return nullptr;
  }
  auto tree = std::make_unique<octomap::OcTree>(resolution);
  if (bytes.empty()) return tree;  // fusion's map before the first capture or after ~reset: nothing observed
  std::istringstream in(bytes);
  // octomap_msgs::binaryMapToMsg carries the bare node stream (writeBinaryData); a whole file as
  // writeBinary makes it starts with a header line, which readBinary understands.
  const bool with_header = bytes.rfind("# Octomap OcTree binary file", 0) == 0;
  if (with_header ? !tree->readBinary(in) : (tree->readBinaryData(in), in.bad())) {
    *error = "octomap data is not a binary OcTree stream (" + std::to_string(bytes.size()) + " bytes)";
    return nullptr;
  }
  return tree;
}

}  // namespace retrieval_ros
