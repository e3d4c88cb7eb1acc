// The view-motion policy (DESIGN.md §3): the sensing port the pipeline takes
// (viewpoint_selection::SensingBackend) over the robot ports. A view is reached along a route
// planned on the current map (MotionPlanner::connect with the map's objects, unobserved space an
// obstacle); when that route is refused, via the start configuration outside the cabinet (planned,
// else back along the routes that led here, else the straight joint move out, which the arm
// checks); then captured and fused. ROS-free: the
// action server and the benchmark both sense through it.
#pragma once

#include <functional>
#include <string>

#include "retrieval_core/robot_ports.h"
#include "retrieval_core/ur5e_model.h"
#include "retrieval_planner/cancel.h"
#include "retrieval_planner/motion_planner.h"
#include "viewpoint_selection/sensing.h"

namespace retrieval_planner {

// The ways into the cabinet to a view deep inside are narrow for RRTConnect: on paper scene small
// 83 (seed 1) IAS's views 34-43 cm deep were each refused after the planner's default 4000
// iterations (about 1 s here), and IAS ended without the target after three such refusals; with
// 32,000 iterations each was routed, the slowest after 4.8 s. A refused view costs two failed plans
// and a retry, a slow route only its seconds (they count as motion, not as planning time).
inline MotionPlannerOptions routeMotionOptions() {
  MotionPlannerOptions o;
  o.max_iterations = 24000;
  o.max_time = 12.0;  // a guard against a loaded machine; the iterations decide
  return o;
}

struct RouteOptions {
  double plan_time = 12.0;  // s of motion planning per route
  MotionPlannerOptions motion = routeMotionOptions();
};

class RoutedSensing : public viewpoint_selection::SensingBackend {
 public:
  // Everything given must outlive the object; `cancel` may be null, `log` empty.
  RoutedSensing(const retrieval_core::UR5eModel& robot, retrieval_core::ArmBackend& arm,
                retrieval_core::PerceptionBackend& perception, const RouteOptions& options, const CancelToken* cancel,
                std::function<void(const std::string&)> log = {});

  // Moves the arm to `goal` along a route planned on map() (via the start configuration when the
  // direct route fails); false with why.
  bool moveTo(const JointVector& goal, std::string* error);

  bool moveAndCapture(const viewpoint_selection::Viewpoint& v, std::string* error) override;
  const retrieval_core::WorldModel& map() const override { return perception_.map(); }
  retrieval_core::JointVector currentJoints() const override { return arm_.joints(); }
  bool targetDetected() const override;
  bool lastViewUnreachable() const override { return unreachable_; }

  int fallbacks() const { return fallbacks_; }               // routes that went via the start configuration
  double routePlanningSeconds() const { return planning_; }  // wall clock spent planning routes

 private:
  // Plans on map() from the arm's joints to `goal` and runs it; false with why.
  bool moveAlongPlan(const JointVector& goal, std::string* error);
  // Extends the trail by a route just run from its end (or restarts it at the start configuration).
  void follow(const JointPath& path);
  // Runs the trail backwards, to the start configuration; false with why.
  bool retrace(std::string* error);

  const retrieval_core::UR5eModel& robot_;
  retrieval_core::ArmBackend& arm_;
  retrieval_core::PerceptionBackend& perception_;
  RouteOptions options_;
  const CancelToken* cancel_;
  std::function<void(const std::string&)> log_;
  // The routes run since the arm left the start configuration, joined: the way back out.
  JointPath trail_;
  bool unreachable_ = false;  // the last moveAndCapture found no route to its view
  int fallbacks_ = 0;
  double planning_ = 0.0;
};

}  // namespace retrieval_planner
