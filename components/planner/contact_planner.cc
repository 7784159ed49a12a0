#include "planner/contact_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "planner/contact_heuristic.h"
#include "planner/contact_search.h"
#include "robot/kinematics.h"

namespace mindstep::planner {

namespace {

/// `config` after validating it (ContactPlannerConfig::validate), for a member initializer.
const ContactPlannerConfig& validated(const ContactPlannerConfig& config) {
  config.validate();
  return config;
}

/// The search's path as a plan (without report and completeness), and per state its posture
/// result, loads and held contacts.
void to_plan(const SearchOutcome& search, const robot::KinematicTree& tree, PlanningResult& out) {
  plans::ContactPlan& plan = out.plan;
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  for (int i : search.path) {
    const SearchNode& n = search.nodes[static_cast<std::size_t>(i)];
    plans::PlanState s;
    s.transition = n.kind == TransitionKind::Initial ? plans::TransitionType::Initial
                   : n.kind == TransitionKind::Add   ? plans::TransitionType::AddContact
                                                     : plans::TransitionType::RemoveContact;
    s.moved_surface = n.moved;
    for (const Contact& c : n.state.contacts) {
      s.contacts.push_back({c.robot_surface, c.scene_surface, c.position.x(), c.position.y(),
                            std::remainder(c.yaw, 2.0 * M_PI)});
    }
    const Posture& p = n.result.posture;
    s.base_position = p.base.translation();
    s.base_orientation = Eigen::Quaterniond(p.base.linear()).normalized();
    s.joint_position = p.joints;
    tree.forward(p.base, p.joints, poses);
    s.com = tree.center_of_mass(poses);
    plan.states.push_back(std::move(s));
    out.postures.push_back(n.result);
    out.loaded.push_back(n.loaded);
    out.held.push_back(n.held);
  }
}

std::string report(const SearchOutcome& search, const ContactHeuristic& heuristic,
                   const PlanningResult& out) {
  std::ostringstream report;
  const std::size_t transitions = search.path.empty() ? 0 : search.path.size() - 1;
  if (out.plan.complete) {
    report << "goal reached in " << transitions << " transitions";
  } else {
    report << "goal NOT reached (" << search.stop_reason << "); best partial plan: " << transitions
           << " transitions";
    if (search.last >= 0) {
      const SearchNode& last = search.nodes[static_cast<std::size_t>(search.last)];
      report << ", remaining heuristic " << last.h
             << ", goal contacts not reached: " << heuristic.missing(last.state);
    }
  }
  report << "; " << out.explored << " states explored, " << out.posture_calls
         << " posture-generator calls (" << out.polished << " polish, " << out.led << " CoM lead, "
         << out.infeasible << " infeasible states), " << out.generated << " states generated, "
         << out.seconds << " s";
  return report.str();
}

}  // namespace

ContactPlanner::ContactPlanner(const robot::RobotModel& model, const robot::Scene& scene,
                               ContactPlannerConfig config)
    : model_(model),
      scene_(scene),
      config_(std::move(config)),
      generator_(model, scene, config_.posture),
      polisher_(model, scene,
                [this] {
                  PostureGeneratorConfig c = config_.posture;
                  const PostureGeneratorConfig defaults;
                  c.weight_position = std::max(c.weight_position, defaults.weight_position);
                  c.weight_orientation =
                      std::max(c.weight_orientation, defaults.weight_orientation);
                  return c;
                }()),
      candidates_(model, scene, generator_.tree(), validated(config_)) {}

Posture ContactPlanner::scene_posture() const {
  Posture p;
  p.base = scene_.base_pose;
  p.joints = generator_.tree().joint_vector(scene_.posture);
  return p;
}

ContactState ContactPlanner::scene_initial_state() const {
  return initial_state(model_, scene_, generator_.tree(), scene_posture());
}

ContactState ContactPlanner::scene_goal() const {
  if (scene_.goal_contacts.empty()) {
    throw std::invalid_argument("ContactPlanner: scene '" + scene_.name + "' names no goal");
  }
  ContactState goal;
  goal.contacts = scene_.goal_contacts;
  return goal;
}

PlanningResult ContactPlanner::plan(const std::string& plan_id) const {
  return plan(scene_initial_state(), scene_posture(), scene_goal(), plan_id);
}

PlanningResult ContactPlanner::plan(const ContactState& initial, const Posture& initial_posture,
                                    const ContactState& goal, const std::string& plan_id) const {
  const auto start = std::chrono::steady_clock::now();
  check_state(initial, model_, scene_, "initial state");
  check_state(goal, model_, scene_, "goal state", /*allow_any=*/true);
  for (const Contact& g : goal.contacts) {
    if (std::find(config_.robot_surfaces.begin(), config_.robot_surfaces.end(), g.robot_surface) ==
            config_.robot_surfaces.end() &&
        initial.find(g.robot_surface) == nullptr) {
      throw std::invalid_argument("goal state: robot surface '" + g.robot_surface +
                                  "' is not among the planner's robot_surfaces");
    }
  }
  const ContactHeuristic heuristic(scene_, goal, config_.goal_tolerance, config_.goal_yaw_tolerance,
                                   config_.step_length);
  const ContactSearch search(model_, scene_, config_, generator_, polisher_, candidates_);
  SearchOutcome found = search.run(initial, initial_posture, heuristic);
  search.lead_com(found);

  PlanningResult out;
  out.explored = found.explored;
  out.posture_calls = found.posture_calls;
  out.infeasible = found.infeasible;
  out.polished = found.polished;
  out.led = found.led;
  out.generated = found.generated;
  out.trace = std::move(found.trace);
  plans::ContactPlan& plan = out.plan;
  plan.plan_id = plan_id;
  plan.robot = model_.name;
  plan.scene = scene_.name;
  plan.joint_names = model_.actuated_joints;
  to_plan(found, generator_.tree(), out);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  plan.complete = found.goal_id >= 0;
  plan.report = report(found, heuristic, out);
  return out;
}

}  // namespace mindstep::planner
