#include "controller/support_polygon.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace mindstep::controller {

namespace {
// z of (b - a) x (c - a): > 0 for a left turn.
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}
}  // namespace

std::size_t convex_hull(std::span<Eigen::Vector2d> points, std::span<Eigen::Vector2d> hull) {
  const std::size_t n = points.size();
  if (hull.size() < n + 1) {
    throw std::invalid_argument("convex_hull: output holds " + std::to_string(hull.size()) +
                                " points, " + std::to_string(n + 1) + " needed");
  }
  if (n < 3) {
    std::copy(points.begin(), points.end(), hull.begin());
    return n;
  }
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = n - 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  return k - 1;  // the last point repeats the first
}

double signed_distance_inside(std::span<const Eigen::Vector2d> hull, const Eigen::Vector2d& point) {
  const std::size_t n = hull.size();
  if (n < 3) return -std::numeric_limits<double>::infinity();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d edge = hull[(i + 1) % n] - a;
    const double length = edge.norm();
    if (length <= 0.0) continue;
    // Counter-clockwise: the interior is on the edge's left.
    d = std::min(d, cross(a, hull[(i + 1) % n], point) / length);
  }
  return d;
}

}  // namespace mindstep::controller
