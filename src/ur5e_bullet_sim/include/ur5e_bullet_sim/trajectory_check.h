// Validation of a joint trajectory goal before anything moves (ROS-free; the driver converts the
// FollowJointTrajectory goal into these types), and its time-parametrised interpolation.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "retrieval_core/types.h"
#include "retrieval_core/ur5e_model.h"

namespace ur5e_bullet_sim {

struct TrajectoryPointIn {
  double time = 0.0;               // time_from_start, seconds
  std::vector<double> positions;   // in the goal's joint order
  std::vector<double> velocities;  // optional (empty), else one per joint
};

// A checked trajectory in the model's joint order, starting at the current state at t = 0.
struct TimedPath {
  std::vector<double> times;
  retrieval_core::JointPath points;
  double duration() const { return times.empty() ? 0.0 : times.back(); }
};

struct TrajectoryCheck {
  int error_code = 0;  // FollowJointTrajectoryResult codes: 0 ok, -1 INVALID_GOAL, -2 INVALID_JOINTS
  std::string message;
  TimedPath path;
  bool ok() const { return error_code == 0; }
};

constexpr int kInvalidGoal = -1;
constexpr int kInvalidJoints = -2;

// Rejects: missing/unknown/duplicate joint names, an empty trajectory or one of more than
// `max_points` points (each is checked, and its path collision-checked, on arrival), NaN or infinite values,
// points with the wrong number of values, times not strictly increasing (or negative), positions
// outside the joint limits, segment speeds or given velocities above the velocity limits, and a
// first point at time 0 farther than `start_tolerance` (rad, any joint) from `current`. A first
// point at t > 0 is reached from `current` by a straight segment, velocity-checked like the others.
TrajectoryCheck checkTrajectory(const std::vector<std::string>& joint_names,
                                const std::vector<TrajectoryPointIn>& points,
                                const retrieval_core::JointVector& current, const retrieval_core::JointLimits& limits,
                                double start_tolerance = 0.01, size_t max_points = 10000);

// Linear interpolation in joint space; clamps t to [0, duration].
retrieval_core::JointVector interpolate(const TimedPath& path, double t);

}  // namespace ur5e_bullet_sim
