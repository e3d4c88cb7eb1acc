#include "octomap_fusion/segmentation.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>

namespace octomap_fusion {

std::map<uint32_t, Points> segmentByLabel(const FilteredCloud& cloud) {
  std::map<uint32_t, Points> out;
  if (!cloud.has_labels) return out;
  for (size_t i = 0; i < cloud.ends.size(); ++i)
    if (cloud.hit[i] && cloud.labels[i] != 0) out[cloud.labels[i]].push_back(cloud.ends[i]);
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
