#include "render/triangle_mesh.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mindstep::render {

void TriangleMesh::add_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c, const Eigen::Vector3d& rgb) {
  triangles_.push_back({a, b, c, rgb});
}

void TriangleMesh::add_box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half,
                           const Eigen::Vector3d& rgb) {
  if (!(half.minCoeff() > 0.0)) {
    throw std::invalid_argument("TriangleMesh::add_box: half extents must be > 0, got [" +
                                std::to_string(half.x()) + ", " + std::to_string(half.y()) + ", " +
                                std::to_string(half.z()) + "]");
  }
  // Corner i has sign (+/-) on axis k given by bit k of i.
  Eigen::Vector3d corner[8];
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                (i & 4) ? half.z() : -half.z());
    corner[i] = pose * local;
  }
  // Each face as a quad, counter-clockwise seen from outside.
  static constexpr int kFaces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                                       {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
  for (const auto& f : kFaces) {
    add_triangle(corner[f[0]], corner[f[1]], corner[f[2]], rgb);
    add_triangle(corner[f[0]], corner[f[2]], corner[f[3]], rgb);
  }
}

void TriangleMesh::add_cylinder(const Eigen::Isometry3d& pose, double radius, double length,
                                const Eigen::Vector3d& rgb, int segments) {
  if (!(radius > 0.0) || !(length > 0.0) || segments < 3) {
    throw std::invalid_argument(
        "TriangleMesh::add_cylinder: need radius > 0, length > 0, segments >= 3; got " +
        std::to_string(radius) + ", " + std::to_string(length) + ", " + std::to_string(segments));
  }
  const double h = 0.5 * length;
  const Eigen::Vector3d top = pose * Eigen::Vector3d(0, 0, h);
  const Eigen::Vector3d bottom = pose * Eigen::Vector3d(0, 0, -h);
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    const Eigen::Vector3d p0t =
        pose * Eigen::Vector3d(radius * std::cos(a0), radius * std::sin(a0), h);
    const Eigen::Vector3d p1t =
        pose * Eigen::Vector3d(radius * std::cos(a1), radius * std::sin(a1), h);
    const Eigen::Vector3d p0b =
        pose * Eigen::Vector3d(radius * std::cos(a0), radius * std::sin(a0), -h);
    const Eigen::Vector3d p1b =
        pose * Eigen::Vector3d(radius * std::cos(a1), radius * std::sin(a1), -h);
    add_triangle(top, p0t, p1t, rgb);
    add_triangle(bottom, p1b, p0b, rgb);
    add_triangle(p0b, p1b, p1t, rgb);
    add_triangle(p0b, p1t, p0t, rgb);
  }
}

void TriangleMesh::add_sphere(const Eigen::Vector3d& center, double radius,
                              const Eigen::Vector3d& rgb, int segments) {
  if (!(radius > 0.0) || segments < 3) {
    throw std::invalid_argument(
        "TriangleMesh::add_sphere: need radius > 0 and segments >= 3; got " +
        std::to_string(radius) + ", " + std::to_string(segments));
  }
  const int rings = std::max(2, segments / 2);
  auto point = [&](int ring, int seg) {
    const double theta = std::numbers::pi * ring / rings;  // from +z down
    const double phi = 2.0 * std::numbers::pi * seg / segments;
    return Eigen::Vector3d(center + radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                             std::sin(theta) * std::sin(phi),
                                                             std::cos(theta)));
  };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const Eigen::Vector3d p00 = point(r, s), p01 = point(r, s + 1);
      const Eigen::Vector3d p10 = point(r + 1, s), p11 = point(r + 1, s + 1);
      if (r > 0) add_triangle(p00, p10, p01, rgb);          // the pole ring has no upper triangle
      if (r < rings - 1) add_triangle(p01, p10, p11, rgb);  // nor the bottom ring a lower one
    }
  }
}

void TriangleMesh::append(const TriangleMesh& other) {
  triangles_.insert(triangles_.end(), other.triangles_.begin(), other.triangles_.end());
}

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const Triangle& t : triangles_) {
    box.extend(t.a);
    box.extend(t.b);
    box.extend(t.c);
  }
  return box;
}

double TriangleMesh::surface_area() const {
  double area = 0.0;
  for (const Triangle& t : triangles_) area += 0.5 * (t.b - t.a).cross(t.c - t.a).norm();
  return area;
}

double TriangleMesh::signed_volume() const {
  double volume = 0.0;
  for (const Triangle& t : triangles_) volume += t.a.dot(t.b.cross(t.c)) / 6.0;
  return volume;
}

}  // namespace mindstep::render
