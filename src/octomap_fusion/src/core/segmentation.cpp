#include "octomap_fusion/segmentation.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace octomap_fusion {

namespace {

using CellKey = uint64_t;
using LabelCounts = std::vector<std::pair<uint32_t, int>>;  // few labels each

// The cell of `p` (cabinet frame, m), clamped to the 21 bits a key holds per axis.
Eigen::Vector3i cellOf(const Eigen::Vector3f& p, double cell) {
  const float size = static_cast<float>(cell);
  const auto axis = [size](float v) { return static_cast<int>(std::clamp(std::floor(v / size), -1048575.0f, 1048575.0f)); };
  return {axis(p.x()), axis(p.y()), axis(p.z())};
}

CellKey cellKey(const Eigen::Vector3i& c) {
  const auto axis = [](int v) { return static_cast<uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
  return (axis(c.z()) << 42) | (axis(c.y()) << 21) | axis(c.x());
}

void add(LabelCounts& counts, uint32_t label, int k) {
  const auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& e) { return e.first == label; });
  if (it == counts.end()) counts.emplace_back(label, k);
  else it->second += k;
}

// Each hit's label after the vote of LabelVoteParams (0 for misses).
std::vector<uint32_t> votedLabels(const FilteredCloud& cloud, double cell) {
  std::vector<uint32_t> voted(cloud.ends.size(), 0);
  std::vector<Eigen::Vector3i> at(cloud.ends.size());
  std::unordered_map<CellKey, LabelCounts> counts;
  for (size_t i = 0; i < cloud.ends.size(); ++i) {
    if (!cloud.hit[i]) continue;
    at[i] = cellOf(cloud.ends[i], cell);
    add(counts[cellKey(at[i])], cloud.labels[i], 1);
  }
  // The counts of each cell's 3 x 3 x 3 neighbourhood, summed once per cell.
  std::unordered_map<CellKey, LabelCounts> around;
  for (size_t i = 0; i < cloud.ends.size(); ++i) {
    if (!cloud.hit[i]) continue;
    const Eigen::Vector3i& c = at[i];
    auto [entry, fresh] = around.try_emplace(cellKey(c));
    LabelCounts& sum = entry->second;
    if (fresh)
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const auto n = counts.find(cellKey(c + Eigen::Vector3i(dx, dy, dz)));
            if (n == counts.end()) continue;
            for (const auto& [label, k] : n->second) add(sum, label, k);
          }
    uint32_t best = cloud.labels[i];
    int most = 0;
    for (const auto& [label, k] : sum)
      if (label == best) most = k;
    for (const auto& [label, k] : sum)
      if (k > most) best = label, most = k;
    voted[i] = best;
  }
  return voted;
}

}  // namespace

std::map<uint32_t, Points> segmentByLabel(const FilteredCloud& cloud, const LabelVoteParams& vote) {
  std::map<uint32_t, Points> out;
  if (!cloud.has_labels) return out;
  const std::vector<uint32_t> labels = vote.cell > 0.0 ? votedLabels(cloud, vote.cell) : cloud.labels;
  for (size_t i = 0; i < cloud.ends.size(); ++i)
    if (cloud.hit[i] && labels[i] != 0) out[labels[i]].push_back(cloud.ends[i]);
  return out;
}

std::vector<Points> clusterEuclidean(const FilteredCloud& cloud, const ClusterParams& params) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr pts(new pcl::PointCloud<pcl::PointXYZ>);
  for (size_t i = 0; i < cloud.ends.size(); ++i)
    if (cloud.hit[i] && cloud.ends[i].z() > params.floor_margin)
      pts->push_back(pcl::PointXYZ(cloud.ends[i].x(), cloud.ends[i].y(), cloud.ends[i].z()));
  std::vector<Points> out;
  if (pts->empty()) return out;

  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(pts);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(params.tolerance);
  ec.setMinClusterSize(params.min_points);
  ec.setMaxClusterSize(params.max_points);
  ec.setSearchMethod(tree);
  ec.setInputCloud(pts);
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);

  for (auto& c : clusters) {
    std::sort(c.indices.begin(), c.indices.end());  // cloud order inside a cluster: deterministic fits
    Points p;
    p.reserve(c.indices.size());
    for (int i : c.indices) p.emplace_back((*pts)[i].x, (*pts)[i].y, (*pts)[i].z);
    out.push_back(std::move(p));
  }
  std::sort(out.begin(), out.end(), [](const Points& a, const Points& b) {
    if (a.size() != b.size()) return a.size() > b.size();
    return std::lexicographical_compare(a[0].data(), a[0].data() + 3, b[0].data(), b[0].data() + 3);
  });
  return out;
}

}  // namespace octomap_fusion
