#include "retrieval_bench/scene_source.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"

namespace retrieval_bench {

const std::vector<std::string>& generatorStyles() {
  static const std::vector<std::string> styles{"paper", "easy"};
  return styles;
}

retrieval_core::Scene loadScene(const std::string& spec) {
  if (spec.rfind("file:", 0) == 0) return retrieval_core::loadSceneFile(spec.substr(5));
  if (spec.rfind("gen:", 0) != 0)
    throw std::invalid_argument("scene '" + spec + "': expected gen:<style>:<small|large>:<seed> or file:<path>");
  std::vector<std::string> parts;
  for (size_t start = 4;;) {
    const size_t colon = spec.find(':', start);
    parts.push_back(spec.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() != 3) throw std::invalid_argument("scene '" + spec + "': expected gen:<style>:<small|large>:<seed>");
  const auto& styles = generatorStyles();
  if (std::find(styles.begin(), styles.end(), parts[0]) == styles.end())
    throw std::invalid_argument("scene '" + spec + "': unknown generator style '" + parts[0] + "'");
  if (parts[1] != "small" && parts[1] != "large")
    throw std::invalid_argument("scene '" + spec + "': size must be small or large");
  char* end = nullptr;
  const unsigned long long seed = std::strtoull(parts[2].c_str(), &end, 10);
  if (parts[2].empty() || *end != '\0') throw std::invalid_argument("scene '" + spec + "': seed must be an integer");
  retrieval_core::SceneStyle style;
  retrieval_core::parseSceneStyle(parts[0], &style);
  return retrieval_core::generateScene(
      seed, parts[1] == "large" ? retrieval_core::SceneSize::kLarge : retrieval_core::SceneSize::kSmall, style);
}

}  // namespace retrieval_bench
