// What one picture holds, in the world frame: solids, batches of cubes and spheres (marker lists,
// map cells, swept volumes), lines and text labels. Built from the robot at its link poses, the
// cabinet, and markers (each in its frame's pose); drawn by Renderer.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "retrieval_core/scene.h"
#include "retrieval_core/world_model.h"
#include "retrieval_ros/marker_data.h"
#include "retrieval_viz/robot_model.h"

namespace retrieval_viz {

using retrieval_ros::Rgba;

struct Solid {
  enum class Type { kBox, kCylinder, kSphere, kCone };  // cylinder and cone along z, centred
  Type type = Type::kBox;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // full extents
  Rgba colour;
};

// Many equal cubes or spheres: CUBE_LIST / SPHERE_LIST / POINTS.
struct Batch {
  bool spheres = false;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  // the points' frame in the world
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  std::vector<Eigen::Vector3d> centres;
  std::vector<Rgba> colours;  // one per centre, or empty for `colour`
  Rgba colour;
};

struct Lines {
  std::vector<Eigen::Vector3d> ends;  // world, pairs
  std::vector<Rgba> colours;          // one per end, or empty for `colour`
  Rgba colour;
  double width = 0.003;  // m, drawn at least one pixel wide
};

struct Label {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world
  std::string text;
  double height = 0.025;  // m (letter height at that distance)
  Rgba colour;
};

struct RenderScene {
  std::vector<Solid> solids;
  std::vector<Batch> batches;
  std::vector<Lines> lines;
  std::vector<Label> labels;
  size_t cubeCount() const;  // cubes and spheres in batches
};

// The robot's primitives at the given link poses (world frame); links without a pose are left out
// and listed in `missing` (when given).
void addRobot(const RobotModel& robot, const std::map<std::string, Eigen::Isometry3d>& link_poses, RenderScene* scene,
              std::vector<std::string>* missing = nullptr);
// The cabinet's floor, walls and back in wood, its top see-through so that the inside shows from above.
void addCabinet(const retrieval_core::Cabinet& cabinet, RenderScene* scene);
// A marker whose frame lies at `frame_in_world`; "" when added, else why it was skipped
// (retrieval_ros::checkMarker) and nothing is added.
std::string addMarker(const retrieval_ros::MarkerData& marker, const Eigen::Isometry3d& frame_in_world,
                      RenderScene* scene);

// Fusion's map as the pictures show it (cabinet frame): the unobserved blocks, the objects (the
// target red) with their labels, and only the occupied cells no object explains (within a cell of
// its primitive), so that the objects' own colours show.
std::vector<retrieval_ros::MarkerData> mapMarkers(const retrieval_core::WorldModel& map, int unobserved_stride);

}  // namespace retrieval_viz
