#pragma once
// PNG files (libpng): 8-bit RGB, no display involved.

#include <filesystem>

#include "render/image.h"

namespace mindstep::render {

/// Writes `image` as an 8-bit RGB PNG. Throws std::runtime_error naming the file and libpng's
/// message when it cannot be written.
void write_png(const std::filesystem::path& file, const Image& image);

/// Reads any PNG libpng understands, converted to 8-bit RGB (alpha composited on black). Throws
/// std::runtime_error naming the file on failure.
Image read_png(const std::filesystem::path& file);

}  // namespace mindstep::render
