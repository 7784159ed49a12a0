#pragma once
// Z-buffered software rasterizer: opaque flat-shaded triangles (Lambert, one directional light
// plus ambient) and depth-tested lines, through a pinhole Camera. Triangles are two-sided (lit on
// the face turned to the camera), clipped against the near plane; depth is interpolated
// perspective-correctly as 1/z.

#include <Eigen/Geometry>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/triangle_mesh.h"

namespace mindstep::render {

struct Light {
  Eigen::Vector3d direction{-0.35, 0.45,
                            -1.0};  ///< direction the light travels, world (normalized on use)
  double ambient = 0.35;            ///< intensity on faces turned away from the light
  double diffuse = 0.65;            ///< added intensity at normal incidence
};

class Rasterizer {
 public:
  /// Allocates colour and depth buffers of the camera's size.
  explicit Rasterizer(const Camera& camera);

  const Camera& camera() const { return camera_; }
  /// Fills the image with `background` (rgb in [0, 1]) and resets the depth buffer.
  void clear(const Eigen::Vector3d& background);
  /// Draws every triangle. No allocation.
  void draw(const TriangleMesh& mesh, const Light& light);
  void draw_triangle(const Triangle& triangle, const Light& light);
  /// Unlit line from a to b (world, m), `width_px` pixels wide, depth-tested against what is
  /// already drawn; `depth_bias` (m) pulls it toward the camera so lines lying on a surface (a
  /// ground grid) are not hidden by that surface.
  void draw_line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& rgb,
                 double width_px = 1.0, double depth_bias = 0.0);

  const Image& image() const { return image_; }
  /// Camera depth (m, along the viewing axis) of what pixel (x, y) shows; +inf where nothing was
  /// drawn.
  double depth_at(int x, int y) const;

 private:
  void fill_screen_triangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                            const Eigen::Vector3d& p2, Rgb8 colour);
  void plot(int x, int y, double inv_z, Rgb8 colour);

  Camera camera_;
  Image image_;
  std::vector<float> inv_depth_;  // 1 / camera depth; 0 = empty (infinitely far)
};

}  // namespace mindstep::render
