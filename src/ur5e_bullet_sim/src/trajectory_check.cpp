#include "ur5e_bullet_sim/trajectory_check.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace ur5e_bullet_sim {

using retrieval_core::JointVector;
using retrieval_core::UR5eModel;

namespace {

TrajectoryCheck reject(int code, const std::string& message) {
  TrajectoryCheck c;
  c.error_code = code;
  c.message = message;
  return c;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

TrajectoryCheck checkTrajectory(const std::vector<std::string>& joint_names,
                                const std::vector<TrajectoryPointIn>& points, const JointVector& current,
                                const retrieval_core::JointLimits& limits, double start_tolerance, size_t max_points) {
  const auto& model_names = UR5eModel::jointNames();
  // goal column -> model joint
  std::vector<int> to_model;
  std::set<std::string> seen;
  for (const auto& name : joint_names) {
    const auto it = std::find(model_names.begin(), model_names.end(), name);
    if (it == model_names.end()) return reject(kInvalidJoints, "unknown joint '" + name + "'");
    if (!seen.insert(name).second) return reject(kInvalidJoints, "joint '" + name + "' listed twice");
    to_model.push_back(static_cast<int>(it - model_names.begin()));
  }
  for (const auto& name : model_names)
    if (!seen.count(name)) return reject(kInvalidJoints, "joint '" + name + "' missing (all 6 joints are required)");
  if (points.empty()) return reject(kInvalidGoal, "empty trajectory (no points)");
  if (points.size() > max_points)
    return reject(kInvalidGoal, std::to_string(points.size()) + " points (more than " + std::to_string(max_points) +
                                    ", ~max_trajectory_points)");

  TrajectoryCheck out;
  out.path.times.push_back(0.0);
  out.path.points.push_back(current);
  for (size_t i = 0; i < points.size(); ++i) {
    const TrajectoryPointIn& p = points[i];
    const std::string where = "point " + std::to_string(i) + ": ";
    if (p.positions.size() != to_model.size())
      return reject(kInvalidGoal, where + "has " + std::to_string(p.positions.size()) + " positions for " +
                                      std::to_string(to_model.size()) + " joints");
    if (!p.velocities.empty() && p.velocities.size() != to_model.size())
      return reject(kInvalidGoal, where + "has " + std::to_string(p.velocities.size()) + " velocities for " +
                                      std::to_string(to_model.size()) + " joints");
    if (!std::isfinite(p.time)) return reject(kInvalidGoal, where + "time_from_start is not finite");
    JointVector q;
    for (size_t j = 0; j < to_model.size(); ++j) {
      const int m = to_model[j];
      if (!std::isfinite(p.positions[j]))
        return reject(kInvalidGoal, where + model_names[m] + " position is not finite");
      if (!p.velocities.empty() && !std::isfinite(p.velocities[j]))
        return reject(kInvalidGoal, where + model_names[m] + " velocity is not finite");
      q[m] = p.positions[j];
      if (q[m] < limits.lower[m] || q[m] > limits.upper[m])
        return reject(kInvalidGoal, where + model_names[m] + " = " + num(q[m]) + " outside its limits [" +
                                        num(limits.lower[m]) + ", " + num(limits.upper[m]) + "]");
      if (!p.velocities.empty() && std::abs(p.velocities[j]) > limits.max_velocity[m])
        return reject(kInvalidGoal, where + model_names[m] + " velocity " + num(p.velocities[j]) +
                                        " exceeds its limit " + num(limits.max_velocity[m]));
    }
    const double prev_t = out.path.times.back();
    if (i == 0 && p.time < 0.0) return reject(kInvalidGoal, where + "negative time_from_start");
    if (i == 0 && p.time == 0.0) {
      const double off = (q - current).cwiseAbs().maxCoeff();
      if (off > start_tolerance)
        return reject(kInvalidGoal, where + "at time 0 but " + num(off) + " rad from the current state (tolerance " +
                                        num(start_tolerance) + ")");
      out.path.points.front() = q;  // start exactly there
      continue;
    }
    if (p.time <= prev_t)
      return reject(kInvalidGoal,
                    where + "time_from_start " + num(p.time) + " s not after the previous " + num(prev_t) + " s");
    const JointVector speed = (q - out.path.points.back()).cwiseAbs() / (p.time - prev_t);
    for (int m = 0; m < retrieval_core::kNumJoints; ++m)
      if (speed[m] > limits.max_velocity[m] * (1.0 + 1e-9))
        return reject(kInvalidGoal, where + model_names[m] + " would move at " + num(speed[m]) + " rad/s, limit " +
                                        num(limits.max_velocity[m]));
    out.path.times.push_back(p.time);
    out.path.points.push_back(q);
  }
  return out;
}

JointVector interpolate(const TimedPath& path, double t) {
  if (path.points.empty()) return JointVector::Zero();
  if (t <= path.times.front()) return path.points.front();
  if (t >= path.times.back()) return path.points.back();
  const size_t i = std::upper_bound(path.times.begin(), path.times.end(), t) - path.times.begin();
  const double a = (t - path.times[i - 1]) / (path.times[i] - path.times[i - 1]);
  return path.points[i - 1] + a * (path.points[i] - path.points[i - 1]);
}

}  // namespace ur5e_bullet_sim
