#include "render/image.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::render {

Rgb8 to_rgb8(const Eigen::Vector3d& rgb) {
  auto channel = [](double v) {
    return static_cast<std::uint8_t>(
        std::lround(255.0 * std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0)));
  };
  return {channel(rgb.x()), channel(rgb.y()), channel(rgb.z())};
}

Image::Image(int width, int height, Rgb8 fill_colour) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("Image: width and height must be > 0, got " +
                                std::to_string(width) + " x " + std::to_string(height));
  }
  data_.resize(static_cast<std::size_t>(width) * height * 3);
  fill(fill_colour);
}

void Image::fill(Rgb8 c) {
  for (std::size_t i = 0; i < data_.size(); i += 3) {
    data_[i] = c.r;
    data_[i + 1] = c.g;
    data_[i + 2] = c.b;
  }
}

Image Image::downsample(int factor) const {
  if (factor < 1 || width_ % factor != 0 || height_ % factor != 0) {
    throw std::invalid_argument("Image::downsample: factor " + std::to_string(factor) +
                                " does not divide " + std::to_string(width_) + " x " +
                                std::to_string(height_));
  }
  if (factor == 1) return *this;
  Image out(width_ / factor, height_ / factor);
  const int n = factor * factor;
  for (int y = 0; y < out.height_; ++y) {
    for (int x = 0; x < out.width_; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        for (int dx = 0; dx < factor; ++dx) {
          const std::size_t i = index(x * factor + dx, y * factor + dy);
          for (int k = 0; k < 3; ++k) sum[k] += data_[i + k];
        }
      }
      const std::size_t o = out.index(x, y);
      for (int k = 0; k < 3; ++k)
        out.data_[o + k] = static_cast<std::uint8_t>((sum[k] + n / 2) / n);
    }
  }
  return out;
}

std::size_t Image::count(Rgb8 c) const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < data_.size(); i += 3) {
    if (data_[i] == c.r && data_[i + 1] == c.g && data_[i + 2] == c.b) ++n;
  }
  return n;
}

}  // namespace mindstep::render
