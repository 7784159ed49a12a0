#include "render/camera.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mindstep::render {

namespace {
double deg(double d) { return d * std::numbers::pi / 180.0; }
}  // namespace

Camera::Camera(const CameraConfig& config) : config_(config) {
  if (config.width <= 0 || config.height <= 0) {
    throw std::invalid_argument("camera: width and height must be > 0, got " +
                                std::to_string(config.width) + " x " +
                                std::to_string(config.height));
  }
  if (!(config.fov_y_deg > 0.0 && config.fov_y_deg < 180.0)) {
    throw std::invalid_argument("camera: fov_y_deg must be in (0, 180), got " +
                                std::to_string(config.fov_y_deg));
  }
  if (!(config.near > 0.0)) {
    throw std::invalid_argument("camera: near must be > 0, got " + std::to_string(config.near));
  }
  const Eigen::Vector3d view = config.target - config.eye;
  if (!view.allFinite() || view.norm() < 1e-9) {
    throw std::invalid_argument("camera: eye and target must be distinct finite points");
  }
  const Eigen::Vector3d f = view.normalized();
  const Eigen::Vector3d r = f.cross(config.up);
  if (!(r.norm() > 1e-6 * config.up.norm()) || config.up.norm() < 1e-12) {
    throw std::invalid_argument("camera: up must not be zero or parallel to the viewing direction");
  }
  const Eigen::Vector3d right = r.normalized();
  const Eigen::Vector3d up = right.cross(f);
  rotation_.row(0) = right.transpose();
  rotation_.row(1) = up.transpose();
  rotation_.row(2) = f.transpose();
  focal_px_ = 0.5 * config.height / std::tan(0.5 * deg(config.fov_y_deg));
}

CameraConfig frame_box(const Eigen::AlignedBox3d& box, int width, int height, double fov_y_deg,
                       double azimuth_deg, double elevation_deg, double margin) {
  if (box.isEmpty()) throw std::invalid_argument("frame_box: empty box");
  if (!box.min().allFinite() || !box.max().allFinite()) {
    throw std::invalid_argument("frame_box: the box must have finite corners");
  }
  if (!(box.diagonal().norm() > 0.0)) {
    throw std::invalid_argument("frame_box: the box is a single point (nothing to frame)");
  }
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("frame_box: width and height must be > 0");
  if (!(margin >= 1.0)) throw std::invalid_argument("frame_box: margin must be >= 1");
  CameraConfig config;
  config.width = width;
  config.height = height;
  config.fov_y_deg = fov_y_deg;
  config.target = box.center();
  const double radius = 0.5 * box.diagonal().norm();
  const double half_fov_y = 0.5 * deg(fov_y_deg);
  const double half_fov_x = std::atan(std::tan(half_fov_y) * width / height);
  // A sphere of radius R at distance d subtends a half angle asin(R / d).
  const double distance = margin * radius / std::sin(std::min(half_fov_x, half_fov_y));
  const double az = deg(azimuth_deg), el = deg(elevation_deg);
  config.eye =
      config.target + distance * Eigen::Vector3d(std::cos(az) * std::cos(el),
                                                 std::sin(az) * std::cos(el), std::sin(el));
  config.near = std::max(1e-3, 0.01 * distance);
  return config;
}

}  // namespace mindstep::render
