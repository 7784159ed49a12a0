#pragma once
// Flat-coloured triangle soup built from the primitives the robot and scene files use (boxes,
// cylinders, spheres). Triangles are wound counter-clockwise seen from outside, so face normals
// point out of the solid.

#include <Eigen/Geometry>
#include <vector>

namespace mindstep::render {

struct Triangle {
  Eigen::Vector3d a, b, c;  ///< vertices, m, in the frame of the mesh (world for rendering)
  Eigen::Vector3d rgb;      ///< colour, each channel in [0, 1]
};

class TriangleMesh {
 public:
  const std::vector<Triangle>& triangles() const { return triangles_; }
  std::size_t size() const { return triangles_.size(); }
  void clear() { triangles_.clear(); }
  void reserve(std::size_t n) { triangles_.reserve(n); }

  void add_triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    const Eigen::Vector3d& rgb);
  /// Box of half extents `half` (m, > 0) centred at the origin of `pose` (box frame -> mesh frame):
  /// 12 triangles. Throws std::invalid_argument on a non-positive half extent.
  void add_box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half,
               const Eigen::Vector3d& rgb);
  /// Closed cylinder along the z axis of `pose`, centred at its origin (radius, length in m, > 0),
  /// with `segments` (>= 3) facets around.
  void add_cylinder(const Eigen::Isometry3d& pose, double radius, double length,
                    const Eigen::Vector3d& rgb, int segments = 24);
  /// UV sphere centred at `center` (m) with `segments` (>= 3) longitudes and segments/2 latitudes.
  void add_sphere(const Eigen::Vector3d& center, double radius, const Eigen::Vector3d& rgb,
                  int segments = 20);
  void append(const TriangleMesh& other);

  /// Axis-aligned bounds of all vertices (empty box when the mesh is empty).
  Eigen::AlignedBox3d bounds() const;
  /// Sum of the triangle areas, m^2 (for tests: closed primitives have analytic surface areas).
  double surface_area() const;
  /// Volume enclosed by a closed, outward-wound mesh (divergence theorem), m^3.
  double signed_volume() const;

 private:
  std::vector<Triangle> triangles_;
};

}  // namespace mindstep::render
