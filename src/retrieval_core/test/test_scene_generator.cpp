// Seeded scene generator: reproducibility and every constraint over many seeds of both sizes and styles.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "retrieval_core/gripper.h"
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
  for (SceneStyle style : {SceneStyle::kPaper, SceneStyle::kEasy, SceneStyle::kAuthors}) {
    for (SceneSize size : {SceneSize::kSmall, SceneSize::kLarge}) {
      for (uint64_t seed : {0ull, 1ull, 12345ull}) {
        const std::string a = sceneToYaml(generateScene(seed, size, style));
        EXPECT_EQ(a, sceneToYaml(generateScene(seed, size, style)));
        // The YAML round trip keeps the scene (values are rounded to mm / mrad).
        EXPECT_EQ(a, sceneToYaml(parseScene(a)));
      }
    }
    EXPECT_NE(sceneToYaml(generateScene(1, SceneSize::kSmall, style)),
              sceneToYaml(generateScene(2, SceneSize::kSmall, style)));
    EXPECT_NE(sceneToYaml(generateScene(1, SceneSize::kSmall, style)),
              sceneToYaml(generateScene(1, SceneSize::kLarge, style)));
  }
  EXPECT_NE(sceneToYaml(generateScene(1, SceneSize::kSmall, SceneStyle::kPaper)),
            sceneToYaml(generateScene(1, SceneSize::kSmall, SceneStyle::kEasy)));
  SceneStyle style;
  EXPECT_TRUE(parseSceneStyle("paper", &style) && style == SceneStyle::kPaper);
  EXPECT_TRUE(parseSceneStyle("easy", &style) && style == SceneStyle::kEasy);
  EXPECT_TRUE(parseSceneStyle("authors", &style) && style == SceneStyle::kAuthors);
  EXPECT_STREQ(sceneStyleName(SceneStyle::kAuthors), "authors");
  EXPECT_FALSE(parseSceneStyle("hard", &style));
}

// A seed gives one scene on every machine and with every compiler: these files were written by a
// GCC Release build, and a clang (sanitizer) build must generate them too. Before the generator
// drew each random number in a statement of its own, clang (which evaluates a call's arguments left
// to right, GCC right to left) generated other scenes for all 160 seeds tried.
TEST(SceneGenerator, ASeedGivesTheSameSceneWithEveryCompiler) {
  struct Golden {
    const char* file;
    SceneStyle style;
    SceneSize size;
    uint64_t seed;
  };
  const Golden goldens[] = {{"paper_small_1", SceneStyle::kPaper, SceneSize::kSmall, 1},
                            {"paper_large_7", SceneStyle::kPaper, SceneSize::kLarge, 7},
                            {"easy_small_2", SceneStyle::kEasy, SceneSize::kSmall, 2},
                            {"easy_large_4", SceneStyle::kEasy, SceneSize::kLarge, 4}};
  for (const Golden& g : goldens) {
    const Scene expected = loadSceneFile(std::string(RETRIEVAL_TEST_DATA) + "/generated/" + g.file + ".yaml");
    EXPECT_EQ(sceneToYaml(expected), sceneToYaml(generateScene(g.seed, g.size, g.style))) << g.file;
  }
}

TEST(SceneGenerator, ClassesFitTheStyles) {
  ASSERT_GE(generatorObjectClasses(SceneStyle::kEasy).size(), 8u);
  for (const ObjectClass& c : generatorObjectClasses(SceneStyle::kEasy)) {
    EXPECT_LE(std::min(c.size.x(), c.size.y()), Gripper2F85::maxWidth()) << c.name;
    EXPECT_GE(c.size.z(), GraspSetParams().min_height) << c.name;
  }
  // The paper style holds every easy class, the long ones and some no jaw of this stroke holds.
  std::set<std::string> paper;
  int too_wide = 0;
  for (const ObjectClass& c : generatorObjectClasses(SceneStyle::kPaper)) {
    paper.insert(c.name);
    too_wide += std::min(c.size.x(), c.size.y()) > Gripper2F85::maxWidth();
    EXPECT_LE(c.size.z(), 0.40) << c.name;  // fits the small cabinet
  }
  for (const ObjectClass& c : generatorObjectClasses(SceneStyle::kEasy)) EXPECT_TRUE(paper.count(c.name)) << c.name;
  EXPECT_TRUE(paper.count("cracker_box") && paper.count("banana"));
  EXPECT_GE(too_wide, 2);
}

namespace {

// The constraints every style keeps, on one scene.
// objects: the count asked of the generator (0: the style's 6-9).
void expectCabinetAndLayout(const Scene& s, bool large, SceneStyle style, int objects = 0) {
  const std::string where = s.name;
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
  EXPECT_GE(n, objects != 0 ? objects : 6) << where;
  EXPECT_LE(n, objects != 0 ? objects : 9) << where;
  ASSERT_GE(s.targetIndex(), 0) << where;
  std::set<std::string> class_names;
  for (const ObjectClass& k : generatorObjectClasses(style)) class_names.insert(k.name);
  for (int i = 0; i < n; ++i) {
    const SceneObject& o = s.objects[i];
    EXPECT_EQ(o.name, o.cls + "_" + std::to_string(i));
    EXPECT_TRUE(class_names.count(o.cls)) << o.cls;
    // A few cm between neighbours so that fingers fit.
    for (int j = 0; j < i; ++j) EXPECT_FALSE(footprintsOverlap(o, s.objects[j], 0.012)) << where << " " << o.name;
  }
  // The target can be retrieved alone, but every reachable grasp's reach is blocked.
  EXPECT_TRUE(reachableAlone(s, s.targetIndex(), styleGraspParams(style))) << where;
  ReachableGrasp free;
  EXPECT_FALSE(targetDirectlyRetrievable(s, style, &free))
      << where << ": free grasp at yaw " << free.grasp.approach_yaw << " pitch " << free.grasp.pitch;
}

}  // namespace

TEST(SceneGenerator, EveryEasySceneMeetsEveryConstraint) {
  for (SceneSize size : {SceneSize::kSmall, SceneSize::kLarge}) {
    const bool large = size == SceneSize::kLarge;
    int attempts = 0, max_attempts = 0;
    double seconds = 0.0;
    for (int seed = 0; seed < kSeeds; ++seed) {
      GeneratorStats stats;
      const auto start = std::chrono::steady_clock::now();
      const Scene s = generateScene(seed, size, SceneStyle::kEasy, &stats);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      attempts += stats.attempts;
      max_attempts = std::max(max_attempts, stats.attempts);
      expectCabinetAndLayout(s, large, SceneStyle::kEasy);
      // Pickable on its own: the retrieval is solvable by clearing the way object by object.
      for (size_t i = 0; i < s.objects.size(); ++i) {
        Scene alone;
        alone.cabinet = s.cabinet;
        alone.objects = {s.objects[i]};
        EXPECT_TRUE(reachableAlone(alone, 0, styleGraspParams(SceneStyle::kEasy))) << s.name << " " << i;
      }
    }
    std::printf("easy %s: %d scenes, mean %.2f attempts (max %d), mean %.3f s per scene\n", large ? "large" : "small",
                kSeeds, double(attempts) / kSeeds, max_attempts, seconds / kSeeds);
  }
}

TEST(SceneGenerator, EveryPaperSceneMeetsEveryConstraint) {
  constexpr int kPaperSeeds = 30;
  for (SceneSize size : {SceneSize::kSmall, SceneSize::kLarge}) {
    const bool large = size == SceneSize::kLarge;
    int attempts = 0, unpickable = 0, objects = 0;
    double seconds = 0.0;
    for (int seed = 0; seed < kPaperSeeds; ++seed) {
      GeneratorStats stats;
      const auto start = std::chrono::steady_clock::now();
      const Scene s = generateScene(seed, size, SceneStyle::kPaper, &stats);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      attempts += stats.attempts;
      expectCabinetAndLayout(s, large, SceneStyle::kPaper);
      for (size_t i = 0; i < s.objects.size(); ++i) {
        Scene alone;
        alone.cabinet = s.cabinet;
        alone.objects = {s.objects[i]};
        unpickable += !reachableAlone(alone, 0, styleGraspParams(SceneStyle::kPaper));
        ++objects;
      }
    }
    std::printf("paper %s: %d scenes, mean %.2f attempts, %d of %d objects not pickable alone, mean %.3f s per scene\n",
                large ? "large" : "small", kPaperSeeds, double(attempts) / kPaperSeeds, unpickable, objects,
                seconds / kPaperSeeds);
    EXPECT_GT(unpickable, 0);  // some obstacles cannot be moved: the paper style keeps them
  }
}

// The authors' layout: every constraint of the paper style, the other objects at least 0.16 m apart
// and 0.20 m from the target (centre to centre), spread over the floor rather than packed round the
// target as the paper style packs them (within 0.22 m).
TEST(SceneGenerator, EveryAuthorsSceneKeepsTheAuthorsSpacing) {
  constexpr int kAuthorsSeeds = 20;
  int beyond_packing = 0, others = 0;
  for (SceneSize size : {SceneSize::kSmall, SceneSize::kLarge}) {
    for (int seed = 0; seed < kAuthorsSeeds; ++seed) {
      const Scene s = generateScene(seed, size, SceneStyle::kAuthors);
      EXPECT_EQ(s.name.rfind("authors_", 0), 0u) << s.name;
      expectCabinetAndLayout(s, size == SceneSize::kLarge, SceneStyle::kAuthors);
      const SceneObject& target = s.objects[s.targetIndex()];
      auto distance = [](const SceneObject& a, const SceneObject& b) {
        return std::hypot(a.pose.x - b.pose.x, a.pose.y - b.pose.y);
      };
      for (size_t i = 0; i < s.objects.size(); ++i) {
        if (static_cast<int>(i) == s.targetIndex()) continue;
        EXPECT_GE(distance(s.objects[i], target), 0.20 - 1e-9) << s.name << " " << s.objects[i].name;
        beyond_packing += distance(s.objects[i], target) > 0.22;
        ++others;
        for (size_t j = 0; j < i; ++j)
          if (static_cast<int>(j) != s.targetIndex())
            EXPECT_GE(distance(s.objects[i], s.objects[j]), 0.16 - 1e-9) << s.name << " " << s.objects[i].name;
      }
    }
  }
  EXPECT_GT(beyond_packing, others / 2) << beyond_packing << " of " << others << " beyond 0.22 m of the target";
}

// The scale sweep's scenes: a given count of objects, every constraint still met, and the rest of
// what the seed draws (the cabinet) as without a count.
TEST(SceneGenerator, PaperSceneHasTheCountOfObjectsAsked) {
  for (SceneSize size : {SceneSize::kSmall, SceneSize::kLarge}) {
    for (int objects : {5, 12}) {
      for (int seed = 0; seed < 4; ++seed) {
        const Scene s = generateScene(seed, size, SceneStyle::kPaper, objects);
        expectCabinetAndLayout(s, size == SceneSize::kLarge, SceneStyle::kPaper, objects);
        const Scene plain = generateScene(seed, size, SceneStyle::kPaper);
        EXPECT_EQ(s.cabinet.width, plain.cabinet.width);
        EXPECT_EQ(s.cabinet.depth, plain.cabinet.depth);
        EXPECT_NE(s.name, plain.name);
      }
    }
  }
  EXPECT_EQ(sceneToYaml(generateScene(3, SceneSize::kLarge, SceneStyle::kPaper, 0)),
            sceneToYaml(generateScene(3, SceneSize::kLarge, SceneStyle::kPaper)));
  EXPECT_THROW(generateScene(1, SceneSize::kSmall, SceneStyle::kPaper, 1), std::invalid_argument);
  EXPECT_THROW(generateScene(1, SceneSize::kSmall, SceneStyle::kPaper, kMaxSceneObjects + 1), std::invalid_argument);
  EXPECT_THROW(generateScene(1, SceneSize::kSmall, SceneStyle::kEasy, 7), std::invalid_argument);
}

// Paper style: every object's yaw is uniform on [-pi, pi). Chi-square over 8 bins against the
// uniform distribution (7 degrees of freedom: 24.32 is the 0.1 % critical value), over the
// objects of 60 scenes of each size; the scenes are seeded, so the verdict is deterministic.
TEST(SceneGenerator, PaperYawsAreUniform) {
  constexpr int kBins = 8;
  std::vector<SceneObject> objects;  // each scene generated once for both counts
  for (SceneSize size : {SceneSize::kSmall, SceneSize::kLarge})
    for (int seed = 100; seed < 160; ++seed)
      for (const SceneObject& o : generateScene(seed, size, SceneStyle::kPaper).objects) objects.push_back(o);
  for (bool targets : {false, true}) {
    std::vector<int> counts(kBins, 0);
    int n = 0;
    for (const SceneObject& o : objects) {
      if (o.target != targets) continue;
      const int bin = std::min(kBins - 1, static_cast<int>((o.pose.yaw + M_PI) / (2 * M_PI) * kBins));
      ++counts[std::max(0, bin)];
      ++n;
    }
    const double expected = static_cast<double>(n) / kBins;
    double chi2 = 0.0;
    for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
    std::printf("%s: %d yaws, chi-square %.2f over %d bins\n", targets ? "targets" : "non-targets", n, chi2, kBins);
    EXPECT_LT(chi2, 24.32) << (targets ? "targets" : "non-targets");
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
  ASSERT_TRUE(targetDirectlyRetrievable(s, SceneStyle::kEasy, &free));  // alone: straight in
  EXPECT_TRUE(reachCorridorHits(s, 0, free).empty());

  // A narrow tall box straight in front blocks the straight approach, not the oblique ones.
  SceneObject post;
  post.name = "post_1";
  post.cls = "chips_can";
  post.shape = ShapeType::kBox;
  post.size = Eigen::Vector3d(0.06, 0.06, 0.25);
  post.pose = {0.12, 0.0, 0.0};
  s.objects.push_back(post);
  EXPECT_EQ(reachCorridorHits(s, 0, free), std::vector<int>{1});
  EXPECT_TRUE(targetDirectlyRetrievable(s, SceneStyle::kEasy));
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
  EXPECT_FALSE(targetDirectlyRetrievable(s, SceneStyle::kEasy, &free));
  // A scene without a target is not retrievable.
  s.objects[0].target = false;
  EXPECT_FALSE(targetDirectlyRetrievable(s, SceneStyle::kEasy));
}
