#include "retrieval_viz/render_scene.h"

#include <algorithm>

#include "retrieval_core/arm_clearance.h"
#include "retrieval_ros/marker_builders.h"

namespace retrieval_viz {

using retrieval_ros::MarkerData;
using retrieval_ros::MarkerType;

namespace {

// An arrow as a shaft and a head along `from` -> `to`.
void addArrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double shaft, double head, double head_length,
              const Rgba& colour, RenderScene* scene) {
  const Eigen::Vector3d d = to - from;
  const double length = d.norm();
  if (!(length > 1e-9)) return;
  head_length = std::min(head_length, length);
  const Eigen::Quaterniond along = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d / length);
  const double shaft_length = length - head_length;
  if (shaft_length > 0) {
    Solid s{Solid::Type::kCylinder,
            Eigen::Translation3d(from + 0.5 * shaft_length * d / length) * along,
            {shaft, shaft, shaft_length},
            colour};
    scene->solids.push_back(s);
  }
  Solid h{Solid::Type::kCone,
          Eigen::Translation3d(to - 0.5 * head_length * d / length) * along,
          {head, head, head_length},
          colour};
  scene->solids.push_back(h);
}

Rgba pointColour(const MarkerData& m, size_t i) { return m.colours.empty() ? m.colour : m.colours[i]; }

}  // namespace

size_t RenderScene::cubeCount() const {
  size_t n = 0;
  for (const auto& b : batches) n += b.centres.size();
  return n;
}

void addRobot(const RobotModel& robot, const std::map<std::string, Eigen::Isometry3d>& link_poses, RenderScene* scene,
              std::vector<std::string>* missing) {
  for (const RobotShape& s : robot.shapes()) {
    const auto it = link_poses.find(s.link);
    if (it == link_poses.end()) {
      if (missing && std::find(missing->begin(), missing->end(), s.link) == missing->end()) missing->push_back(s.link);
      continue;
    }
    const Solid::Type type = s.type == RobotShape::Type::kBox        ? Solid::Type::kBox
                             : s.type == RobotShape::Type::kCylinder ? Solid::Type::kCylinder
                                                                     : Solid::Type::kSphere;
    scene->solids.push_back({type, it->second * s.origin, s.size, s.colour});
  }
}

void addCabinet(const retrieval_core::Cabinet& cabinet, RenderScene* scene) {
  for (const auto& box : retrieval_core::cabinetWallBoxes(cabinet)) {
    const bool top = box.name == "top";
    const Rgba wood = top ? Rgba{0.78f, 0.62f, 0.42f, 0.18f} : Rgba{0.78f, 0.62f, 0.42f, 1.0f};
    scene->solids.push_back({Solid::Type::kBox, box.pose, box.size, wood});
  }
}

std::string addMarker(const MarkerData& m, const Eigen::Isometry3d& frame_in_world, RenderScene* scene) {
  if (std::string why = retrieval_ros::checkMarker(m); !why.empty()) return why;
  if (!frame_in_world.matrix().allFinite()) return "the pose of its frame is not finite";
  const Eigen::Isometry3d pose = frame_in_world * m.pose;
  switch (m.type) {
    case MarkerType::kCube:
      scene->solids.push_back({Solid::Type::kBox, pose, m.scale, m.colour});
      break;
    case MarkerType::kSphere:
      scene->solids.push_back({Solid::Type::kSphere, pose, m.scale, m.colour});
      break;
    case MarkerType::kCylinder:
      scene->solids.push_back({Solid::Type::kCylinder, pose, m.scale, m.colour});
      break;
    case MarkerType::kArrow:
      if (m.points.size() == 2) {
        // scale.z 0 leaves the head length to the viewer: a quarter of the arrow here.
        const Eigen::Vector3d a = pose * m.points[0], b = pose * m.points[1];
        const double head_length = m.scale.z() > 0 ? m.scale.z() : 0.25 * (b - a).norm();
        addArrow(a, b, m.scale.x(), m.scale.y(), head_length, m.colour, scene);
      } else {  // along the pose's x axis, scale.x long
        const Eigen::Vector3d a = pose.translation(), b = pose * Eigen::Vector3d(m.scale.x(), 0, 0);
        const double width = std::min(m.scale.y(), m.scale.z());
        addArrow(a, b, 0.5 * width, width, 0.23 * m.scale.x(), m.colour, scene);
      }
      break;
    case MarkerType::kCubeList:
    case MarkerType::kSphereList:
    case MarkerType::kPoints: {
      Batch b;
      b.spheres = m.type == MarkerType::kSphereList;
      b.frame = pose;
      b.size = m.type == MarkerType::kPoints ? Eigen::Vector3d(m.scale.x(), m.scale.y(), m.scale.x()) : m.scale;
      b.centres = m.points;
      b.colours = m.colours;
      b.colour = m.colour;
      if (!b.centres.empty()) scene->batches.push_back(std::move(b));
      break;
    }
    case MarkerType::kLineList:
    case MarkerType::kLineStrip: {
      Lines l;
      l.colour = m.colour;
      l.width = m.scale.x();
      const bool strip = m.type == MarkerType::kLineStrip;
      for (size_t i = 0; i + 1 < m.points.size(); i += strip ? 1 : 2) {
        l.ends.push_back(pose * m.points[i]);
        l.ends.push_back(pose * m.points[i + 1]);
        if (!m.colours.empty()) {
          l.colours.push_back(pointColour(m, i));
          l.colours.push_back(pointColour(m, i + 1));
        }
      }
      if (!l.ends.empty()) scene->lines.push_back(std::move(l));
      break;
    }
    case MarkerType::kText:
      scene->labels.push_back({pose.translation(), m.text, m.scale.z(), m.colour});
      break;
  }
  return "";
}

std::vector<MarkerData> mapMarkers(const retrieval_core::WorldModel& map, int unobserved_stride) {
  retrieval_core::VoxelSet explained;
  for (const auto& o : map.objects) explained = explained.unionWith(map.objectCells(o.model, map.grid().resolution));
  std::vector<MarkerData> markers = {retrieval_ros::occupiedCells(map, explained),
                                     retrieval_ros::unobservedBlocks(map, unobserved_stride)};
  const std::vector<MarkerData> objects = retrieval_ros::objectMarkers(map.objects);
  markers.insert(markers.end(), objects.begin(), objects.end());
  return markers;
}

}  // namespace retrieval_viz
