#include "retrieval_bench/scene_source.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_generator.h"

namespace retrieval_bench {

const std::vector<std::string>& generatorStyles() {
  static const std::vector<std::string> styles{"paper", "easy", "authors"};
  return styles;
}

namespace {

unsigned long long parseCount(const std::string& spec, const char* what, const std::string& text) {
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || text[0] == '-')
    throw std::invalid_argument("scene '" + spec + "': " + what + " must be a non-negative integer");
  return value;
}

}  // namespace

retrieval_core::Scene loadScene(const std::string& spec) {
  if (spec.rfind("file:", 0) == 0) return retrieval_core::loadSceneFile(spec.substr(5));
  if (spec.rfind("gen:", 0) != 0)
    throw std::invalid_argument("scene '" + spec + "': expected gen:<style>:<small|large>:<seed>[:<objects>] or file:<path>");
  std::vector<std::string> parts;
  for (size_t start = 4;;) {
    const size_t colon = spec.find(':', start);
    parts.push_back(spec.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() != 3 && parts.size() != 4)
    throw std::invalid_argument("scene '" + spec + "': expected gen:<style>:<small|large>:<seed>[:<objects>]");
  const auto& styles = generatorStyles();
  if (std::find(styles.begin(), styles.end(), parts[0]) == styles.end())
    throw std::invalid_argument("scene '" + spec + "': unknown generator style '" + parts[0] + "'");
  if (parts[1] != "small" && parts[1] != "large")
    throw std::invalid_argument("scene '" + spec + "': size must be small or large");
  const unsigned long long seed = parseCount(spec, "seed", parts[2]);
  const unsigned long long objects = parts.size() == 4 ? parseCount(spec, "objects", parts[3]) : 0;
  if (parts.size() == 4 && (objects < retrieval_core::kMinSceneObjects || objects > retrieval_core::kMaxSceneObjects))
    throw std::invalid_argument("scene '" + spec + "': objects must be from " +
                                std::to_string(retrieval_core::kMinSceneObjects) + " to " +
                                std::to_string(retrieval_core::kMaxSceneObjects));
  retrieval_core::SceneStyle style;
  retrieval_core::parseSceneStyle(parts[0], &style);
  if (objects != 0 && style == retrieval_core::SceneStyle::kEasy)
    throw std::invalid_argument("scene '" + spec + "': a count of objects is for the paper and authors styles");
  return retrieval_core::generateScene(
      seed, parts[1] == "large" ? retrieval_core::SceneSize::kLarge : retrieval_core::SceneSize::kSmall, style,
      static_cast<int>(objects));
}

}  // namespace retrieval_bench
