// The time parametrisation of joint paths that the trajectory driver takes (FollowJointTrajectory
// points: positions only, linear interpolation between points, as the simulator driver and
// ros_control do for them). Here, below the planner, so that every arm binding sends the same
// trajectories: the action server's and the in-process one. ROS-free.
#pragma once

#include <vector>

#include "retrieval_core/types.h"

namespace retrieval_core {

// A joint path with a time_from_start per waypoint.
struct TimedTrajectory {
  std::vector<double> times;  // seconds; times[0] == 0, strictly increasing
  JointPath points;
  double duration() const { return times.empty() ? 0.0 : times.back(); }
};

// Each segment at constant speed, as short as the velocity limits scaled by `speed_scale` allow:
// the joint with the most to do moves at speed_scale * its limit (times in whole nanoseconds, each
// step up to 2 ns longer than that, so no rounding makes it faster). Repeated waypoints (no motion)
// are dropped, so times strictly increase. Empty when the path is empty or not finite, or when
// speed_scale is not in (0, 1] or a limit is not > 0.
TimedTrajectory timeParameterize(const JointPath& path, const JointVector& max_velocity, double speed_scale = 1.0);

}  // namespace retrieval_core
