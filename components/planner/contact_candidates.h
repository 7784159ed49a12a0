#pragma once
// The candidate generator of the contact-transition search (contact_planner.h): where a free
// robot surface may be added while a state's contacts hold the robot. Placements are sampled
// (seeded) on the scene surfaces within reach of the limb, plus the goal placement, the
// shortest stride into the goal tolerance and the grid point nearest the goal; and the start
// posture of a hand add.

#include <Eigen/Geometry>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "planner/contact_planner_config.h"
#include "planner/contact_state.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::planner {

/// The reach of one configured robot surface, measured on the scene's initial posture.
struct Limb {
  std::size_t root_link = 0;  ///< KinematicTree index of the limb's first link
  double length = 0.0;        ///< m, upper bound of root-to-surface distance
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< root - initial support centre, ref.
  bool can_crouch = false;  ///< limb root above the root link in the reference posture
  /// Actuated index of the joint that turns the surface's own link (a palm: the wrist pitch),
  /// -1 when that joint is not actuated or unbounded; its limits.
  int last_joint = -1;
  double last_lower = 0.0, last_upper = 0.0;
};

class ContactCandidates {
 public:
  /// Measures the limb of every configured robot surface on the scene's initial posture.
  /// `model`, `scene`, `tree` and `config` must outlive this object. Throws
  /// std::invalid_argument naming a configured robot surface the robot does not have.
  ContactCandidates(const robot::RobotModel& model, const robot::Scene& scene,
                    const robot::KinematicTree& tree, const ContactPlannerConfig& config);

  /// Placements to add while `state`'s contacts hold the robot (none when it has max_contacts):
  /// for each free configured robot surface, for each scene surface in reach, the goal
  /// placement, the short-stride and the goal-directed candidates, then random samples drawn
  /// from `rng`. heading: rad, the robot's; last_point: where each robot surface last touched
  /// the scene (world, m).
  std::vector<Contact> placements(const ContactState& state, double heading,
                                  const ContactState& goal,
                                  const std::map<std::string, Eigen::Vector3d>& last_point,
                                  std::mt19937_64& rng) const;

  /// `parent` with the added hand's own joint set (sampled over its range) to turn the palm
  /// most nearly against its scene surface's normal: the start of a hand add.
  Posture facing_start(const Posture& parent, const Contact& added) const;

  /// The limb of a configured robot surface; throws std::out_of_range for another.
  const Limb& limb(const std::string& robot_surface) const { return limbs_.at(robot_surface); }

 private:
  struct Slot;  // one (free robot surface, scene surface) pair of placements()
  Eigen::Vector3d support_centre(const ContactState& state) const;
  /// Yaw (rad, scene surface frame) of a placement of slot's robot surface.
  double placement_yaw(const Slot& slot, double heading) const;
  /// The placement lies within reach and the robot surface's footprint is in no scene body.
  bool usable(const Slot& slot, const Eigen::Vector2d& p) const;
  void slot_placements(const Slot& slot, const std::map<std::string, Eigen::Vector3d>& last_point,
                       std::mt19937_64& rng, std::vector<Eigen::Vector2d>& out) const;

  const robot::RobotModel& model_;
  const robot::Scene& scene_;
  const robot::KinematicTree& tree_;
  const ContactPlannerConfig& config_;
  std::map<std::string, Limb> limbs_;
};

}  // namespace mindstep::planner
