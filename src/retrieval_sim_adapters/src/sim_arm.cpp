#include "retrieval_sim_adapters/sim_arm.h"

#include "retrieval_core/trajectory_timing.h"
#include "ur5e_bullet_sim/trajectory_check.h"

namespace retrieval_sim_adapters {

namespace {

bool refuse(std::string* error, const std::string& why) {
  if (error != nullptr) *error = why;
  return false;
}

}  // namespace

SimArm::SimArm(ur5e_bullet_sim::SimWorld& sim, double speed_scale, double start_tolerance, double resolution)
    : sim_(sim), speed_scale_(speed_scale), start_tolerance_(start_tolerance), resolution_(resolution) {}

bool SimArm::executePath(const retrieval_core::JointPath& path, std::string* error) {
  const auto& limits = model_.limits();
  const auto timed = retrieval_core::timeParameterize(path, limits.max_velocity, speed_scale_);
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

bool SimArm::grasp(int label, std::string* error) {
  if (label <= 0) return refuse(error, "label " + std::to_string(label) + " is no object");
  const auto r = sim_.grasp(static_cast<uint32_t>(label));
  return r.ok || refuse(error, r.message);
}

bool SimArm::release(retrieval_core::Pose2D* placed, std::string* error) {
  const auto r = sim_.release();
  if (!r.ok) return refuse(error, r.message);
  releases_.push_back(r);
  if (placed != nullptr) *placed = r.pose;
  return true;
}

}  // namespace retrieval_sim_adapters
