#include "retrieval_viz/image.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

namespace retrieval_viz {

namespace {

uint8_t byte(float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};

}  // namespace

Image::Image(int w, int h, const retrieval_ros::Rgba& fill)
    : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4) {
  const uint8_t px[4] = {byte(fill.r), byte(fill.g), byte(fill.b), byte(fill.a)};
  for (size_t i = 0; i < rgba.size(); i += 4) std::memcpy(&rgba[i], px, 4);
}

bool writePng(const Image& image, const std::string& path, std::string* error) {
  if (image.empty()) {
    *error = "empty image";
    return false;
  }
  std::unique_ptr<FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) {
    *error = "cannot open " + path + " for writing: " + std::strerror(errno);
    return false;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    *error = "libpng could not start";
    return false;
  }
  std::vector<uint8_t> row(static_cast<size_t>(image.width) * 3);
  if (setjmp(png_jmpbuf(png))) {  // libpng reports errors by longjmp
    png_destroy_write_struct(&png, &info);
    *error = "libpng failed writing " + path;
    return false;
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    const uint8_t* src = image.pixel(0, y);
    for (int x = 0; x < image.width; ++x) std::memcpy(&row[x * 3], src + x * 4, 3);
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) {
    *error = "writing " + path + " failed: " + std::strerror(errno);
    return false;
  }
  return true;
}

bool readPng(const std::string& path, Image* image, std::string* error) {
  png_image img;
  std::memset(&img, 0, sizeof(img));
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    *error = "cannot read " + path + ": " + img.message;
    return false;
  }
  img.format = PNG_FORMAT_RGBA;
  Image out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgba.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgba.data(), 0, nullptr)) {
    *error = "cannot decode " + path + ": " + img.message;
    png_image_free(&img);
    return false;
  }
  *image = std::move(out);
  return true;
}

Image resized(const Image& in, int width, int height) {
  Image out(width, height, {0, 0, 0, 1});
  const double sx = static_cast<double>(in.width) / width, sy = static_cast<double>(in.height) / height;
  for (int y = 0; y < height; ++y) {
    const double y0 = y * sy, y1 = (y + 1) * sy;
    for (int x = 0; x < width; ++x) {
      const double x0 = x * sx, x1 = (x + 1) * sx;
      double sum[4] = {0, 0, 0, 0}, area = 0.0;
      for (int v = static_cast<int>(y0); v < std::min(in.height, static_cast<int>(std::ceil(y1))); ++v) {
        const double wy = std::min(y1, v + 1.0) - std::max(y0, static_cast<double>(v));
        for (int u = static_cast<int>(x0); u < std::min(in.width, static_cast<int>(std::ceil(x1))); ++u) {
          const double w = wy * (std::min(x1, u + 1.0) - std::max(x0, static_cast<double>(u)));
          const uint8_t* p = in.pixel(u, v);
          for (int c = 0; c < 4; ++c) sum[c] += w * p[c];
          area += w;
        }
      }
      uint8_t* q = out.pixel(x, y);
      for (int c = 0; c < 4; ++c) q[c] = static_cast<uint8_t>(std::lround(area > 0 ? sum[c] / area : 0.0));
    }
  }
  return out;
}

void paste(const Image& tile, int x, int y, Image* canvas) {
  for (int v = std::max(0, -y); v < tile.height && y + v < canvas->height; ++v) {
    const int u0 = std::max(0, -x), u1 = std::min(tile.width, canvas->width - x);
    if (u1 > u0) std::memcpy(canvas->pixel(x + u0, y + v), tile.pixel(u0, v), static_cast<size_t>(u1 - u0) * 4);
  }
}

}  // namespace retrieval_viz
