// PNG files, scaling and the montage of a strip.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "retrieval_viz/stage_strip.h"

using namespace retrieval_viz;

namespace {

std::string tempDir() {
  const std::string dir =
      std::filesystem::temp_directory_path() / ("retrieval_viz_test_image_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

Image gradient(int w, int h) {
  Image img(w, h, {0, 0, 0, 1});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<uint8_t>(x);
      p[1] = static_cast<uint8_t>(y);
      p[2] = static_cast<uint8_t>((x * y) % 256);
    }
  return img;
}

}  // namespace

TEST(Png, WrittenAndReadBackPixelForPixel) {
  const Image img = gradient(200, 90);
  const std::string path = tempDir() + "/gradient.png";
  std::string error;
  ASSERT_TRUE(writePng(img, path, &error)) << error;
  Image back;
  ASSERT_TRUE(readPng(path, &back, &error)) << error;
  ASSERT_EQ(back.width, 200);
  ASSERT_EQ(back.height, 90);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_FALSE(writePng(img, "/no/such/folder/x.png", &error));
  EXPECT_NE(error.find("/no/such/folder"), std::string::npos);
  EXPECT_FALSE(writePng(Image(), path, &error));
  EXPECT_FALSE(readPng(tempDir() + "/missing.png", &back, &error));
}

TEST(Png, ScalingAveragesAreas) {
  Image img(4, 2, {0, 0, 0, 1});
  for (int y = 0; y < 2; ++y)
    for (int x = 2; x < 4; ++x) img.pixel(x, y)[0] = 200;  // right half red
  const Image half = resized(img, 2, 1);
  EXPECT_EQ(half.pixel(0, 0)[0], 0);
  EXPECT_EQ(half.pixel(1, 0)[0], 200);
  const Image one = resized(img, 1, 1);
  EXPECT_EQ(one.pixel(0, 0)[0], 100);
  Image canvas(3, 3, {1, 1, 1, 1});
  paste(Image(2, 2, {0, 0, 0, 1}), 2, 2, &canvas);  // clipped to one pixel
  EXPECT_EQ(canvas.pixel(2, 2)[0], 0);
  EXPECT_EQ(canvas.pixel(1, 1)[0], 255);
}

TEST(Montage, TilesInRowsWithCaptions) {
  std::vector<std::pair<std::string, Image>> pictures;
  for (const char* name : {"initial", "after_ias", "after_sas", "after_fas", "relocation_1"})
    pictures.emplace_back(name, gradient(320, 180));
  TextRenderer text("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  ASSERT_TRUE(text.ok()) << text.error();
  const Image sheet = montage(pictures, 4, 160, &text);
  // 4 columns of 160 px and 5 gaps; 2 rows of 90 px pictures with 26 px captions and 3 gaps.
  EXPECT_EQ(sheet.width, 4 * 160 + 5 * 6);
  EXPECT_EQ(sheet.height, 2 * (90 + 26) + 3 * 6);
  // Caption ink under the first tile, none under the empty fifth slot of the second row.
  auto ink = [&](int x0, int y0) {
    size_t n = 0;
    for (int y = y0; y < y0 + 26; ++y)
      for (int x = x0; x < x0 + 160; ++x) n += sheet.pixel(x, y)[0] < 128;
    return n;
  };
  EXPECT_GT(ink(6, 6 + 90), 20u);
  EXPECT_EQ(ink(6 + 3 * 166, 6 + 116 + 6 + 90), 0u);
  EXPECT_TRUE(montage({}, 4, 160, &text).empty());
}
