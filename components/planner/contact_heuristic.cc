#include "planner/contact_heuristic.h"

#include <algorithm>
#include <cmath>

namespace mindstep::planner {

bool has_position(const Contact& c) {
  return std::isfinite(c.position.x()) && std::isfinite(c.position.y());
}

Eigen::Vector3d contact_point(const robot::Scene& scene, const Contact& c) {
  return scene.surface_in_world(c.scene_surface) *
         Eigen::Vector3d(c.position.x(), c.position.y(), 0.0);
}

double goal_distance(const robot::Scene& scene, const Eigen::Vector3d& p, const Contact& goal) {
  if (has_position(goal)) {
    return (p - contact_point(scene, goal)).norm();
  }
  const robot::ContactSurface& ss = scene.surface(goal.scene_surface);
  const Eigen::Vector3d local = scene.surface_in_world(goal.scene_surface).inverse() * p;
  return Eigen::Vector3d(std::max(0.0, std::abs(local.x()) - ss.half_x),
                         std::max(0.0, std::abs(local.y()) - ss.half_y), local.z())
      .norm();
}

double heading_of(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(x.y(), x.x());
}

ContactHeuristic::ContactHeuristic(const robot::Scene& scene, ContactState goal, double tolerance,
                                   double yaw_tolerance, double step_length)
    : scene_(scene),
      goal_(std::move(goal)),
      tolerance_(tolerance),
      yaw_tolerance_(yaw_tolerance),
      step_length_(step_length) {}

bool ContactHeuristic::matches(const Contact& c, const Contact& g) const {
  if (c.robot_surface != g.robot_surface || c.scene_surface != g.scene_surface) return false;
  if (has_position(g) && (c.position - g.position).norm() > tolerance_ + 1e-12) return false;
  if (std::isfinite(g.yaw) &&
      std::abs(std::remainder(c.yaw - g.yaw, 2.0 * M_PI)) > yaw_tolerance_) {
    return false;
  }
  return true;
}

bool ContactHeuristic::is_goal(const ContactState& s) const {
  if (s.contacts.size() != goal_.contacts.size()) return false;
  for (const Contact& g : goal_.contacts) {
    const Contact* c = s.find(g.robot_surface);
    if (c == nullptr || !matches(*c, g)) return false;
  }
  return true;
}

double ContactHeuristic::estimate(const ContactState& s,
                                  const std::map<std::string, Eigen::Vector3d>& last_point) const {
  double h = 0.0;
  for (const Contact& g : goal_.contacts) {
    const Contact* c = s.find(g.robot_surface);
    if (c != nullptr) {
      if (matches(*c, g)) continue;
      const double d = goal_distance(scene_, contact_point(scene_, *c), g);
      h += 2.0 * std::max(1.0, (d - tolerance_) / step_length_);
    } else {
      const auto last = last_point.find(g.robot_surface);
      const double d = last == last_point.end() ? 0.0 : goal_distance(scene_, last->second, g);
      h += 1.0 + 2.0 * std::max(0.0, (d - tolerance_) / step_length_ - 1.0);
    }
  }
  for (const Contact& c : s.contacts) {
    bool in_goal = false;
    for (const Contact& g : goal_.contacts) in_goal |= g.robot_surface == c.robot_surface;
    if (!in_goal) h += 1.0;
  }
  return h;
}

std::string ContactHeuristic::missing(const ContactState& s) const {
  std::string missing;
  for (const Contact& g : goal_.contacts) {
    const Contact* c = s.find(g.robot_surface);
    if (c == nullptr || !matches(*c, g)) {
      missing += (missing.empty() ? "" : ", ") + g.robot_surface + " on " + g.scene_surface;
    }
  }
  return missing;
}

}  // namespace mindstep::planner
