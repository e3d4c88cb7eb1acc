// libFuzzer target: any text through the scene-file parser, as the driver's ~load_scene reads a
// user's file. The only error the parser may raise is SceneError (the driver catches that one); a
// scene it accepts must pass validateScene and write back out as YAML.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_input.h"
#include "retrieval_core/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  retrieval_core::Scene scene;
  try {
    scene = retrieval_core::parseScene(text, "fuzz.yaml");
  } catch (const retrieval_core::SceneError&) {
    return 0;  // refused with a message: what a bad file should get
  }
  retrieval_core::validateScene(scene);  // throws (a crash here) if the parser let a bad scene through
  FUZZ_CHECK(scene.target() != nullptr);
  FUZZ_CHECK(!retrieval_core::sceneToYaml(scene).empty());
  return 0;
}
