#pragma once
// The contact-transition search (contact_planner.h): weighted A* over contact states, each
// transition adding or removing one contact, every state taken from the open list validated by
// the posture generator warm-started from its parent's posture (lazy: a state costs a
// posture-generator call only when the search reaches it); then the CoM-lead re-solves of the
// path found.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "planner/contact_candidates.h"
#include "planner/contact_heuristic.h"
#include "planner/contact_planner_config.h"
#include "planner/contact_state.h"
#include "planner/posture_generator.h"

namespace mindstep::planner {

/// A state of the search tree.
struct SearchNode {
  ContactState state;
  int parent = -1;  ///< index in SearchOutcome::nodes, -1 for the initial state
  TransitionKind kind = TransitionKind::Initial;
  std::string moved;  ///< robot surface added or removed
  int g = 0;          ///< transitions from the initial state
  double h = 0.0;     ///< ContactHeuristic::estimate
  std::vector<bool> loaded;
  /// Contacts realized kinematically without load on top of `state`: a remove state keeps the
  /// removed contact at its parent placement (see PlanningResult::held).
  std::vector<Contact> held;
  /// Where each robot surface last touched the scene (world, m), for the heuristic of free ones.
  std::map<std::string, Eigen::Vector3d> last_point;
  bool evaluated = false;
  bool feasible = false;
  PostureResult result;
};

/// What one search found and what it spent.
struct SearchOutcome {
  std::vector<SearchNode> nodes;
  int goal_id = -1;  ///< the node that reached the goal, -1 when none did
  /// The goal node, else the feasible node nearest the goal (lowest h, then fewest steps);
  /// -1 when no node is feasible.
  int last = -1;
  std::vector<int> path;    ///< node indices from the initial state to `last`
  std::string stop_reason;  ///< why the search stopped without the goal
  int explored = 0;         ///< see PlanningResult for these counters
  int posture_calls = 0;
  int infeasible = 0;
  int polished = 0;
  int led = 0;
  int generated = 0;
  std::vector<std::string> trace;  ///< one line per posture-generator call
};

class ContactSearch {
 public:
  /// Every argument must outlive the search. `polisher`: the generator with stiff contact
  /// weights for the second solve of a near miss (ContactPlannerConfig::polish_below).
  ContactSearch(const robot::RobotModel& model, const robot::Scene& scene,
                const ContactPlannerConfig& config, const PostureGenerator& generator,
                const PostureGenerator& polisher, const ContactCandidates& candidates);

  /// Searches from `initial` (its posture solved from `initial_posture`) to heuristic's goal,
  /// within the configured budgets.
  SearchOutcome run(const ContactState& initial, const Posture& initial_posture,
                    const ContactHeuristic& heuristic) const;

  /// CoM lead (ContactPlannerConfig::com_lead): a remove state of the path followed by the add
  /// of the freed surface ahead of the support is solved again with its CoM pulled toward that
  /// placement, and the add state from it with the same pull. A re-solve that comes out
  /// infeasible keeps the search's posture.
  void lead_com(SearchOutcome& outcome) const;

 private:
  const robot::RobotModel& model_;
  const robot::Scene& scene_;
  const ContactPlannerConfig& config_;
  const PostureGenerator& generator_;
  const PostureGenerator& polisher_;
  const ContactCandidates& candidates_;
};

}  // namespace mindstep::planner
