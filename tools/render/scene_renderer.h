#pragma once
// The robot in its scene as an image: the robot's collision primitives posed by forward
// kinematics (coloured by the URDF visual materials of their links), the scene's boxes in their
// colours, an optional ground grid and markers (spheres at points, e.g. a way-point; lines, e.g.
// the edges of a threshold plane). Everything comes from the same model and scene files the other
// components load.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/rasterizer.h"
#include "render/triangle_mesh.h"
#include "robot/collision_geometry.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::render {

/// A sphere drawn at a world point.
struct SphereMarker {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world, m
  double radius = 0.03;                                ///< m
  Eigen::Vector3d rgb{0.9, 0.1, 0.1};
};

/// A line segment drawn between two world points (unlit, depth-tested).
struct LineMarker {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  ///< world, m
  Eigen::Vector3d rgb{0.1, 0.3, 0.9};
  double width_px = 2.0;  ///< in output pixels
};

struct GridConfig {
  bool enabled = true;
  double height = 0.0;     ///< z of the grid plane (the floor top), m
  double spacing = 0.25;   ///< m, > 0
  double half_size = 2.0;  ///< the grid spans +-half_size around the robot base (x, y), m
  Eigen::Vector3d rgb{0.35, 0.35, 0.35};
};

struct RenderOptions {
  /// Camera; when absent, default_camera() frames the robot and the scene's furniture using
  /// width, height and fov_y_deg below.
  std::optional<CameraConfig> camera;
  int width = 800;          ///< output pixels (ignored when `camera` is given)
  int height = 600;         ///< output pixels (ignored when `camera` is given)
  double fov_y_deg = 40.0;  ///< degrees (ignored when `camera` is given)
  /// Anti-aliasing: the image is rendered `supersample` times larger in each direction and
  /// box-filtered down (1 = off; 1..4).
  int supersample = 2;
  Light light;
  Eigen::Vector3d background{0.86, 0.90, 0.95};
  GridConfig grid;
  std::vector<SphereMarker> spheres;
  std::vector<LineMarker> lines;
};

class SceneRenderer {
 public:
  /// Builds the scene mesh and the robot's shape list once. Mesh collision shapes cannot be
  /// drawn (no mesh loader); they are skipped and counted in skipped_mesh_shapes().
  SceneRenderer(const robot::RobotModel& robot, const robot::Scene& scene);

  const robot::KinematicTree& tree() const { return tree_; }
  const TriangleMesh& scene_mesh() const { return scene_mesh_; }
  std::size_t skipped_mesh_shapes() const { return skipped_meshes_; }

  /// Robot triangles in world for a root-link pose (root link -> world) and actuated joint vector
  /// (rad, model order). Throws std::invalid_argument when q has the wrong size (both sizes named).
  /// Clears `out` first.
  void robot_mesh(const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q,
                  TriangleMesh& out) const;

  /// A camera framing the robot at this state together with the scene bodies that are not
  /// floor-sized (largest half extent <= 2 m), seen from the front-right and slightly above. A
  /// robot drawn by no primitive (meshes only) is framed by its link frames; at least a 0.1-m
  /// sphere about the centre is framed.
  CameraConfig default_camera(const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q,
                              int width, int height, double fov_y_deg) const;

  /// Renders the robot at the state. Throws std::invalid_argument on bad options or q size.
  Image render(const Eigen::Isometry3d& base_pose, const Eigen::VectorXd& q,
               const RenderOptions& options) const;

 private:
  struct Shape {
    std::size_t link;
    robot::CollisionShape shape;
    Eigen::Vector3d rgb;
  };
  robot::KinematicTree tree_;
  std::vector<Shape> shapes_;
  std::size_t skipped_meshes_ = 0;
  TriangleMesh scene_mesh_;
  Eigen::AlignedBox3d furniture_bounds_;  // empty when the scene is only floor
};

}  // namespace mindstep::render
