#pragma once
// The multi-contact planner's contact-transition search (paper §3, Bouyarmane & Kheddar 2011):
// weighted A* over contact states from an initial state to a goal state, each transition adding
// or removing one contact. Candidate placements for an added contact are sampled (seeded) on the
// scene surfaces within reach of the limb; every state taken from the open list is validated by
// the posture generator, warm-started from its parent's posture (lazy evaluation: a state costs a
// posture-generator call only when the search reaches it). The output is the path as the
// controller's ContactPlan, with one static posture per state. The parts: contact_heuristic.h
// (goal test, heuristic), contact_candidates.h (placements of an added contact),
// contact_search.h (the A* and the CoM-lead re-solves).

#include <string>
#include <vector>

#include "plan/contact_plan.h"
#include "planner/contact_candidates.h"
#include "planner/contact_planner_config.h"
#include "planner/contact_state.h"
#include "planner/posture_generator.h"

namespace mindstep::planner {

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
  int explored = 0;       ///< states validated feasible and expanded or accepted as goal
  int posture_calls = 0;  ///< posture-generator calls (feasible or not)
  int infeasible = 0;     ///< states the posture generator rejected
  int polished = 0;       ///< of the calls, second solves with stiff contact weights
  int led = 0;            ///< of the calls, re-solves of path states with the CoM lead
  int generated = 0;      ///< states put on the open list
  double seconds = 0.0;   ///< wall time of the query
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
  const robot::RobotModel& model_;
  const robot::Scene& scene_;
  ContactPlannerConfig config_;
  PostureGenerator generator_;
  PostureGenerator polisher_;  ///< the generator's default contact weights
  ContactCandidates candidates_;
};

}  // namespace mindstep::planner
