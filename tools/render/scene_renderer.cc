#include "render/scene_renderer.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mindstep::render {

namespace {

// Colour of a link from its first URDF visual with a material; light grey otherwise.
Eigen::Vector3d link_colour(const robot::RobotModel& robot, const std::string& link_name) {
  const Eigen::Vector3d fallback(0.8, 0.8, 0.8);
  if (!robot.urdf) return fallback;
  const auto link = robot.urdf->getLink(link_name);
  if (!link) return fallback;
  for (const auto& visual : link->visual_array) {
    if (visual && visual->material) {
      const auto& c = visual->material->color;
      return {c.r, c.g, c.b};
    }
  }
  return fallback;
}

// Floor-sized bodies would dominate the framing; furniture is what the robot interacts with.
constexpr double kFurnitureMaxHalfExtent = 2.0;
// The default camera frames at least a sphere of this radius around what it frames, m.
constexpr double kMinFramedRadius = 0.1;

}  // namespace

SceneRenderer::SceneRenderer(const robot::RobotModel& robot, const robot::Scene& scene)
    : tree_(robot) {
  for (robot::CollisionShape& shape : robot::collision_shapes(robot)) {
    if (shape.type == robot::CollisionShape::Type::Mesh) {
      ++skipped_meshes_;
      continue;
    }
    const std::size_t link = tree_.link_index(shape.link);
    const Eigen::Vector3d rgb = link_colour(robot, shape.link);
    shapes_.push_back({link, std::move(shape), rgb});
  }
  for (const robot::SceneBody& body : scene.bodies) {
    scene_mesh_.add_box(body.pose, body.half_extents, body.rgb);
    if (body.half_extents.maxCoeff() <= kFurnitureMaxHalfExtent) {
      TriangleMesh box;
      box.add_box(body.pose, body.half_extents, body.rgb);
      furniture_bounds_.extend(box.bounds());
    }
  }
}

void SceneRenderer::robot_mesh(const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q,
                               TriangleMesh& out) const {
  if (static_cast<std::size_t>(q.size()) != tree_.num_actuated()) {
    throw std::invalid_argument("SceneRenderer::robot_mesh: q has " + std::to_string(q.size()) +
                                " elements, the robot has " + std::to_string(tree_.num_actuated()) +
                                " actuated joints");
  }
  std::vector<Eigen::Isometry3d> poses(tree_.num_links());
  tree_.forward(base_pose, q, poses);
  out.clear();
  for (const Shape& s : shapes_) {
    const Eigen::Isometry3d pose = poses[s.link] * s.shape.origin;
    switch (s.shape.type) {
      case robot::CollisionShape::Type::Box:
        out.add_box(pose, s.shape.half_extents, s.rgb);
        break;
      case robot::CollisionShape::Type::Cylinder:
        out.add_cylinder(pose, s.shape.radius, s.shape.length, s.rgb);
        break;
      case robot::CollisionShape::Type::Sphere:
        out.add_sphere(pose.translation(), s.shape.radius, s.rgb);
        break;
      case robot::CollisionShape::Type::Mesh:
        break;  // filtered out in the constructor
    }
  }
}

CameraConfig SceneRenderer::default_camera(const Eigen::Isometry3d& base_pose,
                                           const Eigen::VectorXd& q, int width, int height,
                                           double fov_y_deg) const {
  TriangleMesh robot;
  robot_mesh(base_pose, q, robot);
  Eigen::AlignedBox3d box = robot.bounds();
  if (box.isEmpty()) {
    // Meshes are not drawn, so a mesh-only robot has no drawn bounds; its link frames still span
    // where it stands.
    std::vector<Eigen::Isometry3d> poses(tree_.num_links());
    tree_.forward(base_pose, q, poses);
    for (const Eigen::Isometry3d& p : poses) box.extend(p.translation());
  }
  if (!furniture_bounds_.isEmpty()) box.extend(furniture_bounds_);
  // A single point (one bare link, nothing else) would put the eye on the target.
  if (0.5 * box.diagonal().norm() < kMinFramedRadius) {
    const Eigen::Vector3d c = box.center();
    box.extend(c + Eigen::Vector3d::Constant(kMinFramedRadius));
    box.extend(c - Eigen::Vector3d::Constant(kMinFramedRadius));
  }
  // Front-right, a little above: the robot faces +x, so this shows its front and what lies ahead.
  return frame_box(box, width, height, fov_y_deg, -60.0, 15.0, 1.05);
}

Image SceneRenderer::render(const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q,
                            const RenderOptions& options) const {
  if (options.supersample < 1 || options.supersample > 4) {
    throw std::invalid_argument("render: supersample must be in 1..4, got " +
                                std::to_string(options.supersample));
  }
  if (options.grid.enabled && !(options.grid.spacing > 0.0 && options.grid.half_size > 0.0)) {
    throw std::invalid_argument("render: grid spacing and half_size must be > 0");
  }
  TriangleMesh robot;
  robot_mesh(base_pose, q, robot);
  CameraConfig config = options.camera ? *options.camera
                                       : default_camera(base_pose, q, options.width, options.height,
                                                        options.fov_y_deg);
  const int k = options.supersample;
  config.width *= k;
  config.height *= k;
  Rasterizer raster{Camera(config)};
  raster.clear(options.background);
  raster.draw(scene_mesh_, options.light);
  raster.draw(robot, options.light);
  if (options.grid.enabled) {
    const GridConfig& g = options.grid;
    const double cx = std::round(base_pose.translation().x() / g.spacing) * g.spacing;
    const double cy = std::round(base_pose.translation().y() / g.spacing) * g.spacing;
    const int n = static_cast<int>(std::floor(g.half_size / g.spacing));
    const double h = n * g.spacing;
    // The bias lifts the grid over the floor it lies on, but not over anything 5 mm above it.
    for (int i = -n; i <= n; ++i) {
      const double o = i * g.spacing;
      raster.draw_line({cx + o, cy - h, g.height}, {cx + o, cy + h, g.height}, g.rgb, k, 0.005);
      raster.draw_line({cx - h, cy + o, g.height}, {cx + h, cy + o, g.height}, g.rgb, k, 0.005);
    }
  }
  TriangleMesh markers;
  for (const SphereMarker& m : options.spheres) markers.add_sphere(m.position, m.radius, m.rgb);
  raster.draw(markers, options.light);
  for (const LineMarker& l : options.lines) raster.draw_line(l.a, l.b, l.rgb, l.width_px * k, 0.0);
  return raster.image().downsample(k);
}

}  // namespace mindstep::render
