#include "retrieval_core/trajectory_timing.h"

namespace retrieval_core {

TimedTrajectory timeParameterize(const JointPath& path, const JointVector& max_velocity, double speed_scale) {
  TimedTrajectory out;
  bool finite = true;
  for (const JointVector& q : path) finite = finite && q.allFinite();
  if (path.empty() || !finite || !(speed_scale > 0.0 && speed_scale <= 1.0) || !(max_velocity.array() > 0.0).all() ||
      !max_velocity.allFinite())
    return out;
  const JointVector speed = speed_scale * max_velocity;
  out.times.push_back(0.0);
  out.points.push_back(path.front());
  for (size_t i = 1; i < path.size(); ++i) {
    const double dt = ((path[i] - out.points.back()).cwiseAbs().array() / speed.array()).maxCoeff();
    if (!(dt > 0.0)) continue;  // no motion: a repeated waypoint
    out.times.push_back(out.times.back() + dt);
    out.points.push_back(path[i]);
  }
  return out;
}

}  // namespace retrieval_core
