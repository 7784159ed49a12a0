#pragma once
// Static and dynamic balance margins over a support polygon: the convex hull of contact corners
// projected on the ground plane, and how far a point (the CoM's ground projection, or its
// capture point) lies inside it. The FSM uses this to decide when a contact may be given up.

#include <Eigen/Core>
#include <cstddef>
#include <span>

namespace mindstep::controller {

/// Convex hull of `points` (Andrew's monotone chain): sorts `points` in place and writes the hull
/// vertices counter-clockwise, without repeating the first, into `hull`; returns their number.
/// Collinear points on an edge are dropped. `hull` needs points.size() + 1 entries (throws
/// std::invalid_argument otherwise). No allocation.
std::size_t convex_hull(std::span<Eigen::Vector2d> points, std::span<Eigen::Vector2d> hull);

/// Signed distance of `point` inside the counter-clockwise convex polygon `hull`, m: the
/// smallest distance to an edge's line, positive inside. Outside it is negative, and its
/// magnitude is the distance past the farthest-violated edge line (a lower bound of the
/// Euclidean distance to the polygon, equal to it unless the point is beyond a corner).
/// -infinity for a degenerate polygon (fewer than 3 vertices).
double signed_distance_inside(std::span<const Eigen::Vector2d> hull, const Eigen::Vector2d& point);

}  // namespace mindstep::controller
