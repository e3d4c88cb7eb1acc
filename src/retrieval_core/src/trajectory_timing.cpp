#include "retrieval_core/trajectory_timing.h"

#include <cmath>
#include <cstdint>

namespace retrieval_core {

TimedTrajectory timeParameterize(const JointPath& path, const JointVector& max_velocity, double speed_scale) {
  TimedTrajectory out;
  bool finite = true;
  for (const JointVector& q : path) finite = finite && q.allFinite();
  if (path.empty() || !finite || !(speed_scale > 0.0 && speed_scale <= 1.0) || !(max_velocity.array() > 0.0).all() ||
      !max_velocity.allFinite())
    return out;
  const JointVector speed = speed_scale * max_velocity;
  // Times count whole nanoseconds (what a ROS duration holds), each step one more than its motion
  // needs: whoever divides a step's motion by the difference of two times, rounded as large times
  // are, still finds every joint within its limit (a step of microseconds tens of seconds into a
  // path otherwise comes out a rounding error too fast).
  int64_t elapsed_ns = 0;
  out.times.push_back(0.0);
  out.points.push_back(path.front());
  for (size_t i = 1; i < path.size(); ++i) {
    const double dt = ((path[i] - out.points.back()).cwiseAbs().array() / speed.array()).maxCoeff();
    if (!(dt > 0.0)) continue;  // no motion: a repeated waypoint
    elapsed_ns += static_cast<int64_t>(std::ceil(dt * 1e9)) + 1;
    out.times.push_back(static_cast<double>(elapsed_ns) * 1e-9);
    out.points.push_back(path[i]);
  }
  return out;
}

}  // namespace retrieval_core
