#pragma once
// The multi-contact planner's contact-transition search (paper §3, Bouyarmane & Kheddar 2011):
// weighted A* over contact states from an initial state to a goal state, each transition adding
// or removing one contact. Candidate placements for an added contact are sampled (seeded) on the
// scene surfaces within reach of the limb; every state taken from the open list is validated by
// the posture generator, warm-started from its parent's posture (lazy evaluation: a state costs a
// posture-generator call only when the search reaches it). The output is the path as the
// controller's ContactPlan, with one static posture per state.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "plan/contact_plan.h"
#include "planner/contact_state.h"
#include "planner/posture_generator.h"

namespace mindstep::planner {

struct ContactPlannerConfig {
  /// Robot surfaces the search may put in contact (soles and palms by default).
  std::vector<std::string> robot_surfaces{"LeftSole", "RightSole", "LeftPalm", "RightPalm"};
  int max_contacts = 3;          ///< at most this many simultaneous contacts
  int samples_per_surface = 6;   ///< random placements per (robot surface, scene surface) expansion
  std::uint64_t seed = 1;        ///< of the placement sampler
  /// A placement is reachable when it lies within reach_scale * limb length + reach_slack of
  /// where the limb's root (hip, shoulder) would be above the current support.
  double reach_scale = 1.0;
  double reach_slack = 0.05;     ///< m
  /// m a limb root above the robot's root link (a shoulder) may sink below its upright height
  /// (the legs bend): a palm reaches a rail at hip height from the step top. Legs do not get it:
  /// lowering the hips does not bring a foot closer to a step above.
  double crouch = 0.3;
  double step_length = 0.4;      ///< m a contact moves at most per remove + add (heuristic)
  double heuristic_weight = 2.0; ///< weighted A*: f = g + w h (w = 1: A*)
  double goal_tolerance = 0.15;  ///< m: a goal contact is reached within this of its placement
  double goal_yaw_tolerance = 0.2;  ///< rad
  double grid_step = 0.02;       ///< m: grid of the goal-directed candidate search on a surface
  /// m: a sampled placement keeps the whole robot surface at least this far inside its scene
  /// surface's edges (capped at the room the surface leaves): a sole on the step with its heel
  /// on the edge lands half off it in closed loop.
  double edge_margin = 0.015;
  /// Budget: posture-generator calls. The stair takes 7, three stairs 34, handrail_high_step
  /// (a palm is needed) 48-60 depending on the seed: 100 leaves room without letting an
  /// unreachable goal search for long.
  int max_posture_calls = 100;
  int max_expansions = 100;      ///< budget: expanded (validated) states
  /// Yaw (rad) of a robot surface's x axis from the robot's heading when it has no goal
  /// placement; surfaces not listed use 0. Palms: pi (the hand reaches forward, the palm's x
  /// axis points back to the wrist).
  std::map<std::string, double> default_yaw{{"LeftPalm", 3.141592653589793},
                                            {"RightPalm", 3.141592653589793}};
  /// m: a hand (a limb rooted above the root link) without a goal yaw is put across a scene
  /// surface whose narrower half-size is below this (a rail), the palm's x axis pointing to the
  /// robot's side, instead of default_yaw. Lengthwise, the wrist (HRP-2: a 3 cm radius housing
  /// centred on the wrist axis, 1 cm proud of the palm plane) lies over the rail and clears it
  /// only bent about 90 degrees, which the posture generator seldom finds; across a rail no
  /// wider than the palm is long it overhangs the rail's edge.
  double hand_across_below = 0.05;
  /// The posture generator's settings for the search. Contact weights are 10x lower than the
  /// generator's defaults: with the defaults, an added foot far from the support (the stair's
  /// 0.5 m step, the CoM kept over the other foot) converges to a local minimum that gives up
  /// equilibrium for the contact; with these the same states solve from the parent's posture and
  /// the contact errors stay ~1e-5 m, far inside tolerance_position.
  PostureGeneratorConfig posture = search_posture_defaults();
  static PostureGeneratorConfig search_posture_defaults() {
    PostureGeneratorConfig c;
    c.weight_position = 1000.0;
    c.weight_orientation = 300.0;
    // A search only needs feasibility: stop at the first feasible stage, and at a relative cost
    // decrease of 1e-6 (the residual tolerances are 1 mm, 1 N: far above what 1e-10 buys).
    c.stop_when_feasible = true;
    c.function_tolerance = 1e-6;
    // Forward differences for the numeric Jacobians (the active torque and collision hinges;
    // contacts and equilibrium are analytic): half the evaluations; LM tolerates their O(step)
    // error (1e-6 rad, 1e-4 m for the distances) at these tolerances.
    c.central_differences = false;
    // Keeps the pelvis facing the heading (see weight_base_yaw): 10 costs the reference term
    // as much as 10 joints turned by the same angle.
    c.weight_base_yaw = 10.0;
    return c;
  }
  /// A state the search's settings leave infeasible with its contacts within this distance
  /// (m) of their placements is solved again from there with the generator's default (10x
  /// stiffer) contact weights: the low weights converge robustly but stop a few mm short when a
  /// limb is near full stretch (a palm reaching for the rail). 0 disables the polish.
  double polish_below = 0.03;
  /// Lead (m) of the CoM of a weight-shift (remove) posture toward the contact that the next
  /// transition adds for the freed surface, when that contact lies ahead: the CoM is pulled over
  /// the point this far from the staying support's centroid toward the new placement (kept
  /// support_margin inside the support). Over the sole's centre, the swinging leg stretched
  /// toward a far placement drags the CoM over the toe before the foot lands. 0: no lead.
  /// The remove postures of the found path are solved again with it (one call each).
  double com_lead = 0.04;
  /// Throws std::invalid_argument naming the field and value.
  void validate() const;
};

/// Outcome of one planning query.
struct PlanningResult {
  plans::ContactPlan plan;  ///< complete = goal reached; else the best partial plan
  /// Per plan state: the posture generator's result and which contacts carry force (an added
  /// contact carries none in the state that adds it).
  std::vector<PostureResult> postures;
  std::vector<std::vector<bool>> loaded;
  /// Per plan state: contacts its posture also realizes, kinematically and without load. A state
  /// reached by removing contact C keeps C's surface at its parent placement with zero force:
  /// the controller shifts the CoM to this posture's CoM with C still down and only then lifts
  /// C, so the remaining contacts alone must hold this posture (postures[i] lists the state's
  /// contacts first, then these).
  std::vector<std::vector<Contact>> held;
  int explored = 0;        ///< states validated feasible and expanded or accepted as goal
  int posture_calls = 0;   ///< posture-generator calls (feasible or not)
  int infeasible = 0;      ///< states the posture generator rejected
  int polished = 0;        ///< of the calls, second solves with stiff contact weights
  int led = 0;             ///< of the calls, re-solves of path states with the CoM lead
  int generated = 0;       ///< states put on the open list
  double seconds = 0.0;    ///< wall time of the query
  /// One line per posture-generator call: the state, feasible or why not (for reports).
  std::vector<std::string> trace;
};

class ContactPlanner {
 public:
  /// `model` and `scene` must outlive the planner. Throws std::invalid_argument on a bad config
  /// or a configured robot surface the robot does not have.
  ContactPlanner(const robot::RobotModel& model, const robot::Scene& scene,
                 ContactPlannerConfig config = {});

  /// The scene's initial state (placements by forward kinematics of its initial posture).
  ContactState scene_initial_state() const;
  /// The scene's goal; throws std::invalid_argument when the scene names none.
  ContactState scene_goal() const;
  /// The scene's initial posture (base pose and joints).
  Posture scene_posture() const;

  /// Plans from `initial` (with `initial_posture` as the posture generator's start) to `goal`.
  /// Goal placements may be NaN (x, y: anywhere on the surface; yaw: any). Throws
  /// std::invalid_argument on an invalid initial or goal state (unknown surface, placement
  /// outside its scene surface, ...); an unreachable goal or an exhausted budget returns
  /// complete = false with the best partial plan and a report.
  PlanningResult plan(const ContactState& initial, const Posture& initial_posture,
                      const ContactState& goal, const std::string& plan_id = "plan") const;
  /// From the scene's initial state to the scene's goal.
  PlanningResult plan(const std::string& plan_id = "plan") const;

  const PostureGenerator& posture_generator() const { return generator_; }
  const ContactPlannerConfig& config() const { return config_; }

 private:
  struct Limb {
    std::size_t root_link = 0;          ///< KinematicTree index of the limb's first link
    double length = 0.0;                ///< m, upper bound of root-to-surface distance
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< root - initial support centre, ref.
    bool can_crouch = false;  ///< limb root above the root link in the reference posture
    /// Actuated index of the joint that turns the surface's own link (a palm: the wrist pitch),
    /// -1 when that joint is not actuated or unbounded; its limits.
    int last_joint = -1;
    double last_lower = 0.0, last_upper = 0.0;
  };
  /// `parent` with the added hand's own joint set (sampled over its range) to turn the palm
  /// most nearly against its scene surface's normal: the start of a hand add (see plan()).
  Posture facing_start(const Posture& parent, const Contact& added) const;
  const robot::RobotModel& model_;
  const robot::Scene& scene_;
  ContactPlannerConfig config_;
  PostureGenerator generator_;
  PostureGenerator polisher_;  ///< the generator's default contact weights
  std::map<std::string, Limb> limbs_;
};

}  // namespace mindstep::planner
