#pragma once
// Pinhole perspective camera. World frame: z up. Camera frame: x right, y up in the image,
// z forward along the viewing direction (depth, m). Pixel (0, 0) is the top-left corner of the
// image; pixel (i, j) covers [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5).

#include <Eigen/Geometry>

namespace mindstep::render {

struct CameraConfig {
  Eigen::Vector3d eye{2.5, -2.5, 1.5};    ///< camera centre in world, m
  Eigen::Vector3d target{0.3, 0.0, 0.6};  ///< point imaged at the image centre, m
  Eigen::Vector3d up{0.0, 0.0, 1.0};      ///< world direction that appears upward
  double fov_y_deg = 40.0;                ///< vertical field of view, degrees in (0, 180)
  int width = 800;                        ///< pixels, > 0
  int height = 600;                       ///< pixels, > 0
  double near = 0.05;                     ///< near clipping distance, m, > 0
};

class Camera {
 public:
  /// Throws std::invalid_argument naming the field on a bad configuration (eye == target, up
  /// parallel to the viewing direction, fov or size out of range).
  explicit Camera(const CameraConfig& config);

  const CameraConfig& config() const { return config_; }
  int width() const { return config_.width; }
  int height() const { return config_.height; }
  double near() const { return config_.near; }
  /// Focal length in pixels: (height / 2) / tan(fov_y / 2).
  double focal_px() const { return focal_px_; }

  /// World point -> camera frame (m).
  Eigen::Vector3d to_camera(const Eigen::Vector3d& world) const {
    return rotation_ * (world - config_.eye);
  }
  /// Camera-frame point with z > 0 -> image position (pixels, continuous coordinates).
  Eigen::Vector2d project_camera(const Eigen::Vector3d& c) const {
    return {0.5 * config_.width + focal_px_ * c.x() / c.z(),
            0.5 * config_.height - focal_px_ * c.y() / c.z()};
  }
  /// Camera-to-world direction of the viewing axis (unit).
  Eigen::Vector3d forward() const { return rotation_.row(2).transpose(); }

 private:
  CameraConfig config_;
  Eigen::Matrix3d rotation_;  // rows: right, up, forward (world -> camera)
  double focal_px_ = 0.0;
};

/// A camera looking at the centre of `box` from the direction given by azimuth (deg, about world
/// z from +x) and elevation (deg above the horizontal), far enough that the box's bounding sphere
/// fits in both the vertical and horizontal field of view with `margin` (>= 1) to spare. Throws
/// std::invalid_argument on an empty, non-finite or single-point box.
CameraConfig frame_box(const Eigen::AlignedBox3d& box, int width, int height, double fov_y_deg,
                       double azimuth_deg, double elevation_deg, double margin = 1.05);

}  // namespace mindstep::render
