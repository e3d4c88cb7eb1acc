#include "retrieval_planner/routed_sensing.h"

#include <algorithm>
#include <cmath>

#include "retrieval_planner/collision_world.h"

namespace retrieval_planner {

RoutedSensing::RoutedSensing(const retrieval_core::UR5eModel& robot, retrieval_core::ArmBackend& arm,
                             retrieval_core::PerceptionBackend& perception, const RouteOptions& options,
                             const CancelToken* cancel, std::function<void(const std::string&)> log)
    : robot_(robot), arm_(arm), perception_(perception), options_(options), cancel_(cancel), log_(std::move(log)) {}

bool RoutedSensing::targetDetected() const {
  for (const retrieval_core::ObjectEstimate& e : map().objects)
    if (e.model.target) return true;
  return false;
}

bool RoutedSensing::moveAlongPlan(const JointVector& goal, std::string* error) {
  const JointVector start = arm_.joints();
  if (!start.allFinite()) {
    *error = "the arm reports no joint state";
    return false;
  }
  if ((goal - start).cwiseAbs().maxCoeff() < 1e-4) return true;
  const Clock::time_point t = Clock::now();
  const CollisionWorld world(robot_, map());  // with the map's objects
  const MotionPlanner planner(world, options_.motion);
  const auto path = planner.connect(start, goal, nullptr, Budget(options_.plan_time, cancel_));
  planning_ += std::chrono::duration<double>(Clock::now() - t).count();
  if (!path) {
    // RRTConnect's iteration cap usually ends a search before its time does: name both.
    const double seconds = std::min(options_.plan_time, options_.motion.max_time);
    *error = "no collision-free route on the map found in " + std::to_string(options_.motion.max_iterations) +
             " RRTConnect iterations or " + std::to_string(static_cast<int>(std::lround(seconds))) +
             " s (start: " + (world.valid(start) ? "free" : world.firstCollision(start)) +
             ", goal: " + (world.valid(goal) ? "free" : world.firstCollision(goal)) + ")";
    return false;
  }
  if (!arm_.executePath(*path, error)) return false;
  follow(*path);
  return true;
}

namespace {
// Within the driver's start tolerance (rad, any joint): where a path may start from.
bool same(const JointVector& a, const JointVector& b) { return (a - b).cwiseAbs().maxCoeff() < 0.01; }
}  // namespace

void RoutedSensing::follow(const JointPath& path) {
  const JointVector& home = robot_.homeConfiguration();
  if (same(path.back(), home)) trail_.clear();  // back at the start configuration: nothing to retrace
  else if (same(path.front(), home)) trail_ = path;
  else if (!trail_.empty() && same(trail_.back(), path.front())) trail_.insert(trail_.end(), path.begin() + 1, path.end());
  else trail_.clear();  // from where no trail leads (the arm was moved by another client): none
}

bool RoutedSensing::retrace(std::string* error) {
  if (trail_.empty() || !same(trail_.back(), arm_.joints())) {
    *error = "no trail from the start configuration to where the arm stands";
    return false;
  }
  const JointPath back(trail_.rbegin(), trail_.rend());
  if (!arm_.executePath(back, error)) return false;
  trail_.clear();
  return true;
}

bool RoutedSensing::moveTo(const JointVector& goal, std::string* error) {
  std::string direct;
  if (moveAlongPlan(goal, &direct)) return true;
  if (cancel_ != nullptr && cancel_->cancelled()) {
    *error = "cancelled";
    return false;
  }
  ++fallbacks_;
  // Back to the start configuration (outside the cabinet, camera on the opening), then on from there.
  if (log_) log_("direct route to the view failed (" + direct + "); going via the start configuration");
  const JointVector retract = robot_.homeConfiguration();
  std::string via, back, straight;
  // A route out planned on the map; else back the way the arm came (its routes were free, and
  // sensing moves nothing); else the straight joint move out, which the arm refuses if it collides.
  if (!moveAlongPlan(retract, &via) && !retrace(&back) && !arm_.executePath({arm_.joints(), retract}, &straight)) {
    *error = "route to the view refused (" + direct + ") and retracting failed too (" + via + "; retracing: " + back +
             "; straight: " + straight + ")";
    return false;
  }
  trail_.clear();
  if (!moveAlongPlan(goal, &via)) {
    *error = "route to the view refused (" + direct + "), and again from the start configuration (" + via + ")";
    return false;
  }
  return true;
}

bool RoutedSensing::moveAndCapture(const viewpoint_selection::Viewpoint& v, std::string* error) {
  unreachable_ = false;
  if (!moveTo(v.joints, error)) {
    unreachable_ = !(cancel_ != nullptr && cancel_->cancelled());
    return false;
  }
  return perception_.capture(error);
}

}  // namespace retrieval_planner
