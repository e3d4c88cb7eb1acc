// Labels drawn into a finished picture with FreeType from a TrueType file (Debian's DejaVu by
// default): light text with a dark rim, readable on any background.
#pragma once

#include <memory>
#include <string>

#include "retrieval_viz/image.h"

namespace retrieval_viz {

class TextRenderer {
 public:
  // ok() tells whether the font loaded; error() says why not.
  explicit TextRenderer(const std::string& font_file);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  bool ok() const;
  const std::string& error() const { return error_; }
  // Width in pixels of `text` at `pixels` letter height.
  int width(const std::string& text, int pixels);
  // Draws `text` centred on (x, y), `pixels` high; clipped to the image.
  void draw(const std::string& text, double x, double y, int pixels, const retrieval_ros::Rgba& colour, Image* image);

 private:
  struct Face;
  std::unique_ptr<Face> face_;
  std::string error_;
};

}  // namespace retrieval_viz
