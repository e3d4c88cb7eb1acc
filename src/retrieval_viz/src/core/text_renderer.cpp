#include "retrieval_viz/text_renderer.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <vector>

namespace retrieval_viz {

struct TextRenderer::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Face() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

TextRenderer::TextRenderer(const std::string& font_file) : face_(std::make_unique<Face>()) {
  if (FT_Init_FreeType(&face_->library) != 0) {
    error_ = "FreeType does not start";
    face_.reset();
  } else if (FT_New_Face(face_->library, font_file.c_str(), 0, &face_->face) != 0) {
    error_ = "cannot load the font '" + font_file + "'";
    face_.reset();
  }
}

TextRenderer::~TextRenderer() = default;

bool TextRenderer::ok() const { return face_ != nullptr; }

int TextRenderer::width(const std::string& text, int pixels) {
  if (!ok()) return 0;
  FT_Set_Pixel_Sizes(face_->face, 0, static_cast<FT_UInt>(pixels));
  long advance = 0;
  for (unsigned char c : text)
    if (FT_Load_Char(face_->face, c, FT_LOAD_DEFAULT) == 0) advance += face_->face->glyph->advance.x;
  return static_cast<int>(advance >> 6);
}

void TextRenderer::draw(const std::string& text, double x, double y, int pixels, const retrieval_ros::Rgba& colour,
                        Image* image) {
  if (!ok() || text.empty() || pixels < 1) return;
  // Coverage of the whole line first, then a dark rim (coverage grown by one pixel) and the text.
  const int w = width(text, pixels) + 4, h = pixels * 3 / 2 + 4;
  const int baseline = 2 + pixels * 11 / 10;
  std::vector<float> cover(static_cast<size_t>(w) * h, 0.0f);
  int pen = 2;
  for (unsigned char c : text) {
    if (FT_Load_Char(face_->face, c, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = face_->face->glyph;
    for (unsigned r = 0; r < g->bitmap.rows; ++r)
      for (unsigned col = 0; col < g->bitmap.width; ++col) {
        const int px = pen + g->bitmap_left + static_cast<int>(col),
                  py = baseline - g->bitmap_top + static_cast<int>(r);
        if (px >= 0 && py >= 0 && px < w && py < h)
          cover[static_cast<size_t>(py) * w + px] =
              std::max(cover[static_cast<size_t>(py) * w + px], g->bitmap.buffer[r * g->bitmap.pitch + col] / 255.0f);
      }
    pen += static_cast<int>(g->advance.x >> 6);
  }
  const int x0 = static_cast<int>(std::lround(x - 0.5 * w)), y0 = static_cast<int>(std::lround(y - 0.5 * h));
  const float rgb[3] = {colour.r, colour.g, colour.b};
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int ix = x0 + u, iy = y0 + v;
      if (ix < 0 || iy < 0 || ix >= image->width || iy >= image->height) continue;
      float rim = 0.0f;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du)
          if (u + du >= 0 && v + dv >= 0 && u + du < w && v + dv < h)
            rim = std::max(rim, cover[static_cast<size_t>(v + dv) * w + u + du]);
      const float a = cover[static_cast<size_t>(v) * w + u];
      uint8_t* p = image->pixel(ix, iy);
      for (int c = 0; c < 3; ++c) {
        const float dark = p[c] * (1.0f - 0.8f * rim);
        p[c] = static_cast<uint8_t>(std::lround(std::clamp(dark * (1.0f - a) + 255.0f * rgb[c] * a, 0.0f, 255.0f)));
      }
    }
}

}  // namespace retrieval_viz
