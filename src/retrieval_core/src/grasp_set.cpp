#include "retrieval_core/grasp_set.h"

#include <algorithm>
#include <cmath>

#include "retrieval_core/gripper.h"

namespace retrieval_core {

namespace {

// Approach yaws: the grid, plus for boxes the face normals (the jaws then close across the other
// pair of faces), sorted by |yaw|, without duplicates.
std::vector<double> approachYaws(const SceneObject& o, const GraspSetParams& p) {
  std::vector<double> yaws;
  const int half = p.yaw_step > 0.0 ? static_cast<int>(std::floor(p.max_yaw / p.yaw_step + 1e-9)) : 0;
  for (int k = -half; k <= half; ++k) yaws.push_back(k * p.yaw_step);
  if (o.shape == ShapeType::kBox) {
    for (int k = -4; k <= 4; ++k) {
      const double normal = std::remainder(o.pose.yaw + k * M_PI / 2, 2.0 * M_PI);
      if (std::abs(normal) <= p.max_yaw + 1e-12) yaws.push_back(normal);
    }
  }
  std::sort(yaws.begin(), yaws.end(), [](double a, double b) {
    return std::abs(a) < std::abs(b) - 1e-12 || (std::abs(std::abs(a) - std::abs(b)) <= 1e-12 && a < b);
  });
  yaws.erase(std::unique(yaws.begin(), yaws.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
             yaws.end());
  return yaws;
}

// Grasp frame from the approach and the (horizontal) closing direction; x = y × z.
Eigen::Isometry3d frame(const Eigen::Vector3d& tcp, const Eigen::Vector3d& approach, const Eigen::Vector3d& closing,
                        double roll) {
  Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
  g.linear().col(0) = closing.cross(approach);
  g.linear().col(1) = closing;
  g.linear().col(2) = approach;
  g.translation() = tcp;
  return g * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ());
}

double cost(const GraspCandidate& g) { return std::abs(g.approach_yaw) + 0.5 * g.pitch; }

}  // namespace

const char* graspKindName(GraspKind kind) { return kind == GraspKind::kTop ? "top" : "side"; }

std::vector<GraspCandidate> sampleGrasps(const SceneObject& o, const GraspSetParams& p) {
  std::vector<GraspCandidate> out;
  if (!(o.size.array() > 0.0).all() || !o.size.allFinite() || !std::isfinite(o.pose.yaw)) return out;
  const std::vector<double> yaws = approachYaws(o, p);
  const Eigen::Vector2d axis(o.pose.x, o.pose.y);
  std::vector<double> top_yaws;
  for (double yaw : yaws) {
    // The jaws close horizontally, perpendicular to the approach heading.
    const Eigen::Vector3d closing(std::sin(yaw), -std::cos(yaw), 0.0);
    const double width = footprintWidthAlong(o, yaw - M_PI / 2);
    if (width > Gripper2F85::maxWidth() + 1e-12) continue;
    auto add = [&](GraspKind kind, double pitch, const Eigen::Vector3d& approach, double z) {
      for (double roll : p.rolls) {
        GraspCandidate g;
        g.grasp_in_cabinet = frame(Eigen::Vector3d(axis.x(), axis.y(), z), approach, closing, roll);
        g.kind = kind;
        g.width = width;
        g.approach_yaw = yaw;
        g.pitch = pitch;
        g.roll = roll;
        out.push_back(g);
      }
    };
    for (double pitch : p.pitches) {
      const Eigen::Vector3d approach(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
      for (double fraction : p.height_fractions) {
        const double z = std::max(p.min_height, fraction * o.height());
        if (z < o.height()) add(GraspKind::kSide, pitch, approach, z);
      }
    }
    // From above, heading yaw and yaw + pi differ only by the roll: one of each pair.
    const double top_z = o.height() - p.top_depth;
    const double canonical = yaw >= M_PI / 2 - 1e-9 ? yaw - M_PI : yaw;
    const bool seen = std::any_of(top_yaws.begin(), top_yaws.end(), [&](double t) { return std::abs(t - canonical) < 1e-9; });
    if (p.top && top_z > 0.0 && !seen) {
      top_yaws.push_back(canonical);
      add(GraspKind::kTop, M_PI / 2, Eigen::Vector3d(0.0, 0.0, -1.0), top_z);
    }
  }
  // Duplicate heights (several fractions raised to min_height) give identical frames: keep one.
  std::stable_sort(out.begin(), out.end(), [](const GraspCandidate& a, const GraspCandidate& b) {
    return cost(a) < cost(b) - 1e-12;
  });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const GraspCandidate& a, const GraspCandidate& b) {
                          return a.grasp_in_cabinet.isApprox(b.grasp_in_cabinet, 1e-9);
                        }),
            out.end());
  return out;
}

}  // namespace retrieval_core
