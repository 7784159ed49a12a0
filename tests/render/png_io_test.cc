// PNG round trip, checked with libpng's low-level reader independently of read_png().

#include "render/png_io.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace mindstep::render {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "mindstep_render_png_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

Image pattern(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.set(x, y,
                {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 13),
                 static_cast<std::uint8_t>((x + y) % 256)});
    }
  }
  return image;
}

TEST(PngIo, HeaderReadByLibpngHasTheRightSizeAndFormat) {
  const auto file = temp_file("header.png");
  write_png(file, pattern(123, 45));
  FILE* fp = std::fopen(file.c_str(), "rb");
  ASSERT_NE(fp, nullptr);
  png_byte signature[8];
  ASSERT_EQ(std::fread(signature, 1, 8, fp), 8u);
  ASSERT_EQ(png_sig_cmp(signature, 0, 8), 0) << "not a PNG signature";
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  ASSERT_NE(info, nullptr);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(fp);
    FAIL() << "libpng failed to read the header";
  }
  png_init_io(png, fp);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  EXPECT_EQ(png_get_image_width(png, info), 123u);
  EXPECT_EQ(png_get_image_height(png, info), 45u);
  EXPECT_EQ(png_get_bit_depth(png, info), 8);
  EXPECT_EQ(png_get_color_type(png, info), PNG_COLOR_TYPE_RGB);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(fp);
}

TEST(PngIo, PixelsRoundTrip) {
  const auto file = temp_file("roundtrip.png");
  const Image image = pattern(64, 32);
  write_png(file, image);
  const Image back = read_png(file);
  ASSERT_EQ(back.width(), 64);
  ASSERT_EQ(back.height(), 32);
  EXPECT_EQ(back.data(), image.data());
}

TEST(PngIo, ErrorsNameTheFile) {
  const std::filesystem::path missing_dir = temp_file("no_such_dir") / "x.png";
  try {
    write_png(missing_dir, pattern(4, 4));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing_dir.string()), std::string::npos) << e.what();
  }
  const auto not_png = temp_file("not_a.png");
  {
    FILE* fp = std::fopen(not_png.c_str(), "wb");
    ASSERT_NE(fp, nullptr);
    std::fputs("this is text", fp);
    std::fclose(fp);
  }
  try {
    read_png(not_png);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(not_png.string()), std::string::npos) << e.what();
  }
}

TEST(Image, DownsampleAveragesBlocks) {
  Image image(4, 2, {0, 0, 0});
  image.set(0, 0, {255, 100, 0});
  image.set(1, 1, {255, 100, 40});
  const Image small = image.downsample(2);
  ASSERT_EQ(small.width(), 2);
  ASSERT_EQ(small.height(), 1);
  EXPECT_EQ(small.at(0, 0), (Rgb8{128, 50, 10}));
  EXPECT_EQ(small.at(1, 0), (Rgb8{0, 0, 0}));
  EXPECT_THROW(image.downsample(3), std::invalid_argument);
}

}  // namespace
}  // namespace mindstep::render
