#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "retrieval_core/scene_file.h"

using namespace retrieval_core;

namespace {

const char* kValid = R"(
name: s000
cabinet:
  pose: {x: 0.45, y: 0.0, z: 0.0, yaw: 0.0}
  depth: 0.60
  width: 0.90
  height: 0.40
  wall_thickness: 0.03
objects:
  - {name: mustard_0, class: mustard_bottle, shape: box, size: [0.095, 0.06, 0.19], x: 0.45, y: 0.10, yaw: 0.3, target: true}
  - {name: can_1, class: soup_can, shape: cylinder, radius: 0.034, height: 0.10, x: 0.20, y: 0.05, yaw: 0.0}
)";

// Replace the first occurrence of `from` in the valid file by `to`.
std::string broken(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::string errorOf(const std::string& text) {
  try {
    parseScene(text, "case.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SceneFile, ParsesTheDocumentedExample) {
  const Scene s = parseScene(kValid);
  EXPECT_EQ(s.name, "s000");
  EXPECT_DOUBLE_EQ(s.cabinet.x, 0.45);
  EXPECT_DOUBLE_EQ(s.cabinet.depth, 0.60);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].shape, ShapeType::kBox);
  EXPECT_TRUE(s.objects[0].target);
  EXPECT_DOUBLE_EQ(s.objects[0].pose.yaw, 0.3);
  EXPECT_EQ(s.objects[1].shape, ShapeType::kCylinder);
  EXPECT_DOUBLE_EQ(s.objects[1].radius(), 0.034);
  EXPECT_DOUBLE_EQ(s.objects[1].height(), 0.10);
  EXPECT_EQ(s.target()->name, "mustard_0");
  EXPECT_EQ(s.targetIndex(), 0);
}

TEST(SceneFile, RoundTripsThroughYaml) {
  const Scene a = parseScene(kValid);
  const Scene b = parseScene(sceneToYaml(a));
  EXPECT_EQ(sceneToYaml(a), sceneToYaml(b));
  ASSERT_EQ(b.objects.size(), a.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(b.objects[i].name, a.objects[i].name);
    EXPECT_NEAR(b.objects[i].pose.x, a.objects[i].pose.x, 1e-9);
    EXPECT_NEAR((b.objects[i].size - a.objects[i].size).norm(), 0.0, 1e-9);
  }
}

TEST(SceneFile, MissingPoseUsesTheDefaultPlacement) {
  const Scene s = parseScene(broken("  pose: {x: 0.45, y: 0.0, z: 0.0, yaw: 0.0}\n", ""));
  const Cabinet d = defaultCabinetPlacement(s.cabinet);
  EXPECT_DOUBLE_EQ(s.cabinet.x, d.x);
  EXPECT_DOUBLE_EQ(s.cabinet.z, d.z);
}

TEST(SceneFile, SavesAndLoadsFiles) {
  const Scene a = parseScene(kValid);
  const std::string path = testing::TempDir() + "scene_roundtrip.yaml";
  saveSceneFile(a, path);
  EXPECT_EQ(sceneToYaml(loadSceneFile(path)), sceneToYaml(a));
  std::remove(path.c_str());
  EXPECT_THROW(loadSceneFile("/nonexistent/scene.yaml"), SceneError);
}

struct BrokenCase {
  const char* what;
  std::string text;
  const char* expected;  // substring of the error, naming the field
};

TEST(SceneFile, EveryBrokenFileNamesItsField) {
  const std::vector<BrokenCase> cases = {
      {"not yaml", "name: [unclosed", "not valid YAML"},
      {"unknown top key", std::string(kValid) + "colour: red\n", "colour: unknown key"},
      {"unknown cabinet key", broken("  depth: 0.60", "  dept: 0.60"), "cabinet.dept: unknown key"},
      {"unknown object key", broken("y: 0.05, yaw: 0.0}", "y: 0.05, yaw: 0.0, mass: 2}"), "objects[1].mass: unknown key"},
      {"missing cabinet", "name: x\nobjects: []\n", "cabinet: missing"},
      {"negative depth", broken("depth: 0.60", "depth: -0.60"), "cabinet.depth: must be > 0"},
      {"zero wall", broken("wall_thickness: 0.03", "wall_thickness: 0"), "cabinet.wall_thickness: must be > 0"},
      {"text depth", broken("depth: 0.60", "depth: deep"), "cabinet.depth: must be a number"},
      {"negative radius", broken("radius: 0.034", "radius: -0.034"), "objects[1].radius: must be > 0"},
      {"negative box size", broken("size: [0.095, 0.06", "size: [0.095, -0.06"), "objects[0].size[1]: must be > 0"},
      {"short size", broken("size: [0.095, 0.06, 0.19]", "size: [0.095, 0.06]"), "objects[0].size: must be a list of 3"},
      {"bad shape", broken("shape: cylinder", "shape: sphere"), "objects[1].shape: must be 'box' or 'cylinder'"},
      {"missing x", broken("x: 0.20, ", ""), "objects[1].x: missing"},
      {"missing class", broken("class: soup_can, ", ""), "objects[1].class: missing"},
      {"outside", broken("x: 0.20", "x: 0.59"), "objects[1]: 'can_1' lies (partly) outside"},
      {"outside sideways", broken("y: 0.05", "y: 0.44"), "objects[1]: 'can_1' lies (partly) outside"},
      {"overlap", broken("x: 0.20, y: 0.05", "x: 0.44, y: 0.12"), "objects[1]: 'can_1' overlaps objects[0] 'mustard_0'"},
      {"no target", broken(", target: true", ""), "objects: no object has target: true"},
      {"two targets", broken("y: 0.05, yaw: 0.0}", "y: 0.05, yaw: 0.0, target: true}"), "more than one object has target"},
      {"duplicate name", broken("name: can_1", "name: mustard_0"), "objects[1].name: duplicate name"},
      {"too tall", broken("height: 0.10", "height: 0.50"), "objects[1].height: taller than the cabinet"},
      {"objects not a list", "cabinet: {depth: 0.5, width: 0.8, height: 0.4}\nobjects: 3\n", "objects: must be a list"},
      {"bad target flag", broken("target: true", "target: maybe"), "objects[0].target: must be true or false"},
      {"infinite", broken("x: 0.20", "x: .inf"), "objects[1].x: must be finite"},
  };
  for (const auto& c : cases) {
    const std::string err = errorOf(c.text);
    EXPECT_NE(err.find(c.expected), std::string::npos) << c.what << ": got '" << err << "'";
    EXPECT_NE(err.find("case.yaml"), std::string::npos) << c.what << ": error must name the file";
  }
}

// Found by fuzz_scene_file: YAML that is no scene in shapes the field checks did not expect threw
// yaml-cpp's BadConversion past the parser (the driver catches SceneError only). Each is a
// SceneError naming the field now; keys given twice (yaml-cpp keeps them silently) are refused.
TEST(SceneFile, NonScalarKeysAndNamesAndRepeatedKeysAreSceneErrors) {
  const std::vector<BrokenCase> cases = {
      {"sequence as a key", broken("{name: can_1,", "{name: can_1, [0.1, 0.05]: 1,"), "objects[1]: keys must be plain names"},
      {"map key at the root", std::string("[a, b]: 1\n") + kValid, "<root>: keys must be plain names"},
      {"name a mapping", broken("name: s000", "name: {first: a}"), "name: must be a string"},
      {"object name a list", broken("name: can_1", "name: [can, 1]"), "objects[1].name: must be a string"},
      {"class given twice", broken("class: soup_can,", "class: soup_can, class: apple,"), "objects[1].class: given twice"},
      {"document a list", "- 1\n- 2\n", "<document>: must be a mapping"},
      {"empty document", "", "<document>: must be a mapping"},
  };
  for (const auto& c : cases) {
    const std::string err = errorOf(c.text);
    EXPECT_NE(err.find(c.expected), std::string::npos) << c.what << ": got '" << err << "'";
  }
}

TEST(SceneFile, ValidateSceneCatchesProgrammaticMistakes) {
  Scene s = parseScene(kValid);
  s.objects[1].pose.x = s.objects[0].pose.x;
  s.objects[1].pose.y = s.objects[0].pose.y;
  EXPECT_THROW(validateScene(s), SceneError);
}

TEST(Footprints, OverlapTestsAreExact) {
  SceneObject a, b;
  a.shape = b.shape = ShapeType::kBox;
  a.size = b.size = Eigen::Vector3d(0.1, 0.1, 0.1);
  a.pose = {0, 0, 0};
  b.pose = {0.105, 0, 0};
  EXPECT_FALSE(footprintsOverlap(a, b));
  EXPECT_TRUE(footprintsOverlap(a, b, 0.003));  // 6 mm total clearance > 5 mm gap
  b.pose = {0.12, 0.0, M_PI / 4};  // corner pointing at a: reaches 0.12 - 0.0707 = 0.049 < 0.05
  EXPECT_TRUE(footprintsOverlap(a, b));
  SceneObject c;
  c.shape = ShapeType::kCylinder;
  c.size = Eigen::Vector3d(0.06, 0.06, 0.1);
  c.pose = {0.0, 0.081, 0};
  EXPECT_FALSE(footprintsOverlap(a, c));  // 0.081 - 0.05 = 0.031 > r 0.03
  c.pose = {0.0, 0.079, 0};
  EXPECT_TRUE(footprintsOverlap(a, c));
  c.pose = {0.07, 0.07, 0};  // near the corner: distance to corner 0.0283 < 0.03
  EXPECT_TRUE(footprintsOverlap(a, c));
  c.pose = {0.074, 0.074, 0};  // 0.0339 > 0.03
  EXPECT_FALSE(footprintsOverlap(a, c));
}
