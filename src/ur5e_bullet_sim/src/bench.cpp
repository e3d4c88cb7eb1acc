// ur5e_bullet_sim_bench: the fast camera against the stock loop of btCollisionWorld::rayTest calls,
// on the same cluttered large cabinet, same camera pose (DESIGN.md §8). Runs without a roscore.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include "retrieval_core/camera_model.h"
#include "ur5e_bullet_sim/example_scenes.h"
#include "ur5e_bullet_sim/floating_arm.h"
#include "ur5e_bullet_sim/image_comparison.h"
#include "ur5e_bullet_sim/mesh_ray_reference.h"
#include "ur5e_bullet_sim/sim_world.h"
#include "retrieval_core/scene_generator.h"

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

retrieval_core::Scene benchScene() { return retrieval_core::generateScene(7, retrieval_core::SceneSize::kLarge, retrieval_core::SceneStyle::kEasy); }

}  // namespace

int main() {
  const retrieval_core::Scene scene = benchScene();
  SimWorld world(scene, std::make_shared<FloatingArm>());
  // The wrist camera's typical first view: just outside the opening, looking in and down.
  const Eigen::Isometry3d cabinet = scene.cabinet.pose();
  const Eigen::Vector3d eye = cabinet * Eigen::Vector3d(-0.10, 0.0, 0.8 * scene.cabinet.height);
  const Eigen::Vector3d target = cabinet * Eigen::Vector3d(0.5 * scene.cabinet.depth, 0.0, 0.1);
  world.setJoints(FloatingArm::toJoints(FloatingArm::lookAt(eye, target)));
  const auto k = retrieval_core::CameraIntrinsics::wristCamera(0.25);

  DepthImage stock, mesh, fast1, fast2;
  const double t_stock = medianSeconds(3, [&] { stock = world.renderWithRayTest(k); });
  const MeshRayReference mesh_world(world.primitives());
  const Eigen::Isometry3d camera = world.arm().cameraPose(world.joints());
  const double t_mesh = medianSeconds(3, [&] { mesh = mesh_world.render(camera, k); });
  const double t_fast1 = medianSeconds(21, [&] { fast1 = world.render(k, 1); });
  const double t_fast2 = medianSeconds(21, [&] { fast2 = world.render(k, 2); });
  const double t_cloud = medianSeconds(21, [&] { world.capture(k, 2); });

  const ImageComparison cmp = compareWithStock(stock, fast2, world.primitives(), camera, k);
  const ImageComparison exact = compareWithStock(mesh, fast2, world.primitives(), camera, k);
  long thread_diff = 0, hits = 0;
  for (size_t i = 0; i < fast2.depth.size(); ++i) {
    hits += fast2.depth[i] > 0;
    thread_diff += fast1.depth[i] != fast2.depth[i] || fast1.label[i] != fast2.label[i];
  }

  const double rays = double(k.width) * k.height;
  std::printf("scene %s: %zu objects, image %dx%d (%ld pixels hit)\n", scene.name.c_str(), scene.objects.size(),
              k.width, k.height, hits);
  std::printf("%-40s %12s %12s %10s\n", "method", "time [ms]", "Mrays/s", "speedup");
  std::printf("%-40s %12.2f %12.3f %10.1f\n", "btCollisionWorld::rayTest loop (stock)", 1e3 * t_stock,
              rays / t_stock / 1e6, 1.0);
  std::printf("%-40s %12.2f %12.3f %10.1f\n", "rayTest loop on triangle meshes (stock)", 1e3 * t_mesh,
              rays / t_mesh / 1e6, t_stock / t_mesh);
  std::printf("%-40s %12.2f %12.3f %10.1f\n", "analytic primitives, 1 thread", 1e3 * t_fast1, rays / t_fast1 / 1e6,
              t_stock / t_fast1);
  std::printf("%-40s %12.2f %12.3f %10.1f\n", "analytic primitives, 2 threads", 1e3 * t_fast2, rays / t_fast2 / 1e6,
              t_stock / t_fast2);
  std::printf("%-40s %12.2f %12s %10s\n", "capture (2 threads + cloud)", 1e3 * t_cloud, "-", "-");
  std::printf(
      "agreement with the stock loop over %zu pixels: %zu differ in label or hit/miss; where the labels\n"
      "  agree, max depth difference %.6f m and %zu pixels off by more than 1 mm\n",
      cmp.pixels, cmp.label_mismatch, cmp.max_depth_diff, cmp.depth_off);
  std::printf(
      "the %zu disagreements against the true geometry: stock missed a surface %zu, stock hit where its\n"
      "  ray enters no solid %zu, ties where two surfaces meet %zu, unexplained (fast camera wrong) %zu\n",
      cmp.label_mismatch + cmp.depth_off, cmp.stock_missed, cmp.stock_off_surface, cmp.seam_ties, cmp.unexplained);
  std::printf(
      "agreement with the rayTest loop on triangle meshes (exact ray-triangle tests): %zu pixels differ in\n"
      "  label or hit/miss, %zu off by more than 1 mm, max depth difference %.2e m (mesh missed a surface %zu,\n"
      "  mesh hit where its ray enters no solid %zu, ties %zu, unexplained %zu)\n",
      exact.label_mismatch, exact.depth_off, exact.max_depth_diff, exact.stock_missed, exact.stock_off_surface,
      exact.seam_ties, exact.unexplained);
  std::printf("fast camera: every hit within %.2e m of a surface with its label; 1 vs 2 threads: %ld pixels differ\n",
              cmp.fast_surface_err, thread_diff);
  std::printf(
      "RESULT speedup=%.2f capture_s=%.5f max_depth_diff_m=%.6f label_mismatch=%zu depth_off_1mm=%zu "
      "unexplained_mismatch=%zu fast_surface_err_m=%.2e stock_s=%.5f mesh_stock_s=%.5f mesh_speedup=%.2f "
      "mesh_label_mismatch=%zu mesh_depth_off_1mm=%zu mesh_max_depth_diff_m=%.2e\n",
      t_stock / t_fast2, t_cloud, cmp.max_depth_diff, cmp.label_mismatch, cmp.depth_off, cmp.unexplained,
      cmp.fast_surface_err, t_stock, t_mesh, t_mesh / t_fast2, exact.label_mismatch, exact.depth_off,
      exact.max_depth_diff);
  return 0;
}
