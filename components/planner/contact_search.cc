#include "planner/contact_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <set>
#include <sstream>

namespace mindstep::planner {

namespace {

struct OpenEntry {
  double f;
  double h;
  /// m the transition moves a contact (an add: from where the surface last touched). Among
  /// states equally close to the goal the shortest stride goes first: a stride to the far end
  /// of the goal tolerance stretches the swing leg and drags the CoM forward in closed loop.
  double stride;
  int id;
  bool operator<(const OpenEntry& o) const {  // std::priority_queue pops the largest
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    if (stride != o.stride) return stride > o.stride;
    return id > o.id;
  }
};

/// The state of one run of the search: the tree, the open list, the duplicates and the sampler.
class SearchRun {
 public:
  SearchRun(const ContactPlannerConfig& config, const PostureGenerator& generator,
            const PostureGenerator& polisher, const ContactCandidates& candidates,
            const ContactHeuristic& heuristic, const robot::Scene& scene, SearchOutcome& out)
      : config_(config),
        generator_(generator),
        polisher_(polisher),
        candidates_(candidates),
        heuristic_(heuristic),
        scene_(scene),
        out_(out),
        rng_(config.seed) {}

  void run(const ContactState& initial, const Posture& initial_posture);

 private:
  void push(SearchNode n);
  void add_children(int id);
  void remove_children(int id);
  /// Solves node `id`'s posture (and polishes a near miss); true when feasible.
  bool evaluate(int id, const Posture& initial_posture);
  void trace(const SearchNode& n);
  /// The goal node, else the feasible node nearest the goal (lowest h, then fewest steps).
  int last_node() const;

  const ContactPlannerConfig& config_;
  const PostureGenerator& generator_;
  const PostureGenerator& polisher_;
  const ContactCandidates& candidates_;
  const ContactHeuristic& heuristic_;
  const robot::Scene& scene_;
  SearchOutcome& out_;
  std::vector<SearchNode>& nodes_ = out_.nodes;
  std::set<std::string> seen_;
  std::priority_queue<OpenEntry> open_;
  std::mt19937_64 rng_;
};

void SearchRun::push(SearchNode n) {
  const std::string key = n.state.key();
  if (!seen_.insert(key).second) return;
  n.h = heuristic_.estimate(n.state, n.last_point);
  const int id = static_cast<int>(nodes_.size());
  double stride = 0.0;
  if (n.kind == TransitionKind::Add && n.parent >= 0) {
    const auto& parent_last = nodes_[static_cast<std::size_t>(n.parent)].last_point;
    const auto last = parent_last.find(n.moved);
    if (last != parent_last.end()) {
      stride = (n.last_point.at(n.moved) - last->second).norm();
    }
  }
  open_.push({n.g + config_.heuristic_weight * n.h, n.h, stride, id});
  nodes_.push_back(std::move(n));
  ++out_.generated;
}

void SearchRun::add_children(int id) {
  const SearchNode n = nodes_[static_cast<std::size_t>(id)];  // a copy: push() grows `nodes_`
  const std::vector<Contact> placements = candidates_.placements(
      n.state, heading_of(n.result.posture.base), heuristic_.goal(), n.last_point, rng_);
  for (const Contact& placement : placements) {
    SearchNode child;
    child.state = n.state.with(placement);
    child.parent = id;
    child.kind = TransitionKind::Add;
    child.moved = placement.robot_surface;
    child.g = n.g + 1;
    child.loaded.assign(n.state.contacts.size(), true);
    child.loaded.push_back(false);
    child.last_point = n.last_point;
    child.last_point[placement.robot_surface] = contact_point(scene_, child.state.contacts.back());
    push(std::move(child));
  }
}

void SearchRun::remove_children(int id) {
  const SearchNode n = nodes_[static_cast<std::size_t>(id)];  // a copy: push() grows `nodes_`
  if (n.state.contacts.size() < 2) return;
  for (const Contact& c : n.state.contacts) {
    SearchNode child;
    child.state = n.state.without(c.robot_surface);
    child.parent = id;
    child.kind = TransitionKind::Remove;
    child.moved = c.robot_surface;
    child.g = n.g + 1;
    child.loaded.assign(child.state.contacts.size(), true);
    child.held = {c};
    child.last_point = n.last_point;
    push(std::move(child));
  }
}

bool SearchRun::evaluate(int id, const Posture& initial_posture) {
  SearchNode& n = nodes_[static_cast<std::size_t>(id)];
  // A hand add starts from the parent's posture with the palm already turned to its surface
  // (facing_start): from a hanging hand the solver tends to stop with the palm short of the
  // rail or the arm against it (handrail_high_step, seeds 1-4: without it 3 searches miss
  // the plan within 250 calls and one takes 195; with it all take 48-60).
  const SearchNode& parent = nodes_[static_cast<std::size_t>(std::max(n.parent, 0))];
  const Posture warm = n.parent < 0 ? initial_posture
                       : n.kind == TransitionKind::Add && candidates_.limb(n.moved).can_crouch
                           ? candidates_.facing_start(parent.result.posture, *n.state.find(n.moved))
                           : parent.result.posture;
  std::vector<Contact> contacts = n.state.contacts;
  std::vector<bool> loaded = n.loaded;
  contacts.insert(contacts.end(), n.held.begin(), n.held.end());
  loaded.resize(contacts.size(), false);
  // A remove state: shift the weight with the freed contact still loaded, then unload it.
  const bool shift = n.kind == TransitionKind::Remove;
  n.result = generator_.solve(contacts, warm, loaded, shift);
  n.evaluated = true;
  ++out_.posture_calls;
  if (!n.result.feasible && n.result.residuals.contact_position < config_.polish_below &&
      out_.posture_calls < config_.max_posture_calls) {
    n.result = polisher_.solve(contacts, n.result.posture, loaded, false);
    ++out_.posture_calls;
    ++out_.polished;
  }
  n.feasible = n.result.feasible;
  trace(n);
  return n.feasible;
}

void SearchRun::trace(const SearchNode& n) {
  const PostureResiduals& r = n.result.residuals;
  std::ostringstream line;
  line << (n.feasible ? "ok   " : "FAIL ") << "g=" << n.g << " h=" << n.h << " "
       << (n.kind == TransitionKind::Add      ? "add "
           : n.kind == TransitionKind::Remove ? "remove "
                                              : "")
       << n.moved << " -> " << n.state.key(1e-2) << " [pos " << r.contact_position << " m, force "
       << r.equilibrium_force << " N, moment " << r.equilibrium_moment << " Nm, torque "
       << r.torque_limit << " Nm, dist " << r.min_distance << " m " << r.closest_pair << ", "
       << n.result.solve_seconds << " s]";
  out_.trace.push_back(line.str());
}

void SearchRun::run(const ContactState& initial, const Posture& initial_posture) {
  {
    SearchNode root;
    root.state = initial;
    root.loaded.assign(initial.contacts.size(), true);
    for (const Contact& c : initial.contacts) {
      root.last_point[c.robot_surface] = contact_point(scene_, c);
    }
    push(std::move(root));
  }
  out_.stop_reason = "every reachable contact state was explored";
  while (!open_.empty()) {
    if (out_.posture_calls >= config_.max_posture_calls) {
      out_.stop_reason = "posture-generator budget of " +
                         std::to_string(config_.max_posture_calls) + " calls exhausted";
      break;
    }
    if (out_.explored >= config_.max_expansions) {
      out_.stop_reason =
          "expansion budget of " + std::to_string(config_.max_expansions) + " states exhausted";
      break;
    }
    const int id = open_.top().id;
    open_.pop();
    if (!evaluate(id, initial_posture)) {
      ++out_.infeasible;
      if (nodes_[static_cast<std::size_t>(id)].parent < 0) {
        out_.stop_reason = "the initial state has no feasible posture";
        break;
      }
      continue;
    }
    ++out_.explored;
    if (heuristic_.is_goal(nodes_[static_cast<std::size_t>(id)].state)) {
      out_.goal_id = id;
      break;
    }
    remove_children(id);
    add_children(id);
  }
  out_.last = last_node();
  for (int i = out_.last; i >= 0; i = nodes_[static_cast<std::size_t>(i)].parent) {
    out_.path.push_back(i);
  }
  std::reverse(out_.path.begin(), out_.path.end());
}

int SearchRun::last_node() const {
  int last = out_.goal_id;
  if (last >= 0) return last;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const SearchNode& n = nodes_[i];
    if (!n.feasible) continue;
    if (last < 0 || n.h < nodes_[static_cast<std::size_t>(last)].h - 1e-12 ||
        (std::abs(n.h - nodes_[static_cast<std::size_t>(last)].h) <= 1e-12 &&
         n.g < nodes_[static_cast<std::size_t>(last)].g)) {
      last = static_cast<int>(i);
    }
  }
  return last;
}

}  // namespace

ContactSearch::ContactSearch(const robot::RobotModel& model, const robot::Scene& scene,
                             const ContactPlannerConfig& config, const PostureGenerator& generator,
                             const PostureGenerator& polisher, const ContactCandidates& candidates)
    : model_(model),
      scene_(scene),
      config_(config),
      generator_(generator),
      polisher_(polisher),
      candidates_(candidates) {}

SearchOutcome ContactSearch::run(const ContactState& initial, const Posture& initial_posture,
                                 const ContactHeuristic& heuristic) const {
  SearchOutcome out;
  SearchRun(config_, generator_, polisher_, candidates_, heuristic, scene_, out)
      .run(initial, initial_posture);
  return out;
}

void ContactSearch::lead_com(SearchOutcome& out) const {
  const std::vector<int>& path = out.path;
  for (std::size_t j = 0; config_.com_lead > 0.0 && j + 1 < path.size(); ++j) {
    SearchNode& r = out.nodes[static_cast<std::size_t>(path[j])];
    SearchNode& a = out.nodes[static_cast<std::size_t>(path[j + 1])];
    if (r.kind != TransitionKind::Remove || a.kind != TransitionKind::Add || a.moved != r.moved ||
        r.parent < 0) {
      continue;
    }
    const Contact* placed = a.state.find(a.moved);
    if (placed == nullptr || r.state.contacts.empty()) continue;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double area = 0.0;
    double room = std::numeric_limits<double>::infinity();
    for (const Contact& c : r.state.contacts) {
      const robot::ContactSurface& rs = model_.surface(c.robot_surface);
      const double w = rs.half_x * rs.half_y;
      centroid += w * contact_point(scene_, c);
      area += w;
      room = std::min(room, std::min(rs.half_x, rs.half_y) - config_.posture.support_margin);
    }
    centroid /= area;
    Eigen::Vector3d towards = contact_point(scene_, *placed) - centroid;
    towards.z() = 0.0;
    const double heading = heading_of(r.result.posture.base);
    const double ahead = towards.dot(Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0));
    const double lead = std::min(config_.com_lead, room);
    if (!(ahead > config_.com_lead) || !(lead > 0.0) ||
        out.posture_calls + 2 > config_.max_posture_calls) {
      continue;
    }
    Eigen::Vector3d target = centroid + lead * towards.normalized();
    target.z() = std::numeric_limits<double>::quiet_NaN();
    auto resolve = [&](SearchNode& n, const Posture& warm, bool shift) {
      std::vector<Contact> contacts = n.state.contacts;
      std::vector<bool> loaded = n.loaded;
      contacts.insert(contacts.end(), n.held.begin(), n.held.end());
      loaded.resize(contacts.size(), false);
      PostureResult led = generator_.solve(contacts, warm, loaded, shift, target);
      ++out.posture_calls;
      ++out.led;
      out.trace.push_back(std::string(led.feasible ? "ok   " : "FAIL ") + "CoM lead " +
                          std::to_string(lead) + " m: " + n.state.key(1e-2));
      const bool feasible = led.feasible;
      if (feasible) n.result = std::move(led);
      return feasible;
    };
    if (resolve(r, out.nodes[static_cast<std::size_t>(r.parent)].result.posture, true)) {
      // The add state no higher than the weight shift: reaching for the placement with the
      // stance knee straightened raises the CoM (the stair: +3 cm) and the swing has less room.
      std::vector<Eigen::Isometry3d> poses(generator_.tree().num_links());
      generator_.tree().forward(r.result.posture.base, r.result.posture.joints, poses);
      target.z() = generator_.tree().center_of_mass(poses).z();
      resolve(a, r.result.posture, false);
    }
  }
}

}  // namespace mindstep::planner
