#pragma once
// Planar rectangular contact surfaces, on the robot (soles, palms, forearms) or on the scene
// (floor, stair tops, handrail). A contact pairs one robot surface with one scene surface.

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace mindstep::common {
class YamlNode;
}

namespace mindstep::robot {

/// A rectangle attached to a frame (robot link or scene body). The surface frame has its origin at
/// the rectangle centre and its z axis along the outward normal (pointing out of the link/body);
/// the rectangle spans [-half_x, half_x] x [-half_y, half_y] in the surface frame's x-y plane.
struct ContactSurface {
  std::string name;
  std::string frame;                                       ///< robot link name or scene body name
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< surface frame in `frame`
  double half_x = 0.0;                                     ///< m
  double half_y = 0.0;                                     ///< m
  double friction = 0.0;  ///< Coulomb coefficient; set on scene surfaces (robot side: 0)

  /// The four corners in `frame` coordinates (m), counter-clockwise seen from outside.
  std::array<Eigen::Vector3d, 4> corners_in_frame() const;
  /// Outward normal in `frame` coordinates.
  Eigen::Vector3d normal_in_frame() const { return pose.linear().col(2); }
};

/// Reads one surface map {name, <frame_key>, pose, half_x, half_y[, friction]}. `frame_key` is
/// "link" for robot surfaces and "body" for scene surfaces; friction is accepted (and required)
/// only when `with_friction`. Throws naming the file and the element.
ContactSurface read_surface(const common::YamlNode& node, const char* frame_key,
                            bool with_friction);

/// Reads a robot surface file: a map with the single key `surfaces`, a list of robot surfaces
/// (frame key `link`). Link names are checked by the robot loader, not here.
std::vector<ContactSurface> load_robot_surfaces(const std::filesystem::path& file);

/// Finds a surface by name; nullptr when absent.
const ContactSurface* find_surface(const std::vector<ContactSurface>& surfaces,
                                   const std::string& name);

}  // namespace mindstep::robot
