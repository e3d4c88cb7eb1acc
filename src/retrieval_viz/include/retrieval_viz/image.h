// An 8-bit RGBA image (top row first) and what the renderer does with images: PNG files (libpng),
// scaling down, pasting tiles into a montage.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "retrieval_ros/marker_data.h"

namespace retrieval_viz {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes, row by row from the top

  Image() = default;
  Image(int w, int h, const retrieval_ros::Rgba& fill);
  uint8_t* pixel(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  bool empty() const { return width <= 0 || height <= 0; }
};

// 8-bit RGB PNG (the alpha channel is dropped: snapshots are opaque); false with `error` when the
// file cannot be written.
bool writePng(const Image& image, const std::string& path, std::string* error);
// Any PNG libpng reads, as RGBA.
bool readPng(const std::string& path, Image* image, std::string* error);

// Area-averaged to width x height (each output pixel the mean of the input pixels it covers).
Image resized(const Image& image, int width, int height);
// Copies `tile` with its top-left corner at (x, y), clipped to `canvas`.
void paste(const Image& tile, int x, int y, Image* canvas);

}  // namespace retrieval_viz
