// Where a benchmark scene comes from, written as one string (the CSV's `scene` column):
//   gen:<style>:<small|large>:<seed>   the seeded generator (styles "paper", "easy": generateScene)
//   gen:paper:<small|large>:<seed>:<n>   the same with n objects, the target included (the scale sweep)
//   file:<path>                        a scene file in the documented format (retrieval_core/scene_file.h)
// ROS-free.
#pragma once

#include <string>
#include <vector>

#include "retrieval_core/scene.h"

namespace retrieval_bench {

// The generator styles a spec may name (retrieval_core::SceneStyle): "paper", "easy".
const std::vector<std::string>& generatorStyles();

// The scene of `spec`; throws std::invalid_argument naming what is wrong (unknown style or size,
// bad seed or count, unreadable or invalid file).
retrieval_core::Scene loadScene(const std::string& spec);

}  // namespace retrieval_bench
