// Seeded cluttered scenes for tests and the benchmark, after the paper's distribution (REFERENCE_NOTES
// "Scenes"): small or large cabinet, a target and 5-8 other upright cylinders and boxes, obstacles
// at least 0.16 m apart and 0.20 m from the target (centre to centre), placed where the simulator
// puts a cabinet by default. (Stands in until retrieval_core's scene generator is available.)
#pragma once

#include <string>

#include "retrieval_core/random.h"
#include "retrieval_core/scene.h"
#include "retrieval_core/scene_file.h"

namespace viewpoint_selection {

inline retrieval_core::Scene makeTestScene(uint64_t seed, bool large) {
  using retrieval_core::SceneObject;
  using retrieval_core::ShapeType;
  retrieval_core::Random rng(seed);
  retrieval_core::Scene scene;
  scene.name = "test_scene_" + std::to_string(seed);
  retrieval_core::Cabinet& c = scene.cabinet;
  c.height = large ? 0.55 : 0.40;
  c.depth = large ? rng.uniform(0.7, 0.9) : rng.uniform(0.5, 0.7);
  c.width = large ? rng.uniform(1.0, 1.2) : rng.uniform(0.8, 1.0);
  c.wall_thickness = 0.03;
  c = retrieval_core::defaultCabinetPlacement(c);
  const int others = rng.uniformInt(5, 8);
  for (int attempt = 0; attempt < 2000 && static_cast<int>(scene.objects.size()) < others + 1; ++attempt) {
    SceneObject o;
    o.target = scene.objects.empty();
    o.shape = rng.uniform() < 0.5 ? ShapeType::kCylinder : ShapeType::kBox;
    if (o.shape == ShapeType::kCylinder) {
      const double r = rng.uniform(0.03, 0.045);
      o.size = {2 * r, 2 * r, rng.uniform(0.08, 0.2)};
      o.cls = "soup_can";
    } else {
      o.size = {rng.uniform(0.05, 0.07), rng.uniform(0.06, 0.12), rng.uniform(0.1, 0.25)};
      o.cls = "cracker_box";
    }
    o.pose = {rng.uniform(0.12, c.depth - 0.08), rng.uniform(-0.5 * c.width + 0.08, 0.5 * c.width - 0.08),
              rng.uniform(-M_PI, M_PI)};
    bool clear = true;
    for (const SceneObject& p : scene.objects) {
      const double gap = (p.target || o.target) ? 0.20 : 0.16;
      if (std::hypot(p.pose.x - o.pose.x, p.pose.y - o.pose.y) < gap || retrieval_core::footprintsOverlap(p, o, 0.01))
        clear = false;
    }
    if (!clear) continue;
    o.name = (o.target ? "target_" : "object_") + std::to_string(scene.objects.size());
    scene.objects.push_back(o);
  }
  return scene;
}

}  // namespace viewpoint_selection
