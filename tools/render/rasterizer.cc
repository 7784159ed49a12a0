#include "render/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mindstep::render {

Rasterizer::Rasterizer(const Camera& camera)
    : camera_(camera),
      image_(camera.width(), camera.height()),
      inv_depth_(static_cast<std::size_t>(camera.width()) * camera.height(), 0.0f) {}

void Rasterizer::clear(const Eigen::Vector3d& background) {
  image_.fill(to_rgb8(background));
  std::fill(inv_depth_.begin(), inv_depth_.end(), 0.0f);
}

double Rasterizer::depth_at(int x, int y) const {
  const float w = inv_depth_[static_cast<std::size_t>(y) * camera_.width() + x];
  return w > 0.0f ? 1.0 / w : std::numeric_limits<double>::infinity();
}

void Rasterizer::draw(const TriangleMesh& mesh, const Light& light) {
  for (const Triangle& t : mesh.triangles()) draw_triangle(t, light);
}

void Rasterizer::draw_triangle(const Triangle& triangle, const Light& light) {
  Eigen::Vector3d normal = (triangle.b - triangle.a).cross(triangle.c - triangle.a);
  const double n = normal.norm();
  if (!(n > 0.0)) return;  // degenerate
  normal /= n;
  if (normal.dot(camera_.config().eye - triangle.a) < 0.0) normal = -normal;
  const double lambert = std::max(0.0, -normal.dot(light.direction.normalized()));
  const Rgb8 colour = to_rgb8(triangle.rgb * (light.ambient + light.diffuse * lambert));

  // Sutherland-Hodgman against the near plane z = near: a triangle becomes at most a quad.
  const double near = camera_.near();
  const Eigen::Vector3d in[3] = {camera_.to_camera(triangle.a), camera_.to_camera(triangle.b),
                                 camera_.to_camera(triangle.c)};
  Eigen::Vector3d clipped[4];
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& p = in[i];
    const Eigen::Vector3d& q = in[(i + 1) % 3];
    const bool p_in = p.z() >= near, q_in = q.z() >= near;
    if (p_in) clipped[count++] = p;
    if (p_in != q_in) clipped[count++] = p + (q - p) * ((near - p.z()) / (q.z() - p.z()));
  }
  if (count < 3) return;
  // Screen x, y and 1/z (affine in screen space, so it interpolates linearly).
  Eigen::Vector3d screen[4];
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector2d s = camera_.project_camera(clipped[i]);
    screen[i] = {s.x(), s.y(), 1.0 / clipped[i].z()};
  }
  for (int i = 1; i + 1 < count; ++i)
    fill_screen_triangle(screen[0], screen[i], screen[i + 1], colour);
}

void Rasterizer::fill_screen_triangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                      const Eigen::Vector3d& p2, Rgb8 colour) {
  auto edge = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, double x, double y) {
    return (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
  };
  const double area = edge(p0, p1, p2.x(), p2.y());
  if (std::abs(area) < 1e-12) return;
  const int w = camera_.width(), h = camera_.height();
  // Pixels whose centres (x + 0.5, y + 0.5) may lie inside the triangle.
  const double min_x = std::min({p0.x(), p1.x(), p2.x()}),
               max_x = std::max({p0.x(), p1.x(), p2.x()});
  const double min_y = std::min({p0.y(), p1.y(), p2.y()}),
               max_y = std::max({p0.y(), p1.y(), p2.y()});
  const int x0 = std::max(0, static_cast<int>(std::ceil(std::max(min_x, -1.0) - 0.5)));
  const int x1 = std::min(w - 1, static_cast<int>(std::floor(std::min(max_x, w + 1.0) - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(std::max(min_y, -1.0) - 0.5)));
  const int y1 = std::min(h - 1, static_cast<int>(std::floor(std::min(max_y, h + 1.0) - 0.5)));
  const double inv_area = 1.0 / area;
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      const double b0 = edge(p1, p2, px, py) * inv_area;
      const double b1 = edge(p2, p0, px, py) * inv_area;
      const double b2 = 1.0 - b0 - b1;
      if (b0 < 0.0 || b1 < 0.0 || b2 < 0.0) continue;
      plot(x, y, b0 * p0.z() + b1 * p1.z() + b2 * p2.z(), colour);
    }
  }
}

void Rasterizer::plot(int x, int y, double inv_z, Rgb8 colour) {
  float& stored = inv_depth_[static_cast<std::size_t>(y) * camera_.width() + x];
  if (static_cast<float>(inv_z) > stored) {
    stored = static_cast<float>(inv_z);
    image_.set(x, y, colour);
  }
}

void Rasterizer::draw_line(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& rgb, double width_px, double depth_bias) {
  const double near = camera_.near();
  Eigen::Vector3d p = camera_.to_camera(a), q = camera_.to_camera(b);
  if (p.z() < near && q.z() < near) return;
  if (p.z() < near) p = p + (q - p) * ((near - p.z()) / (q.z() - p.z()));
  if (q.z() < near) q = q + (p - q) * ((near - q.z()) / (p.z() - q.z()));
  const Eigen::Vector2d sp = camera_.project_camera(p), sq = camera_.project_camera(q);
  // Liang-Barsky clip of the screen segment to the image (with a margin for the line width);
  // 1/z is affine along the screen segment, so clipping in t keeps the depth interpolation exact.
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = sq - sp;
  const double margin = width_px + 2.0;
  const double lo[2] = {-margin, -margin};
  const double hi[2] = {camera_.width() + margin, camera_.height() + margin};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (sp[k] < lo[k] || sp[k] > hi[k]) return;
      continue;
    }
    double ta = (lo[k] - sp[k]) / d[k], tb = (hi[k] - sp[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return;
  const int steps = std::max(1, static_cast<int>(std::ceil(d.norm() * (t1 - t0))));
  const Rgb8 colour = to_rgb8(rgb);
  const int half = std::max(0, static_cast<int>(std::lround(0.5 * (width_px - 1.0))));
  const double wp = 1.0 / p.z(), wq = 1.0 / q.z();
  for (int i = 0; i <= steps; ++i) {
    const double t = t0 + (t1 - t0) * i / steps;
    const Eigen::Vector2d s = sp + t * (sq - sp);
    const double z = 1.0 / (wp + t * (wq - wp));
    const double inv_z = 1.0 / std::max(z - depth_bias, 0.5 * near);
    const int cx = static_cast<int>(std::floor(s.x())), cy = static_cast<int>(std::floor(s.y()));
    for (int y = cy - half; y <= cy + half; ++y) {
      if (y < 0 || y >= camera_.height()) continue;
      for (int x = cx - half; x <= cx + half; ++x) {
        if (x >= 0 && x < camera_.width()) plot(x, y, inv_z, colour);
      }
    }
  }
}

}  // namespace mindstep::render
