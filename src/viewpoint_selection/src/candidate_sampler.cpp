#include "viewpoint_selection/candidate_sampler.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace viewpoint_selection {

using retrieval_core::CellState;
using retrieval_core::JointVector;
using retrieval_core::Random;
using retrieval_core::WorldModel;

namespace {

// A Gaussian offset of `sigma` per axis, drawn z, y, x. Each draw is its own statement: the order
// of evaluation of a call's arguments is unspecified (GCC goes right to left, clang left to right),
// and a seed must give the same candidates whatever the compiler. z, y, x is the order GCC always
// drew them in, so the Release results stay as they were.
Eigen::Vector3d gaussian3(Random& rng, double sigma) {
  const double z = rng.normal(0, sigma);
  const double y = rng.normal(0, sigma);
  const double x = rng.normal(0, sigma);
  return {x, y, z};
}

}  // namespace

std::string SamplerParams::validate() const {
  if (candidates < 1) return "candidates must be >= 1 (got " + std::to_string(candidates) + ")";
  if (max_attempts < candidates) return "max_attempts must be >= candidates";
  if (!(x_min < x_max)) return "x_min must be < x_max";
  if (!(side_margin >= 0) || !(z_min >= 0) || !(z_above >= 0)) return "side_margin, z_min, z_above must be >= 0";
  if (!(min_focus_distance >= 0) || !(focus_sigma >= 0) || !(roll_sigma >= 0) || !(collision_margin >= 0))
    return "distances and sigmas must be >= 0";
  if (threads < 1) return "threads must be >= 1";
  return "";
}

Eigen::Isometry3d lookAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target, double roll) {
  const Eigen::Vector3d z = (target - position).normalized();
  // Image x (right) = forward x up; looking straight up or down falls back to cabinet +y as "up".
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  if (x.norm() < 1e-6) x = z.cross(Eigen::Vector3d::UnitY());
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R << x, y, z;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = position;
  return T;
}

CandidateSampler::CandidateSampler(const retrieval_core::UR5eModel& model, const SamplerParams& params)
    : model_(model), params_(params), checker_(model, params.collision_margin) {
  const std::string error = params.validate();
  if (!error.empty()) throw std::invalid_argument("SamplerParams: " + error);
}

bool CandidateSampler::feasible(const WorldModel& map, const Eigen::Isometry3d& camera_in_cabinet,
                                const JointVector& current, Viewpoint* out) const {
  // The camera itself must be in free space: in front of the opening, or in a free cell.
  const Eigen::Vector3d p = camera_in_cabinet.translation();
  const retrieval_core::CabinetGrid& g = map.grid();
  const Eigen::Vector3i c = g.cellOf(p);
  if (g.inside(c) && map.state(g.linear(c)) != CellState::kFree) return false;
  const Eigen::Isometry3d camera_in_base = map.cabinet().pose() * camera_in_cabinet;
  const Eigen::Isometry3d tool0 = camera_in_base * model_.tool0ToCameraOptical().inverse();
  std::vector<JointVector> solutions = model_.inverse(tool0, current);
  // Nearest first (largest joint move decides, as the arm moves all joints at once), ties by sum.
  auto cost = [&](const JointVector& q) {
    const JointVector d = (q - current).cwiseAbs();
    return std::make_pair(d.maxCoeff(), d.sum());
  };
  std::sort(solutions.begin(), solutions.end(),
            [&](const JointVector& a, const JointVector& b) { return cost(a) < cost(b); });
  for (const JointVector& q : solutions) {
    if (!model_.withinLimits(q) || !checker_.isFree(map, q)) continue;
    out->camera_in_cabinet = camera_in_cabinet;
    out->camera_in_base = camera_in_base;
    out->joints = q;
    return true;
  }
  return false;
}

std::vector<Viewpoint> CandidateSampler::keepFeasible(const WorldModel& map, std::vector<Viewpoint> poses,
                                                      const JointVector& current, size_t limit) const {
  std::vector<char> ok(poses.size(), 0);
  const int workers = std::max(1, std::min(params_.threads, static_cast<int>(poses.size())));
  auto work = [&](int w) {
    for (size_t i = w; i < poses.size(); i += workers)
      ok[i] = !std::isnan(poses[i].camera_in_cabinet.translation().x()) &&
              feasible(map, poses[i].camera_in_cabinet, current, &poses[i]);
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  std::vector<Viewpoint> kept;
  for (size_t i = 0; i < poses.size() && kept.size() < limit; ++i)
    if (ok[i]) kept.push_back(std::move(poses[i]));
  return kept;
}

Eigen::Vector3d CandidateSampler::aimPoint(const Eigen::Vector3d& focus, Random& rng) const {
  return focus + gaussian3(rng, params_.focus_sigma);
}

double CandidateSampler::sideLimit(const retrieval_core::Cabinet& cab) const {
  return std::max(0.0, 0.5 * cab.width - params_.side_margin);
}

double CandidateSampler::topLimit(const retrieval_core::Cabinet& cab, double x) const {
  const double z_max = x < 0.0 ? cab.height + params_.z_above : cab.height - params_.z_min;
  return std::max(params_.z_min, z_max);
}

Eigen::Isometry3d CandidateSampler::cameraAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target,
                                             double roll) const {
  // A degenerate pose (too close to its target) is marked by a NaN translation and skipped.
  if ((position - target).norm() < params_.min_focus_distance)
    return Eigen::Isometry3d(Eigen::Translation3d(Eigen::Vector3d::Constant(NAN)));
  return lookAt(position, target, roll);
}

std::vector<Viewpoint> CandidateSampler::sample(const WorldModel& map, const std::vector<Focus>& foci,
                                                const JointVector& current, Random& rng) const {
  std::vector<Viewpoint> kept;
  double total_weight = 0.0;
  for (const Focus& f : foci) total_weight += std::max(0.0, f.weight);
  if (foci.empty() || !(total_weight > 0)) return kept;
  const retrieval_core::Cabinet& cab = map.cabinet();
  const double y_half = sideLimit(cab);
  int attempts = 0;
  while (static_cast<int>(kept.size()) < params_.candidates && attempts < params_.max_attempts) {
    // Draw a batch serially (the random stream decides everything), test it in parallel.
    const int batch = std::min(params_.max_attempts - attempts, std::max(16, 2 * (params_.candidates - static_cast<int>(kept.size()))));
    std::vector<Viewpoint> poses(batch);
    for (Viewpoint& v : poses) {
      double pick = rng.uniform(0.0, total_weight);
      size_t f = 0;
      while (f + 1 < foci.size() && pick >= std::max(0.0, foci[f].weight)) pick -= std::max(0.0, foci[f++].weight);
      v.focus = foci[f].point;
      const Eigen::Vector3d target = aimPoint(v.focus, rng);
      const double x = rng.uniform(params_.x_min, params_.x_max);
      const double z = rng.uniform(params_.z_min, topLimit(cab, x));  // z before y: see gaussian3()
      const double y = rng.uniform(-y_half, y_half);
      const Eigen::Vector3d position(x, y, z);
      v.camera_in_cabinet = cameraAt(position, target, rng.normal(0, params_.roll_sigma));
    }
    std::vector<Viewpoint> feasible_now = keepFeasible(map, std::move(poses), current, params_.candidates - kept.size());
    kept.insert(kept.end(), std::make_move_iterator(feasible_now.begin()), std::make_move_iterator(feasible_now.end()));
    attempts += batch;
  }
  return kept;
}

std::vector<Viewpoint> CandidateSampler::around(const WorldModel& map, const std::vector<Viewpoint>& seeds, int per_seed,
                                                double sigma, const JointVector& current, Random& rng) const {
  const retrieval_core::Cabinet& cab = map.cabinet();
  const double y_half = sideLimit(cab);
  std::vector<Viewpoint> poses;
  for (const Viewpoint& seed : seeds)
    for (int k = 0; k < per_seed; ++k) {
      Viewpoint v;
      v.focus = seed.focus;
      const Eigen::Vector3d target = aimPoint(v.focus, rng);
      Eigen::Vector3d position =
          seed.camera_in_cabinet.translation() + gaussian3(rng, sigma);
      // Within the sampling box, as sample() draws.
      position.x() = std::clamp(position.x(), params_.x_min, params_.x_max);
      position.y() = std::clamp(position.y(), -y_half, y_half);
      position.z() = std::clamp(position.z(), params_.z_min, topLimit(cab, position.x()));
      v.camera_in_cabinet = cameraAt(position, target, rng.normal(0, params_.roll_sigma));
      poses.push_back(std::move(v));
    }
  const size_t all = poses.size();
  return keepFeasible(map, std::move(poses), current, all);
}

}  // namespace viewpoint_selection
