#pragma once
// Settings of the multi-contact planner's contact-transition search (contact_planner.h): the
// surfaces it may use, the candidate sampler, the heuristic, the budgets and the posture
// generator's settings for the search.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "planner/posture_generator.h"

namespace mindstep::planner {

struct ContactPlannerConfig {
  /// Robot surfaces the search may put in contact (soles and palms by default).
  std::vector<std::string> robot_surfaces{"LeftSole", "RightSole", "LeftPalm", "RightPalm"};
  int max_contacts = 3;         ///< at most this many simultaneous contacts
  int samples_per_surface = 6;  ///< random placements per (robot surface, scene surface) expansion
  std::uint64_t seed = 1;       ///< of the placement sampler
  /// A placement is reachable when it lies within reach_scale * limb length + reach_slack of
  /// where the limb's root (hip, shoulder) would be above the current support.
  double reach_scale = 1.0;
  double reach_slack = 0.05;  ///< m
  /// m a limb root above the robot's root link (a shoulder) may sink below its upright height
  /// (the legs bend): a palm reaches a rail at hip height from the step top. Legs do not get it:
  /// lowering the hips does not bring a foot closer to a step above.
  double crouch = 0.3;
  double step_length = 0.4;         ///< m a contact moves at most per remove + add (heuristic)
  double heuristic_weight = 2.0;    ///< weighted A*: f = g + w h (w = 1: A*)
  double goal_tolerance = 0.15;     ///< m: a goal contact is reached within this of its placement
  double goal_yaw_tolerance = 0.2;  ///< rad
  double grid_step = 0.02;          ///< m: grid of the goal-directed candidate search on a surface
  /// m: a sampled placement keeps the whole robot surface at least this far inside its scene
  /// surface's edges (capped at the room the surface leaves): a sole on the step with its heel
  /// on the edge lands half off it in closed loop.
  double edge_margin = 0.015;
  /// Budget: posture-generator calls. The stair takes 7, three stairs 34, handrail_high_step
  /// (a palm is needed) 48-60 depending on the seed: 100 leaves room without letting an
  /// unreachable goal search for long.
  int max_posture_calls = 100;
  int max_expansions = 100;  ///< budget: expanded (validated) states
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

}  // namespace mindstep::planner
