#include "retrieval_ros/octree_conversion.h"

#include <sstream>

namespace retrieval_ros {

using retrieval_core::CellState;
using retrieval_core::WorldModel;

WorldModel worldModelFromOcTree(const octomap::OcTree& tree, const retrieval_core::Cabinet& cabinet,
                                const Eigen::Isometry3d& tree_in_cabinet, double resolution) {
  WorldModel map(cabinet, resolution);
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
