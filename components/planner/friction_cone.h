#pragma once
// Linearized Coulomb friction cones: the inscribed pyramid whose four edges lie on the cone, so a
// force that is a nonnegative combination of the edges never violates the true cone.

#include <Eigen/Geometry>
#include <array>

namespace mindstep::planner {

/// Unit edge vectors (world frame) of the 4-sided pyramid inscribed in the friction cone of a scene
/// surface with world pose `scene_surface_in_world` (z = outward normal) and Coulomb coefficient
/// `mu`: normalize(n ± mu t_x), normalize(n ± mu t_y). Throws std::invalid_argument if mu <= 0.
std::array<Eigen::Vector3d, 4> friction_pyramid(const Eigen::Isometry3d& scene_surface_in_world,
                                                double mu);

/// How far a force (N, world) exerted by the scene on the robot lies outside the true cone of
/// normal `normal` (unit, world) and coefficient `mu`: max(|f_t| - mu f_n, -f_n, 0), in N.
double friction_cone_violation(const Eigen::Vector3d& force, const Eigen::Vector3d& normal,
                               double mu);

}  // namespace mindstep::planner
