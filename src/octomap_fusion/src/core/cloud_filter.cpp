#include "octomap_fusion/cloud_filter.h"

#include <pcl/filters/crop_box.h>
#include <pcl/filters/voxel_grid_label.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>

namespace octomap_fusion {

bool segmentMeetsBox(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& lo,
                     const Eigen::Vector3f& hi) {
  float t0 = 0.f, t1 = 1.f;
  const Eigen::Vector3f d = b - a;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12f) {
      if (a[i] < lo[i] || a[i] > hi[i]) return false;
      continue;
    }
    float ta = (lo[i] - a[i]) / d[i], tb = (hi[i] - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

FilteredCloud filterCloud(const retrieval_core::LabelledCloud& cloud, const Eigen::Isometry3d& sensor_in_cabinet,
                          const retrieval_core::Cabinet& cabinet, const FilterParams& params, FilterStats* stats) {
  FilterStats s;
  s.input = cloud.points.size();
  FilteredCloud out;
  out.has_labels = !cloud.labels.empty() && cloud.labels.size() == cloud.points.size();
  const Eigen::Isometry3f t = sensor_in_cabinet.cast<float>();
  out.origin = t.translation();

  const Eigen::Vector3f inner_lo(0.f, static_cast<float>(-0.5 * cabinet.width), 0.f);
  const Eigen::Vector3f inner_hi(static_cast<float>(cabinet.depth), static_cast<float>(0.5 * cabinet.width),
                                 static_cast<float>(cabinet.height));
  const Eigen::Vector3f margin = Eigen::Vector3f::Constant(static_cast<float>(params.crop_margin));
  const float min_r2 = static_cast<float>(params.min_range * params.min_range);
  const float max_r = static_cast<float>(params.max_range);

  // Obstacle candidates go through PCL (crop, downsampling); ray-only ends are kept aside.
  pcl::PointCloud<pcl::PointXYZRGBL>::Ptr candidates(new pcl::PointCloud<pcl::PointXYZRGBL>);
  candidates->reserve(cloud.points.size());
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!p.allFinite()) { ++s.non_finite; continue; }
    const float r2 = p.squaredNorm();
    if (r2 < min_r2) { ++s.too_near; continue; }
    const uint32_t label = out.has_labels ? cloud.labels[i] : 0u;
    if (max_r > 0.f && r2 > max_r * max_r) {
      ++s.beyond_max_range;
      const Eigen::Vector3f end = t * (p * (max_r / std::sqrt(r2)));
      if (segmentMeetsBox(out.origin, end, inner_lo, inner_hi)) {
        out.ends.push_back(end);
        out.labels.push_back(label);
        out.hit.push_back(0);
      } else {
        ++s.cropped;
      }
      continue;
    }
    const Eigen::Vector3f q = t * p;
    pcl::PointXYZRGBL pt;
    pt.x = q.x();
    pt.y = q.y();
    pt.z = q.z();
    pt.label = label;
    candidates->push_back(pt);
  }

  // Inside the box plus margin: full returns. Outside: the ray may still cross the box.
  pcl::CropBox<pcl::PointXYZRGBL> crop;
  crop.setInputCloud(candidates);
  crop.setMin(Eigen::Vector4f(inner_lo.x() - margin.x(), inner_lo.y() - margin.y(), inner_lo.z() - margin.z(), 1.f));
  crop.setMax(Eigen::Vector4f(inner_hi.x() + margin.x(), inner_hi.y() + margin.y(), inner_hi.z() + margin.z(), 1.f));
  pcl::PointCloud<pcl::PointXYZRGBL>::Ptr inside(new pcl::PointCloud<pcl::PointXYZRGBL>);
  crop.filter(*inside);
  crop.setNegative(true);
  pcl::PointCloud<pcl::PointXYZRGBL> outside;
  crop.filter(outside);
  for (const auto& pt : outside.points) {
    const Eigen::Vector3f end(pt.x, pt.y, pt.z);
    if (!segmentMeetsBox(out.origin, end, inner_lo, inner_hi)) { ++s.cropped; continue; }
    out.ends.push_back(end);
    out.labels.push_back(pt.label);
    out.hit.push_back(0);
  }

  if (params.voxel_leaf > 0.0 && !inside->empty()) {
    pcl::VoxelGridLabel grid;
    grid.setInputCloud(inside);
    const float leaf = static_cast<float>(params.voxel_leaf);
    grid.setLeafSize(leaf, leaf, leaf);
    pcl::PointCloud<pcl::PointXYZRGBL>::Ptr reduced(new pcl::PointCloud<pcl::PointXYZRGBL>);
    grid.filter(*reduced);
    s.downsampled_away = inside->size() - reduced->size();
    inside = reduced;
  }

  const float tol = static_cast<float>(params.surface_tolerance);
  for (const auto& pt : inside->points) {
    const Eigen::Vector3f end(pt.x, pt.y, pt.z);
    const bool on_surface = end.x() > inner_hi.x() - tol || end.y() < inner_lo.y() + tol ||
                            end.y() > inner_hi.y() - tol || end.z() < inner_lo.z() + tol ||
                            end.z() > inner_hi.z() - tol || end.x() < inner_lo.x();
    s.surface += on_surface;
    out.ends.push_back(end);
    out.labels.push_back(pt.label);
    out.hit.push_back(on_surface ? 0 : 1);
  }
  s.kept = out.ends.size();
  if (stats) *stats = s;
  return out;
}

}  // namespace octomap_fusion
