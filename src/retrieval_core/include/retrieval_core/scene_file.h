// Scene files (YAML). The format is documented in README.md ("Scene files"); every error names the
// field that is wrong, e.g. "objects[2].radius: must be > 0 (got -0.01)".
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "retrieval_core/scene.h"

namespace retrieval_core {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The cabinet placement used when a scene file has no `cabinet.pose` (see ur5e_model.h).
Cabinet defaultCabinetPlacement(Cabinet cabinet);

// Scene files are small (a few kB); bigger ones are refused before they are read.
constexpr size_t kMaxSceneFileBytes = 1 << 20;

Scene parseScene(const std::string& yaml_text, const std::string& source_name = "<string>");
Scene loadSceneFile(const std::string& path);
// Every *.yaml scene file of a folder, sorted by file name (a benchmark set). Throws SceneError
// naming the folder when it cannot be read or holds none, or the first broken file.
std::vector<Scene> loadSceneFolder(const std::string& folder);
std::string sceneToYaml(const Scene& scene);
void saveSceneFile(const Scene& scene, const std::string& path);

// Throws SceneError naming the first broken field: non-positive sizes, objects outside the
// cabinet, overlapping objects, duplicate names, no target or more than one target.
void validateScene(const Scene& scene);

}  // namespace retrieval_core
