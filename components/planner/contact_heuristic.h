#pragma once
// The goal of the contact-transition search and its heuristic (contact_planner.h): when a state
// reaches the goal, and a lower bound (up to the step length) of the transitions left.

#include <Eigen/Geometry>
#include <map>
#include <string>

#include "planner/contact_state.h"
#include "robot/scene.h"

namespace mindstep::planner {

/// True when the contact's x and y are finite (a goal may leave them NaN: anywhere).
bool has_position(const Contact& c);

/// World position (m) of a contact's placement on its scene surface.
Eigen::Vector3d contact_point(const robot::Scene& scene, const Contact& c);

/// Distance (m) from a world point to a goal contact's placement (to its whole scene surface
/// when the goal position is "anywhere").
double goal_distance(const robot::Scene& scene, const Eigen::Vector3d& p, const Contact& goal);

/// Yaw (rad) of a pose's x axis about the world z axis.
double heading_of(const Eigen::Isometry3d& pose);

/// The goal test and heuristic of one query; `scene` must outlive it.
class ContactHeuristic {
 public:
  /// tolerance: m a goal contact may be off its placement; yaw_tolerance: rad; step_length: m a
  /// contact moves at most per remove + add.
  ContactHeuristic(const robot::Scene& scene, ContactState goal, double tolerance,
                   double yaw_tolerance, double step_length);

  /// `c` realizes goal contact `g`: same surfaces, within the tolerances (NaN goal coordinates
  /// and yaw match anything).
  bool matches(const Contact& c, const Contact& g) const;
  /// Every goal contact is matched and the state has no other contact.
  bool is_goal(const ContactState& s) const;
  /// Lower bound (up to the step length) of the transitions left: a misplaced goal contact needs
  /// a remove and an add per step_length of travel, a free one an add (after its steps), a
  /// contact not in the goal a remove. `last_point`: where each robot surface last touched the
  /// scene (world, m), for the free goal surfaces.
  double estimate(const ContactState& s,
                  const std::map<std::string, Eigen::Vector3d>& last_point) const;
  /// "LeftSole on step_top, ...": the goal contacts `s` does not match.
  std::string missing(const ContactState& s) const;

  const ContactState& goal() const { return goal_; }
  double tolerance() const { return tolerance_; }

 private:
  const robot::Scene& scene_;
  ContactState goal_;
  double tolerance_, yaw_tolerance_, step_length_;
};

}  // namespace mindstep::planner
