#include "retrieval_planner/routed_sensing.h"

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
    *error = "no collision-free route on the map found in " + std::to_string(options_.plan_time) +
             " s (start: " + (world.valid(start) ? "free" : world.firstCollision(start)) +
             ", goal: " + (world.valid(goal) ? "free" : world.firstCollision(goal)) + ")";
    return false;
  }
  return arm_.executePath(*path, error);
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
  std::string via;
  if (!moveAlongPlan(retract, &via)) {
    // The straight joint move out; the arm refuses it if it collides.
    if (!arm_.executePath({arm_.joints(), retract}, &via)) {
      *error = "route to the view refused (" + direct + ") and retracting failed too (" + via + ")";
      return false;
    }
  }
  if (!moveAlongPlan(goal, &via)) {
    *error = "route to the view refused (" + direct + "), and again from the start configuration (" + via + ")";
    return false;
  }
  return true;
}

bool RoutedSensing::moveAndCapture(const viewpoint_selection::Viewpoint& v, std::string* error) {
  return moveTo(v.joints, error) && perception_.capture(error);
}

}  // namespace retrieval_planner
