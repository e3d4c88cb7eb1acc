#include "retrieval_core/reach_corridor.h"

#include <algorithm>
#include <cmath>

#include "retrieval_core/arm_clearance.h"

namespace retrieval_core {

namespace {

constexpr double kSweepStep = 0.02;  // shorter than every swept shape along the approach

const UR5eModel& model() {
  static const UR5eModel m;
  return m;
}

// The object as boxes that lie inside it (a cylinder as two inscribed squares, 45 deg apart), so
// that meeting one of them means meeting the object.
std::vector<OrientedBox> innerBoxes(const Cabinet& cabinet, const SceneObject& o) {
  const Eigen::Isometry3d centre =
      cabinet.pose() * o.poseInCabinet() * Eigen::Translation3d(0.0, 0.0, 0.5 * o.height());
  if (o.shape == ShapeType::kBox) return {OrientedBox{o.name, centre, o.size}};
  const double side = std::sqrt(2.0) * o.radius();
  const Eigen::Vector3d size(side, side, o.height());
  return {OrientedBox{o.name, centre, size},
          OrientedBox{o.name, centre * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()), size}};
}

// The collision shapes fixed to tool0 (gripper, camera, wrist 3 capsule) and a sphere holding
// them all (centre in tool0), for a cheap first test at each sweep step.
struct ToolShapes {
  std::vector<size_t> index;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

ToolShapes toolShapes() {
  ToolShapes t;
  const auto& shapes = model().collisionShapes();
  for (size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].frame == kNumJoints) t.index.push_back(i), t.centre += shapes[i].local.translation();
  t.centre /= static_cast<double>(t.index.size());
  for (size_t i : t.index) {
    const LinkShape& s = shapes[i];
    const double extent = s.type == LinkShape::Type::kBox ? 0.5 * s.box_size.norm() : 0.5 * s.length + s.radius;
    t.radius = std::max(t.radius, (s.local.translation() - t.centre).norm() + extent);
  }
  return t;
}

bool toolMeets(const Eigen::Isometry3d& tool0, const std::vector<OrientedBox>& boxes) {
  static const ToolShapes tool = toolShapes();
  const auto& shapes = model().collisionShapes();
  for (size_t i : tool.index) {
    const LinkShape& s = shapes[i];
    const Eigen::Isometry3d pose = tool0 * s.local;
    for (const OrientedBox& box : boxes) {
      if (s.type == LinkShape::Type::kBox) {
        if (!boxesClear(OrientedBox{s.link, pose, s.box_size}, box)) return true;
      } else {
        const Eigen::Vector3d half = pose.linear().col(2) * (0.5 * s.length);
        if (!capsuleClearsBox(pose.translation() - half, pose.translation() + half, s.radius, box)) return true;
      }
    }
  }
  return false;
}

}  // namespace

bool reachCorridorHits(const Cabinet& cabinet, const std::vector<Eigen::Isometry3d>& waypoints, const SceneObject& o) {
  static const ToolShapes tool = toolShapes();
  const std::vector<OrientedBox> boxes = innerBoxes(cabinet, o);
  const Eigen::Vector3d object_centre = boxes.front().pose.translation();
  const double reach = tool.radius + 0.5 * Eigen::Vector3d(2 * o.footprintRadius(), 0.0, o.height()).norm();
  const Eigen::Isometry3d grasp_to_tool0 = model().tool0ToGrasp().inverse();
  for (size_t w = 0; w < waypoints.size(); ++w) {
    const Eigen::Isometry3d a = cabinet.pose() * waypoints[w];
    const Eigen::Isometry3d b = cabinet.pose() * waypoints[w + 1 < waypoints.size() ? w + 1 : w];
    // The tool's bounding sphere moves on a straight segment: skip the segment when it stays far.
    const Eigen::Vector3d sa = a * grasp_to_tool0 * tool.centre, d = b.translation() - a.translation();
    const double t = std::clamp((object_centre - sa).dot(d) / std::max(d.squaredNorm(), 1e-12), 0.0, 1.0);
    if ((sa + t * d - object_centre).norm() > reach) continue;
    const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() / kSweepStep)));
    for (int k = 0; k <= steps; ++k) {
      Eigen::Isometry3d tcp = a;
      tcp.translation() += d * (static_cast<double>(k) / steps);
      const Eigen::Isometry3d tool0 = tcp * grasp_to_tool0;
      if ((tool0 * tool.centre - object_centre).norm() > reach) continue;
      if (toolMeets(tool0, boxes)) return true;
    }
  }
  return false;
}

std::vector<ReachableGrasp> reachCandidates(const Cabinet& cabinet, const SceneObject& object,
                                            const ReachabilityParams& params) {
  std::vector<ReachableGrasp> out;
  const double extra = params.carry ? object.footprintRadius() + params.carry_margin : 0.0;
  for (const GraspCandidate& c : sampleGrasps(object, params.grasps)) {
    for (auto& waypoints : reachWaypointOptions(cabinet, object, c.grasp_in_cabinet, params.path, extra)) {
      ReachableGrasp g;
      g.grasp = c;
      g.waypoints = std::move(waypoints);
      out.push_back(std::move(g));
    }
  }
  return out;
}

}  // namespace retrieval_core
