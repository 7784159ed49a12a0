#pragma once
// 8-bit RGB image, rows top to bottom, pixels left to right (the layout PNG stores).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace mindstep::render {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

/// Colour in [0, 1] per channel (clamped) -> 8 bit, rounded.
Rgb8 to_rgb8(const Eigen::Vector3d& rgb);

class Image {
 public:
  Image() = default;
  /// Throws std::invalid_argument unless width, height > 0.
  Image(int width, int height, Rgb8 fill = {});

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size_in_pixels() const { return static_cast<std::size_t>(width_) * height_; }
  Rgb8 at(int x, int y) const {
    const std::size_t i = index(x, y);
    return {data_[i], data_[i + 1], data_[i + 2]};
  }
  void set(int x, int y, Rgb8 c) {
    const std::size_t i = index(x, y);
    data_[i] = c.r;
    data_[i + 1] = c.g;
    data_[i + 2] = c.b;
  }
  void fill(Rgb8 c);
  /// Interleaved R, G, B bytes, width * height * 3 of them.
  const std::vector<std::uint8_t>& data() const { return data_; }
  std::vector<std::uint8_t>& data() { return data_; }

  /// Box-filter reduction by an integer factor (anti-aliasing of a supersampled render). Width and
  /// height must be multiples of `factor`; throws std::invalid_argument otherwise.
  Image downsample(int factor) const;
  /// Number of pixels equal to `c` (tests and sanity checks).
  std::size_t count(Rgb8 c) const;

 private:
  std::size_t index(int x, int y) const { return (static_cast<std::size_t>(y) * width_ + x) * 3; }
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> data_;
};

}  // namespace mindstep::render
