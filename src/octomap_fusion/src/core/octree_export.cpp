#include "octomap_fusion/octree_export.h"

#include <octomap/OcTree.h>

#include <sstream>

namespace octomap_fusion {

using retrieval_core::CellState;

std::unique_ptr<octomap::OcTree> toOcTree(const retrieval_core::WorldModel& map) {
  const auto& g = map.grid();
  auto tree = std::make_unique<octomap::OcTree>(g.resolution);
  const auto& p = map.params();
  tree->setProbHit(p.prob_hit);
  tree->setProbMiss(p.prob_miss);
  tree->setClampingThresMin(p.clamping_thres_min);
  tree->setClampingThresMax(p.clamping_thres_max);
  tree->setOccupancyThres(p.occupancy_thres);
  for (uint32_t c = 0; c < g.size(); ++c) {
    const CellState s = map.state(c);
    if (s == CellState::kUnobserved) continue;
    const Eigen::Vector3d x = g.octreeCellCentre(c);
    const float value = s == CellState::kOccupied ? tree->getClampingThresMaxLog() : tree->getClampingThresMinLog();
    tree->setNodeValue(octomap::point3d(x.x(), x.y(), x.z()), value, true);
  }
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

std::vector<int8_t> binaryData(const octomap::OcTree& tree) {
  std::stringstream ss;
  tree.writeBinaryData(ss);
  const std::string s = ss.str();
  return std::vector<int8_t>(s.begin(), s.end());
}

}  // namespace octomap_fusion
