#include "ros_sensing_backend.h"

#include <ros/console.h>

#include "retrieval_planner/collision_world.h"

namespace retrieval_planner {

RosSensingBackend::RosSensingBackend(SystemLink& link, const retrieval_core::UR5eModel& robot,
                                     const RosSensingOptions& options, const CancelToken* cancel)
    : link_(link), robot_(robot), options_(options), cancel_(cancel) {}

bool RosSensingBackend::refresh(std::string* error) { return link_.latestMap(&map_, error); }

retrieval_core::JointVector RosSensingBackend::currentJoints() const {
  JointVector q;
  link_.joints(&q);
  return q;
}

bool RosSensingBackend::targetDetected() const {
  for (const retrieval_core::ObjectEstimate& e : map_.objects)
    if (e.model.target) return true;
  return false;
}

bool RosSensingBackend::moveAlongPlan(const JointVector& goal, std::string* error) {
  JointVector start;
  if (!link_.joints(&start)) {
    *error = "no joint state";
    return false;
  }
  if ((goal - start).cwiseAbs().maxCoeff() < 1e-4) return true;
  const CollisionWorld world(robot_, map_);  // with the map's objects
  const MotionPlanner planner(world, options_.motion);
  const auto path = planner.connect(start, goal, nullptr, Budget(options_.plan_time, cancel_));
  if (!path) {
    *error = "no collision-free route on the map found in " + std::to_string(options_.plan_time) + " s (start: " +
             (world.valid(start) ? "free" : world.firstCollision(start)) + ", goal: " +
             (world.valid(goal) ? "free" : world.firstCollision(goal)) + ")";
    return false;
  }
  return link_.runPath(*path, cancel_, nullptr, error);
}

bool RosSensingBackend::moveTo(const JointVector& goal, std::string* error) {
  std::string direct;
  if (moveAlongPlan(goal, &direct)) return true;
  if (cancel_ != nullptr && cancel_->cancelled()) {
    *error = "cancelled";
    return false;
  }
  ++refused_;
  // Back to the start configuration (outside the cabinet, camera on the opening), then on from there.
  ROS_WARN("retrieval_server: direct route to the view failed (%s); going via the start configuration", direct.c_str());
  const JointVector retract = robot_.homeConfiguration();
  std::string via;
  if (!moveAlongPlan(retract, &via)) {
    JointVector start;
    link_.joints(&start);
    // The straight joint move out; the driver refuses it if it collides.
    if (!link_.runPath({start, retract}, cancel_, nullptr, &via)) {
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

bool RosSensingBackend::moveAndCapture(const viewpoint_selection::Viewpoint& v, std::string* error) {
  if (!moveTo(v.joints, error)) return false;
  ros::WallDuration(options_.settle_time).sleep();
  if (!link_.captureAndFuse(error)) return false;
  return refresh(error);
}

}  // namespace retrieval_planner
