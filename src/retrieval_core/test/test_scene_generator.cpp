// Seeded scene generator: reproducibility and every constraint over many seeds of both sizes.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"

using namespace retrieval_core;

namespace {

constexpr int kSeeds = 100;

SceneObject cylinderAt(const std::string& name, double x, double y, double r, double h) {
  SceneObject o;
  o.name = name;
  o.cls = "soup_can";
  o.shape = ShapeType::kCylinder;
  o.size = Eigen::Vector3d(2 * r, 2 * r, h);
  o.pose = {x, y, 0.0};
  return o;
}

}  // namespace

TEST(SceneGenerator, SameSeedSameScene) {
  for (SceneSize size : {SceneSize::kSmall, SceneSize::kLarge}) {
    for (uint64_t seed : {0ull, 1ull, 12345ull}) {
      const std::string a = sceneToYaml(generateScene(seed, size));
      EXPECT_EQ(a, sceneToYaml(generateScene(seed, size)));
      // The YAML round trip keeps the scene (values are rounded to mm / mrad).
      EXPECT_EQ(a, sceneToYaml(parseScene(a)));
    }
  }
  EXPECT_NE(sceneToYaml(generateScene(1, SceneSize::kSmall)), sceneToYaml(generateScene(2, SceneSize::kSmall)));
  EXPECT_NE(sceneToYaml(generateScene(1, SceneSize::kSmall)), sceneToYaml(generateScene(1, SceneSize::kLarge)));
}

TEST(SceneGenerator, ClassesFitTheGripper) {
  const SideGraspParams grasp;
  ASSERT_GE(generatorObjectClasses().size(), 8u);
  for (const ObjectClass& c : generatorObjectClasses()) {
    EXPECT_LE(std::min(c.size.x(), c.size.y()) + 2 * grasp.clearance, grasp.max_opening) << c.name;
    EXPECT_GE(c.size.z(), grasp.min_height) << c.name;
    EXPECT_LE(c.size.z(), 0.40) << c.name;  // fits the small cabinet
  }
}

TEST(SceneGenerator, EverySceneMeetsEveryConstraint) {
  std::set<std::string> class_names;
  for (const ObjectClass& c : generatorObjectClasses()) class_names.insert(c.name);
  for (SceneSize size : {SceneSize::kSmall, SceneSize::kLarge}) {
    const bool large = size == SceneSize::kLarge;
    int attempts = 0, max_attempts = 0, objects = 0;
    double seconds = 0.0;
    for (int seed = 0; seed < kSeeds; ++seed) {
      GeneratorStats stats;
      const auto start = std::chrono::steady_clock::now();
      const Scene s = generateScene(seed, size, &stats);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::string where = s.name;
      attempts += stats.attempts;
      max_attempts = std::max(max_attempts, stats.attempts);
      EXPECT_NO_THROW(validateScene(s)) << where;
      const Cabinet& c = s.cabinet;
      EXPECT_DOUBLE_EQ(c.height, large ? 0.55 : 0.40);
      EXPECT_GE(c.depth, large ? 0.7 : 0.5);
      EXPECT_LE(c.depth, large ? 0.9 : 0.7);
      EXPECT_GE(c.width, large ? 1.0 : 0.8);
      EXPECT_LE(c.width, large ? 1.2 : 1.0);
      EXPECT_DOUBLE_EQ(c.wall_thickness, 0.03);
      const Cabinet placed = defaultCabinetPlacement(c);
      EXPECT_TRUE(c.x == placed.x && c.y == placed.y && c.z == placed.z && c.yaw == placed.yaw) << where;

      const int n = static_cast<int>(s.objects.size());
      objects += n;
      EXPECT_GE(n, 6) << where;
      EXPECT_LE(n, 9) << where;
      ASSERT_GE(s.targetIndex(), 0) << where;
      for (int i = 0; i < n; ++i) {
        const SceneObject& o = s.objects[i];
        EXPECT_EQ(o.name, o.cls + "_" + std::to_string(i));
        EXPECT_TRUE(class_names.count(o.cls)) << o.cls;
        // A few cm between neighbours so that fingers fit.
        for (int j = 0; j < i; ++j) EXPECT_FALSE(footprintsOverlap(o, s.objects[j], 0.012)) << where << " " << o.name;
        // Pickable on its own: the retrieval is solvable by clearing the way object by object.
        Scene alone;
        alone.cabinet = s.cabinet;
        alone.objects = {o};
        EXPECT_TRUE(sideGraspReachable(alone, 0)) << where << " " << o.name << " yaw " << o.pose.yaw;
      }
      // The target can be side-grasped, but every reachable grasp's insertion is blocked.
      EXPECT_TRUE(sideGraspReachable(s, s.targetIndex())) << where;
      ReachableGrasp free;
      EXPECT_FALSE(targetDirectlyRetrievable(s, &free))
          << where << ": free grasp at yaw " << free.grasp.approach_yaw << " tilt " << free.grasp.tilt;
    }
    std::printf("%s: %d scenes, mean %.2f attempts (max %d), mean %.2f objects, mean %.3f s per scene\n",
                large ? "large" : "small", kSeeds, double(attempts) / kSeeds, max_attempts, double(objects) / kSeeds,
                seconds / kSeeds);
  }
}

// The blocking check itself, on hand-made scenes.
TEST(SceneGenerator, CorridorCheckSeesBlockers) {
  Scene s;
  Cabinet c;
  c.depth = 0.7, c.width = 1.0, c.height = 0.55;
  s.cabinet = defaultCabinetPlacement(c);
  SceneObject target = cylinderAt("soup_can_0", 0.40, 0.0, 0.034, 0.10);
  target.target = true;
  s.objects = {target};
  ReachableGrasp free;
  ASSERT_TRUE(targetDirectlyRetrievable(s, &free));  // alone: straight in
  EXPECT_TRUE(insertionCorridorHits(s, 0, free).empty());

  // A narrow tall box straight in front blocks the straight approach, not the oblique ones.
  SceneObject post;
  post.name = "post_1";
  post.cls = "chips_can";
  post.shape = ShapeType::kBox;
  post.size = Eigen::Vector3d(0.06, 0.06, 0.25);
  post.pose = {0.12, 0.0, 0.0};
  s.objects.push_back(post);
  EXPECT_EQ(insertionCorridorHits(s, 0, free), std::vector<int>{1});
  EXPECT_TRUE(targetDirectlyRetrievable(s));
  // Boxed in from the front by a row of tall boxes: no free insertion remains.
  s.objects.pop_back();
  for (int k = -2; k <= 2; ++k) {
    SceneObject o;
    o.name = "cracker_box_" + std::to_string(s.objects.size());
    o.cls = "cracker_box";
    o.shape = ShapeType::kBox;
    o.size = Eigen::Vector3d(0.06, 0.16, 0.21);
    o.pose = {0.25, 0.17 * k, 0.0};
    s.objects.push_back(o);
  }
  ASSERT_NO_THROW(validateScene(s));
  EXPECT_FALSE(targetDirectlyRetrievable(s, &free));
  // A scene without a target is not retrievable.
  s.objects[0].target = false;
  EXPECT_FALSE(targetDirectlyRetrievable(s));
}
