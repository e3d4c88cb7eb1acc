// Test-only ArmBackend bound to the simulator core in-process. A path is handled as the simulator
// driver handles a FollowJointTrajectory goal: time-parametrised (timeParameterize), checked as a
// trajectory (joint limits, speeds, start at the current joints: checkTrajectory), checked for
// collisions on the true world (checkPath), and only then executed; a refused path moves nothing.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "retrieval_planner/plan_execution.h"
#include "ur5e_bullet_sim/sim_world.h"
#include "ur5e_bullet_sim/trajectory_check.h"

namespace retrieval_planner_test {

class SimArm : public retrieval_planner::ArmBackend {
 public:
  explicit SimArm(ur5e_bullet_sim::SimWorld& sim, double speed_scale = 1.0, double start_tolerance = 0.01,
                  double resolution = 0.005)
      : sim_(sim), speed_scale_(speed_scale), start_tolerance_(start_tolerance), resolution_(resolution) {}

  retrieval_core::JointVector joints() const override { return sim_.joints(); }

  bool executePath(const retrieval_core::JointPath& path, std::string* error) override {
    const auto& limits = model().limits();
    const auto timed = retrieval_planner::timeParameterize(path, limits.max_velocity, speed_scale_);
    if (timed.points.empty()) return refuse(error, path.empty() ? "empty path" : "path not finite");
    const auto& names = retrieval_core::UR5eModel::jointNames();
    std::vector<ur5e_bullet_sim::TrajectoryPointIn> points(timed.points.size());
    for (size_t i = 0; i < points.size(); ++i) {
      points[i].time = timed.times[i];
      points[i].positions.assign(timed.points[i].data(), timed.points[i].data() + retrieval_core::kNumJoints);
    }
    const auto check = ur5e_bullet_sim::checkTrajectory(std::vector<std::string>(names.begin(), names.end()), points,
                                                        sim_.joints(), limits, start_tolerance_);
    if (!check.ok()) return refuse(error, "trajectory rejected: " + check.message);
    const auto collision = sim_.checkPath(check.path.points, resolution_);
    if (!collision.ok)
      return refuse(error, "collision along the path, " + collision.message);  // names the link and what it hits
    for (const auto& q : check.path.points) sim_.setJoints(q);
    ++paths_;
    duration_ += check.path.duration();
    return true;
  }

  bool grasp(int label, std::string* error) override {
    if (label <= 0) return refuse(error, "label " + std::to_string(label) + " is no object");
    const auto r = sim_.grasp(static_cast<uint32_t>(label));
    return r.ok || refuse(error, r.message);
  }

  bool release(std::string* error) override {
    const auto r = sim_.release();
    if (!r.ok) return refuse(error, r.message);
    releases_.push_back(r);
    return true;
  }

  size_t pathsExecuted() const { return paths_; }
  double duration() const { return duration_; }  // of the executed trajectories (s)
  const std::vector<ur5e_bullet_sim::ReleaseResult>& releases() const { return releases_; }
  static const retrieval_core::UR5eModel& model() {
    static const retrieval_core::UR5eModel m;
    return m;
  }

 private:
  static bool refuse(std::string* error, const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  }

  ur5e_bullet_sim::SimWorld& sim_;
  double speed_scale_, start_tolerance_, resolution_;
  size_t paths_ = 0;
  double duration_ = 0.0;
  std::vector<ur5e_bullet_sim::ReleaseResult> releases_;
};

}  // namespace retrieval_planner_test
