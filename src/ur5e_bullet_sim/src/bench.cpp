// ur5e_bullet_sim_bench: the fast camera against the stock loop of btCollisionWorld::rayTest calls,
// on the same cluttered large cabinet, same camera pose (DESIGN.md §8). Runs without a roscore.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include "retrieval_core/camera_model.h"
#include "ur5e_bullet_sim/example_scenes.h"
#include "ur5e_bullet_sim/floating_arm.h"
#include "ur5e_bullet_sim/sim_world.h"
#if __has_include("retrieval_core/scene_generator.h")
#include "retrieval_core/scene_generator.h"
#define HAVE_SCENE_GENERATOR 1
#endif

using namespace ur5e_bullet_sim;

namespace {

// Median wall time (seconds) of `runs` calls.
double medianSeconds(int runs, const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// Distance from a point to the nearest surface of the primitives with this label.
double surfaceDistance(const std::vector<Primitive>& prims, uint32_t label, const Eigen::Vector3d& p) {
  double best = 1e9;
  for (const auto& prim : prims) {
    if (prim.label != label) continue;
    const Eigen::Vector3d l = prim.pose.inverse() * p;
    const Eigen::Vector3d& h = prim.half_extents;
    double sdf;
    if (prim.type == Primitive::Type::kBox) {
      const Eigen::Vector3d q = l.cwiseAbs() - h;
      sdf = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    } else {
      const double dr = std::hypot(l.x(), l.y()) - h.x(), dz = std::abs(l.z()) - h.z();
      sdf = std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
    }
    best = std::min(best, std::abs(sdf));
  }
  return best;
}

retrieval_core::Scene benchScene() {
#ifdef HAVE_SCENE_GENERATOR
  return retrieval_core::generateScene(7, retrieval_core::SceneSize::kLarge);
#else
  return clutteredLargeScene();
#endif
}

}  // namespace

int main() {
  const retrieval_core::Scene scene = benchScene();
  auto arm = std::make_shared<FloatingArm>();
  SimWorld world(scene, arm);
  // The wrist camera's typical first view: just outside the opening, looking in and down.
  const Eigen::Isometry3d cabinet = scene.cabinet.pose();
  const Eigen::Vector3d eye = cabinet * Eigen::Vector3d(-0.10, 0.0, 0.8 * scene.cabinet.height);
  const Eigen::Vector3d target = cabinet * Eigen::Vector3d(0.5 * scene.cabinet.depth, 0.0, 0.1);
  world.setJoints(FloatingArm::toJoints(FloatingArm::lookAt(eye, target)));
  const auto k = retrieval_core::CameraIntrinsics::wristCamera(0.25);

  DepthImage stock, fast1, fast2;
  const double t_stock = medianSeconds(3, [&] { stock = world.renderWithRayTest(k); });
  const double t_fast1 = medianSeconds(21, [&] { fast1 = world.render(k, 1); });
  const double t_fast2 = medianSeconds(21, [&] { fast2 = world.render(k, 2); });
  const double t_cloud = medianSeconds(21, [&] { world.capture(k, 2); });

  // Agreement with the stock loop: labels (and hit/miss) per pixel, depth where both see the same thing.
  double max_diff = 0.0, surface_err = 0.0;
  long mismatch = 0, hits = 0, thread_diff = 0, depth_off = 0;
  const Eigen::Isometry3d camera = world.arm().cameraPose(world.joints());
  for (size_t i = 0; i < stock.depth.size(); ++i) {
    const bool hs = stock.depth[i] > 0, hf = fast2.depth[i] > 0;
    hits += hf;
    if (fast1.depth[i] != fast2.depth[i] || fast1.label[i] != fast2.label[i]) ++thread_diff;
    if (hf) {
      const int u = static_cast<int>(i % k.width), v = static_cast<int>(i / k.width);
      surface_err = std::max(surface_err, surfaceDistance(world.primitives(), fast2.label[i],
                                                          camera * (double(fast2.depth[i]) * k.ray(u, v))));
    }
    if (hs != hf || stock.label[i] != fast2.label[i]) {
      ++mismatch;
      continue;
    }
    const double diff = std::abs(stock.depth[i] - fast2.depth[i]);
    max_diff = std::max(max_diff, diff);
    depth_off += diff > 1e-3;
  }
  const double rays = double(k.width) * k.height;
  std::printf("scene %s: %zu objects, image %dx%d (%ld pixels hit)\n", scene.name.c_str(), scene.objects.size(),
              k.width, k.height, hits);
  std::printf("%-40s %12s %12s %10s\n", "method", "time [ms]", "Mrays/s", "speedup");
  std::printf("%-40s %12.2f %12.3f %10.1f\n", "btCollisionWorld::rayTest loop (stock)", 1e3 * t_stock,
              rays / t_stock / 1e6, 1.0);
  std::printf("%-40s %12.2f %12.3f %10.1f\n", "analytic primitives, 1 thread", 1e3 * t_fast1, rays / t_fast1 / 1e6,
              t_stock / t_fast1);
  std::printf("%-40s %12.2f %12.3f %10.1f\n", "analytic primitives, 2 threads", 1e3 * t_fast2, rays / t_fast2 / 1e6,
              t_stock / t_fast2);
  std::printf("%-40s %12.2f %12s %10s\n", "capture (2 threads + cloud)", 1e3 * t_cloud, "-", "-");
  std::printf(
      "agreement with the stock loop: %ld of %zu pixels differ in label or hit/miss; where both see the same\n"
      "  thing, max depth difference %.6f m and %ld pixels off by more than 1 mm\n",
      mismatch, stock.depth.size(), max_diff, depth_off);
  std::printf("fast camera: every hit within %.2e m of its primitive's surface; 1 vs 2 threads: %ld pixels differ\n",
              surface_err, thread_diff);
  std::printf(
      "RESULT speedup=%.2f capture_s=%.5f max_depth_diff_m=%.6f label_mismatch=%ld depth_off_1mm=%ld "
      "fast_surface_err_m=%.2e stock_s=%.5f\n",
      t_stock / t_fast2, t_cloud, max_diff, mismatch, depth_off, surface_err, t_stock);
  return 0;
}
