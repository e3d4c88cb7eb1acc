// The project's RViz markers as plain data (marker_data.h), built from the cores' types: the map's
// cells, the detected objects, swept volumes, views as camera frusta, FAS clusters, the plan's
// moves, and the generic pieces the shells compose theirs from. ROS-free; every marker lies in the
// one frame the caller publishes them in (the cabinet frame for everything below). Namespaces and
// ids are stable: the same input gives the same (ns, id) pairs, ids counting from 0 per namespace
// in input order (objects: their label).
#pragma once

#include <string>
#include <vector>

#include "retrieval_core/cabinet_grid.h"
#include "retrieval_core/camera_model.h"
#include "retrieval_core/voxel_set.h"
#include "retrieval_core/world_model.h"
#include "retrieval_ros/marker_data.h"

namespace retrieval_ros {

// Colour i of a sequence whose neighbours differ clearly (golden-ratio steps round the hue circle).
Rgba distinctColour(size_t i, float alpha);
// A score in [0, 1] (clamped) from blue (low) through yellow to red (high).
Rgba scoreColour(double t, float alpha);

// Generic pieces.
MarkerData cellCubes(const std::string& ns, int id, const retrieval_core::CabinetGrid& grid,
                     const retrieval_core::VoxelSet& cells, const Rgba& colour);
MarkerData arrowMarker(const std::string& ns, int id, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       const Eigen::Vector3d& scale, const Rgba& colour);
MarkerData pointList(const std::string& ns, int id, MarkerType type, const std::vector<Eigen::Vector3d>& points,
                     double size, const Rgba& colour);
MarkerData textMarker(const std::string& ns, int id, const Eigen::Vector3d& position, double height,
                      const std::string& text, const Rgba& colour);

// The map: "occupied" (the occupied cells but `hidden`, blue) and "unobserved" (blocks of stride^3
// cells, drawn where more than half of a block is unobserved; orange, translucent), one CUBE_LIST
// each; mapCellMarkers gives both with every occupied cell.
MarkerData occupiedCells(const retrieval_core::WorldModel& map, const retrieval_core::VoxelSet& hidden = {});
MarkerData unobservedBlocks(const retrieval_core::WorldModel& map, int stride);
std::vector<MarkerData> mapCellMarkers(const retrieval_core::WorldModel& map, int unobserved_stride);

// Detected objects: "objects" (a CUBE or CYLINDER per object, id = label; the target red, the
// others green) and "labels" (the name, class and seen share above it).
std::vector<MarkerData> objectMarkers(const std::vector<retrieval_core::ObjectEstimate>& objects);
// Glimpsed objects (WorldModel::glimpses), fainter: "glimpses" and "glimpse_labels" ("... glimpsed (13%)").
std::vector<MarkerData> glimpseMarkers(const std::vector<retrieval_core::ObjectEstimate>& glimpses);

// Swept volumes, translucent: "v_target" (V_target, green) and "pick_volumes" (each V^i in a colour
// of its own; null or empty entries keep their id and draw nothing).
std::vector<MarkerData> sweptVolumeMarkers(const retrieval_core::CabinetGrid& grid,
                                           const retrieval_core::VoxelSet& v_target,
                                           const std::vector<const retrieval_core::VoxelSet*>& pick_volumes);

// Views as camera frusta ("viewpoints", one LINE_LIST per view): the optical frame (z forward, x
// right, y down) of each view with the camera's field of view, `depth` metres deep.
struct ViewMarker {
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  Rgba colour;
};
std::vector<MarkerData> viewpointFrusta(const std::vector<ViewMarker>& views,
                                        const retrieval_core::CameraIntrinsics& camera, double depth);

// Unobserved clusters coloured by score relative to the best ("fas_clusters", CUBE_LIST) with the
// score in m^2 over each ("fas_scores").
struct ScoredCells {
  const retrieval_core::VoxelSet* cells = nullptr;
  double score = 0.0;
};
std::vector<MarkerData> clusterMarkers(const retrieval_core::CabinetGrid& grid,
                                       const std::vector<ScoredCells>& clusters);

// The plan's moves: "moves" (an arrow from pick to place) and "move_labels" ("1: name", ... over the place).
struct MoveArrow {
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  std::string name;
};
std::vector<MarkerData> moveMarkers(const std::vector<MoveArrow>& moves);

}  // namespace retrieval_ros
