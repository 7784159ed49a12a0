#include "render/png_io.h"

#include <png.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace mindstep::render {

void write_png(const std::filesystem::path& file, const Image& image) {
  if (image.width() <= 0 || image.height() <= 0) {
    throw std::runtime_error(file.string() + ": cannot write an empty image");
  }
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width());
  png.height = static_cast<png_uint_32>(image.height());
  png.format = PNG_FORMAT_RGB;
  const int ok = png_image_write_to_file(&png, file.c_str(), 0, image.data().data(),
                                         image.width() * 3, nullptr);
  const std::string message = png.message;
  png_image_free(&png);
  if (!ok) throw std::runtime_error(file.string() + ": cannot write PNG: " + message);
}

Image read_png(const std::filesystem::path& file) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, file.c_str())) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error(file.string() + ": cannot read PNG: " + message);
  }
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.data().data(),
                             static_cast<png_int_32>(png.width * 3), nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw std::runtime_error(file.string() + ": cannot decode PNG: " + message);
  }
  return image;
}

}  // namespace mindstep::render
