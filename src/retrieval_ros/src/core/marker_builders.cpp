#include "retrieval_ros/marker_builders.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace retrieval_ros {

using retrieval_core::CabinetGrid;
using retrieval_core::CellState;
using retrieval_core::VoxelSet;

namespace {

MarkerData base(const std::string& ns, int id, MarkerType type) {
  MarkerData m;
  m.ns = ns;
  m.id = id;
  m.type = type;
  return m;
}

Rgba rgba(float r, float g, float b, float a) { return {r, g, b, a}; }

}  // namespace

Rgba distinctColour(size_t i, float alpha) {
  const double h = std::fmod(0.618034 * static_cast<double>(i), 1.0);
  return rgba(static_cast<float>(0.5 + 0.5 * std::cos(2 * M_PI * h)),
              static_cast<float>(0.5 + 0.5 * std::cos(2 * M_PI * (h - 1.0 / 3))),
              static_cast<float>(0.5 + 0.5 * std::cos(2 * M_PI * (h - 2.0 / 3))), alpha);
}

Rgba scoreColour(double t, float alpha) {
  t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
  if (t < 0.5) {  // blue -> yellow
    const float u = static_cast<float>(2.0 * t);
    return rgba(u, 0.2f + 0.8f * u, 1.0f - u, alpha);
  }
  const float u = static_cast<float>(2.0 * t - 1.0);  // yellow -> red
  return rgba(1.0f, 1.0f - u, 0.0f, alpha);
}

MarkerData cellCubes(const std::string& ns, int id, const CabinetGrid& grid, const VoxelSet& cells,
                     const Rgba& colour) {
  MarkerData m = base(ns, id, MarkerType::kCubeList);
  m.scale = Eigen::Vector3d::Constant(grid.resolution);
  m.colour = colour;
  m.points.reserve(cells.size());
  for (uint32_t c : cells.cells()) m.points.push_back(grid.centre(c));
  return m;
}

MarkerData arrowMarker(const std::string& ns, int id, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       const Eigen::Vector3d& scale, const Rgba& colour) {
  MarkerData m = base(ns, id, MarkerType::kArrow);
  m.scale = scale;
  m.colour = colour;
  m.points = {from, to};
  return m;
}

MarkerData pointList(const std::string& ns, int id, MarkerType type, const std::vector<Eigen::Vector3d>& points,
                     double size, const Rgba& colour) {
  MarkerData m = base(ns, id, type);
  m.scale = Eigen::Vector3d::Constant(size);
  m.colour = colour;
  m.points = points;
  return m;
}

MarkerData textMarker(const std::string& ns, int id, const Eigen::Vector3d& position, double height,
                      const std::string& text, const Rgba& colour) {
  MarkerData m = base(ns, id, MarkerType::kText);
  m.pose.translation() = position;
  m.scale = Eigen::Vector3d(0.0, 0.0, height);
  m.colour = colour;
  m.text = text;
  return m;
}

MarkerData occupiedCells(const retrieval_core::WorldModel& map, const VoxelSet& hidden) {
  return cellCubes("occupied", 0, map.grid(), map.cellsInState(CellState::kOccupied).minus(hidden),
                   rgba(0.1f, 0.4f, 0.9f, 1.0f));
}

MarkerData unobservedBlocks(const retrieval_core::WorldModel& map, int stride) {
  const CabinetGrid& g = map.grid();
  stride = std::max(1, stride);
  MarkerData unk = base("unobserved", 0, MarkerType::kCubeList);
  unk.scale = Eigen::Vector3d::Constant(g.resolution * stride * 0.9);
  unk.colour = rgba(0.9f, 0.5f, 0.1f, 0.25f);
  for (int k0 = 0; k0 < g.nz; k0 += stride)
    for (int j0 = 0; j0 < g.ny; j0 += stride)
      for (int i0 = 0; i0 < g.nx; i0 += stride) {
        int unseen = 0, all = 0;
        for (int k = k0; k < std::min(g.nz, k0 + stride); ++k)
          for (int j = j0; j < std::min(g.ny, j0 + stride); ++j)
            for (int i = i0; i < std::min(g.nx, i0 + stride); ++i, ++all)
              unseen += map.state(g.linear(i, j, k)) == CellState::kUnobserved;
        if (2 * unseen > all) {
          const double h = 0.5 * stride * g.resolution;
          unk.points.push_back(g.origin +
                               Eigen::Vector3d(i0 * g.resolution + h, j0 * g.resolution + h, k0 * g.resolution + h));
        }
      }
  return unk;
}

std::vector<MarkerData> mapCellMarkers(const retrieval_core::WorldModel& map, int stride) {
  return {occupiedCells(map), unobservedBlocks(map, stride)};
}

namespace {

// A primitive per object in namespace `ns`, its name, class and seen share above it in `labels_ns`.
std::vector<MarkerData> primitiveMarkers(const std::vector<retrieval_core::ObjectEstimate>& objects, const std::string& ns,
                                         const std::string& labels_ns, float alpha, const std::string& note) {
  std::vector<MarkerData> out;
  for (const auto& e : objects) {
    const auto& o = e.model;
    MarkerData m = base(ns, e.label, o.shape == retrieval_core::ShapeType::kBox ? MarkerType::kCube : MarkerType::kCylinder);
    m.pose = Eigen::Translation3d(o.pose.x, o.pose.y, 0.5 * o.height()) *
             Eigen::AngleAxisd(o.pose.yaw, Eigen::Vector3d::UnitZ());
    m.scale = o.size;
    m.colour = o.target ? rgba(0.9f, 0.1f, 0.2f, alpha) : rgba(0.2f, 0.8f, 0.2f, alpha);
    out.push_back(std::move(m));
    char seen[32];
    std::snprintf(seen, sizeof(seen), " (%.0f%%)", 100.0 * e.seen_fraction);
    out.push_back(textMarker(labels_ns, e.label, {o.pose.x, o.pose.y, o.height() + 0.03}, 0.025,
                             o.name + " [" + o.cls + "]" + note + seen, rgba(1.0f, 1.0f, 1.0f, 1.0f)));
  }
  return out;
}

}  // namespace

std::vector<MarkerData> objectMarkers(const std::vector<retrieval_core::ObjectEstimate>& objects) {
  return primitiveMarkers(objects, "objects", "labels", 0.6f, "");
}

std::vector<MarkerData> glimpseMarkers(const std::vector<retrieval_core::ObjectEstimate>& glimpses) {
  return primitiveMarkers(glimpses, "glimpses", "glimpse_labels", 0.25f, " glimpsed");
}

std::vector<MarkerData> sweptVolumeMarkers(const CabinetGrid& grid, const VoxelSet& v_target,
                                           const std::vector<const VoxelSet*>& pick_volumes) {
  std::vector<MarkerData> out;
  if (!v_target.empty()) out.push_back(cellCubes("v_target", 0, grid, v_target, rgba(0.1f, 0.8f, 0.2f, 0.25f)));
  for (size_t i = 0; i < pick_volumes.size(); ++i)
    if (pick_volumes[i] != nullptr && !pick_volumes[i]->empty())
      out.push_back(cellCubes("pick_volumes", static_cast<int>(i), grid, *pick_volumes[i], distinctColour(i, 0.2f)));
  return out;
}

std::vector<MarkerData> viewpointFrusta(const std::vector<ViewMarker>& views,
                                        const retrieval_core::CameraIntrinsics& cam, double depth) {
  // The image corners (pixel edges) at `depth` along the optical axis.
  const double u[2] = {-0.5, cam.width - 0.5}, v[2] = {-0.5, cam.height - 0.5};
  Eigen::Vector3d corner[4];
  for (int c = 0; c < 4; ++c) corner[c] = depth * cam.ray(u[c == 1 || c == 2], v[c >= 2]);
  std::vector<MarkerData> out;
  for (size_t i = 0; i < views.size(); ++i) {
    MarkerData m = base("viewpoints", static_cast<int>(i), MarkerType::kLineList);
    m.pose = views[i].camera;
    m.scale = Eigen::Vector3d(0.003, 0.0, 0.0);
    m.colour = views[i].colour;
    for (int c = 0; c < 4; ++c) {
      m.points.push_back(Eigen::Vector3d::Zero());
      m.points.push_back(corner[c]);
      m.points.push_back(corner[c]);
      m.points.push_back(corner[(c + 1) % 4]);
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<MarkerData> clusterMarkers(const CabinetGrid& grid, const std::vector<ScoredCells>& clusters) {
  double best = 0.0;
  for (const ScoredCells& c : clusters) best = std::max(best, c.score);
  std::vector<MarkerData> out;
  for (size_t i = 0; i < clusters.size(); ++i) {
    if (clusters[i].cells == nullptr || clusters[i].cells->empty()) continue;
    const VoxelSet& cells = *clusters[i].cells;
    const double t = best > 0.0 ? clusters[i].score / best : 0.0;
    out.push_back(cellCubes("fas_clusters", static_cast<int>(i), grid, cells, scoreColour(t, 0.5f)));
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double top = -1e9;
    for (uint32_t c : cells.cells()) {
      const Eigen::Vector3d p = grid.centre(c);
      centroid += p;
      top = std::max(top, p.z());
    }
    centroid /= static_cast<double>(cells.size());
    char text[48];
    std::snprintf(text, sizeof(text), "%zu: %.3f m2", i + 1, clusters[i].score);
    out.push_back(textMarker("fas_scores", static_cast<int>(i), {centroid.x(), centroid.y(), top + 0.03}, 0.02, text,
                             rgba(1.0f, 1.0f, 1.0f, 1.0f)));
  }
  return out;
}

std::vector<MarkerData> moveMarkers(const std::vector<MoveArrow>& moves) {
  std::vector<MarkerData> out;
  for (size_t i = 0; i < moves.size(); ++i) {
    const MoveArrow& mv = moves[i];
    out.push_back(
        arrowMarker("moves", static_cast<int>(i), mv.from, mv.to, {0.008, 0.016, 0.02}, rgba(0.2f, 0.4f, 1.0f, 0.9f)));
    out.push_back(textMarker("move_labels", static_cast<int>(i), mv.to + Eigen::Vector3d(0, 0, 0.04), 0.025,
                             std::to_string(i + 1) + ": " + mv.name, rgba(1.0f, 1.0f, 1.0f, 1.0f)));
  }
  return out;
}

}  // namespace retrieval_ros
