#include "retrieval_core/reach_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "retrieval_core/gripper.h"

namespace retrieval_core {

namespace {

// Distance back along the approach (from the TCP) at which the fingertips leave the object's
// bounding cylinder grown by `clear`.
double clearDistance(const SceneObject& o, const Eigen::Isometry3d& grasp, double clear) {
  const Eigen::Vector3d a = grasp.linear().col(2), tcp = grasp.translation();
  const double radius = o.footprintRadius() + clear, top = o.height() + clear;
  // Sideways: |tcp_xy - s a_xy - axis| = radius, the larger root.
  const Eigen::Vector2d d = tcp.head<2>() - Eigen::Vector2d(o.pose.x, o.pose.y), v = -a.head<2>();
  double side = std::numeric_limits<double>::infinity();
  const double qa = v.squaredNorm(), qb = 2.0 * d.dot(v), qc = d.squaredNorm() - radius * radius;
  if (qa > 1e-12) side = std::max(0.0, (-qb + std::sqrt(std::max(0.0, qb * qb - 4.0 * qa * qc))) / (2.0 * qa));
  // Upwards: the approach points down (a.z < 0), so backing out rises.
  const double up = a.z() < -1e-12 ? std::max(0.0, (top - tcp.z()) / -a.z()) : std::numeric_limits<double>::infinity();
  return std::min(side, up) + Gripper2F85::kPadTip;
}

}  // namespace

std::vector<std::vector<Eigen::Isometry3d>> reachWaypointOptions(const Cabinet& cabinet, const SceneObject& object,
                                                                 const Eigen::Isometry3d& grasp,
                                                                 const ReachPathParams& params, double outside_extra) {
  std::vector<std::vector<Eigen::Isometry3d>> options;
  const Eigen::Vector3d a = grasp.linear().col(2);
  const double out_x = -(params.outside + outside_extra);
  // Straight: the approach axis crosses the opening plane (x = 0) inside the opening.
  if (a.x() > 1e-6) {
    const Eigen::Vector3d at_opening = grasp.translation() - (grasp.translation().x() / a.x()) * a;
    if (std::abs(at_opening.y()) < 0.5 * cabinet.width && at_opening.z() > 0.0 && at_opening.z() < cabinet.height) {
      Eigen::Isometry3d pre = grasp;
      pre.translation() -= ((grasp.translation().x() - out_x) / a.x()) * a;
      options.push_back({pre, grasp});
    }
  }
  // Bent: in along +x to a pre-grasp clear of the object, then along the approach.
  Eigen::Isometry3d pre = grasp;
  pre.translation() -= clearDistance(object, grasp, params.approach_clear) * a;
  if (pre.translation().x() > out_x + 1e-6) {
    Eigen::Isometry3d entry = pre;
    entry.translation().x() = out_x;
    options.push_back({entry, pre, grasp});
  }
  return options;
}

std::vector<JointVector> graspIK(const UR5eModel& model, const Cabinet& cabinet, const Eigen::Isometry3d& grasp,
                                 const JointVector& seed) {
  std::vector<JointVector> sols = model.inverse(cabinet.pose() * grasp * model.tool0ToGrasp().inverse(), seed);
  std::sort(sols.begin(), sols.end(), [&](const JointVector& a, const JointVector& b) {
    return (a - seed).squaredNorm() < (b - seed).squaredNorm();
  });
  return sols;
}

std::optional<JointPath> followCartesianPath(const UR5eModel& model, const Cabinet& cabinet,
                                             const std::vector<Eigen::Isometry3d>& waypoints, const JointVector& seed,
                                             const CartesianFollowParams& params, const ConfigurationTest& valid,
                                             const ConfigurationTest& accept_end, const std::function<bool()>& stop) {
  if (waypoints.empty()) return std::nullopt;
  auto end_ok = [&](const JointVector& q) { return valid(q) && (!accept_end || accept_end(q)); };
  // Every branch ends in one of the last pose's IK solutions (the same whatever the seed, up to
  // turns of 2 pi that move no shape): when none of them is acceptable, no branch is.
  const auto at_end = graspIK(model, cabinet, waypoints.back(), seed);
  if (std::none_of(at_end.begin(), at_end.end(), end_ok)) return std::nullopt;
  // The TCP samples: each segment cut into pieces of at most params.step.
  std::vector<Eigen::Isometry3d> samples;
  for (size_t w = 1; w < waypoints.size(); ++w) {
    const Eigen::Vector3d from = waypoints[w - 1].translation(), d = waypoints[w].translation() - from;
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / std::max(params.step, 1e-4))));
    for (int i = 1; i <= n; ++i) {
      Eigen::Isometry3d p = waypoints[w];
      p.translation() = from + d * (static_cast<double>(i) / n);
      samples.push_back(p);
    }
  }
  const double check = std::max(params.check_step, 1e-4);
  for (const JointVector& first : graspIK(model, cabinet, waypoints.front(), seed)) {
    if (stop && stop()) return std::nullopt;
    if (!valid(first)) continue;
    JointPath path{first};
    bool ok = true;
    for (size_t i = 0; i < samples.size() && ok; ++i) {
      if (stop && stop()) return std::nullopt;
      const auto sols = graspIK(model, cabinet, samples[i], path.back());
      if (sols.empty()) {
        ok = false;
        break;
      }
      const JointVector& q = sols.front();
      const double jump = (q - path.back()).cwiseAbs().maxCoeff();
      ok = jump <= params.max_joint_jump;
      const int m = std::max(1, static_cast<int>(std::ceil(jump / check)));
      for (int k = 1; k <= m && ok; ++k) ok = valid(path.back() + (q - path.back()) * (static_cast<double>(k) / m));
      if (ok) path.push_back(q);
    }
    // Another branch may end around the object where this one cuts into it.
    if (ok && (!accept_end || accept_end(path.back()))) return path;
  }
  return std::nullopt;
}

}  // namespace retrieval_core
