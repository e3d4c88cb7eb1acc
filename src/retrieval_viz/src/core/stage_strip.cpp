#include "retrieval_viz/stage_strip.h"

#include <algorithm>
#include <regex>

namespace retrieval_viz {

void StripPolicy::reset() { *this = StripPolicy(); }

std::string StripPolicy::onFeedback(const std::string& stage) {
  if (!started_) {
    started_ = true;
    stage_ = stage;
    return "initial";
  }
  const std::string left = stage_;
  stage_ = stage;
  static const std::regex relocation("execute: step ([0-9]+) retreat done");
  std::smatch m;
  if (std::regex_match(stage, m, relocation)) return "relocation_" + std::to_string(std::stoul(m[1]) + 1);
  if (stage == "execute: target retrieve done") {
    retrieved_ = true;
    return "retrieved";
  }
  if (stage == left) return "";
  if (left == "ias" || left == "dias" || left == "sas" || left == "fas") return "after_" + left;
  return "";
}

std::string StripPolicy::onResult(bool success) {
  if (!started_ || retrieved_) return "";
  return success ? "planned" : "failed";
}

Image montage(const std::vector<std::pair<std::string, Image>>& pictures, int columns, int tile_width,
              TextRenderer* text) {
  if (pictures.empty() || columns < 1 || tile_width < 8) return Image();
  const Image& first = pictures.front().second;
  const int tile_height = std::max(1, first.height * tile_width / std::max(1, first.width));
  const int caption = text ? 26 : 0, gap = 6;
  const int cols = std::min<int>(columns, static_cast<int>(pictures.size()));
  const int rows = (static_cast<int>(pictures.size()) + cols - 1) / cols;
  Image canvas(cols * tile_width + (cols + 1) * gap, rows * (tile_height + caption) + (rows + 1) * gap,
               {1.0f, 1.0f, 1.0f, 1.0f});
  for (size_t i = 0; i < pictures.size(); ++i) {
    const int c = static_cast<int>(i) % cols, r = static_cast<int>(i) / cols;
    const int x = gap + c * (tile_width + gap), y = gap + r * (tile_height + caption + gap);
    // A grey frame one pixel outside the tile tells white pictures from the white sheet.
    paste(Image(tile_width + 2, tile_height + 2, {0.75f, 0.75f, 0.75f, 1.0f}), x - 1, y - 1, &canvas);
    paste(resized(pictures[i].second, tile_width, tile_height), x, y, &canvas);
    if (text) {
      std::string name = pictures[i].first;
      std::replace(name.begin(), name.end(), '_', ' ');
      const std::string label = "(" + std::string(1, static_cast<char>('a' + i % 26)) + ") " + name;
      text->draw(label, x + 0.5 * tile_width, y + tile_height + 0.5 * caption, 16, {0.1f, 0.1f, 0.1f, 1.0f}, &canvas);
    }
  }
  return canvas;
}

}  // namespace retrieval_viz
