#include "planner/contact_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "robot/kinematics.h"

namespace mindstep::planner {

namespace {

bool has_position(const Contact& c) {
  return std::isfinite(c.position.x()) && std::isfinite(c.position.y());
}

Eigen::Vector3d contact_point(const robot::Scene& scene, const Contact& c) {
  return scene.surface_in_world(c.scene_surface) *
         Eigen::Vector3d(c.position.x(), c.position.y(), 0.0);
}

/// Distance from a world point to a goal contact's placement (to its whole scene surface when
/// the goal position is "anywhere").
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

Eigen::Matrix3d yaw_rotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

struct Node {
  ContactState state;
  int parent = -1;
  TransitionKind kind = TransitionKind::Initial;
  std::string moved;
  int g = 0;
  double h = 0.0;
  std::vector<bool> loaded;
  /// Contacts realized kinematically without load on top of `state`: a remove state keeps the
  /// removed contact at its parent placement (see PlanningResult::held).
  std::vector<Contact> held;
  /// Where each robot surface last touched the scene (world), for the heuristic of free ones.
  std::map<std::string, Eigen::Vector3d> last_point;
  bool evaluated = false;
  bool feasible = false;
  PostureResult result;
};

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

}  // namespace

void ContactPlannerConfig::validate() const {
  auto fail = [](const std::string& field, const std::string& value, const char* expected) {
    throw std::invalid_argument("ContactPlannerConfig." + field + " = " + value + ": expected " +
                                expected);
  };
  auto positive = [&](const char* field, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) fail(field, std::to_string(v), "a finite value > 0");
  };
  auto nonnegative = [&](const char* field, double v) {
    if (!(v >= 0.0) || !std::isfinite(v)) fail(field, std::to_string(v), "a finite value >= 0");
  };
  if (robot_surfaces.empty()) fail("robot_surfaces", "[]", "at least one robot surface");
  if (max_contacts < 1) fail("max_contacts", std::to_string(max_contacts), ">= 1");
  if (samples_per_surface < 0) {
    fail("samples_per_surface", std::to_string(samples_per_surface), ">= 0");
  }
  positive("reach_scale", reach_scale);
  nonnegative("reach_slack", reach_slack);
  nonnegative("crouch", crouch);
  positive("step_length", step_length);
  if (!(heuristic_weight >= 1.0) || !std::isfinite(heuristic_weight)) {
    fail("heuristic_weight", std::to_string(heuristic_weight), "a finite value >= 1");
  }
  nonnegative("goal_tolerance", goal_tolerance);
  nonnegative("goal_yaw_tolerance", goal_yaw_tolerance);
  positive("grid_step", grid_step);
  nonnegative("polish_below", polish_below);
  nonnegative("edge_margin", edge_margin);
  nonnegative("com_lead", com_lead);
  nonnegative("hand_across_below", hand_across_below);
  if (max_posture_calls < 1) fail("max_posture_calls", std::to_string(max_posture_calls), ">= 1");
  if (max_expansions < 1) fail("max_expansions", std::to_string(max_expansions), ">= 1");
  for (const auto& [name, yaw] : default_yaw) {
    if (!std::isfinite(yaw)) fail("default_yaw." + name, std::to_string(yaw), "a finite angle");
  }
  posture.validate();
}

ContactPlanner::ContactPlanner(const robot::RobotModel& model, const robot::Scene& scene,
                               ContactPlannerConfig config)
    : model_(model), scene_(scene), config_(std::move(config)),
      generator_(model, scene, config_.posture),
      polisher_(model, scene, [this] {
        PostureGeneratorConfig c = config_.posture;
        const PostureGeneratorConfig defaults;
        c.weight_position = std::max(c.weight_position, defaults.weight_position);
        c.weight_orientation = std::max(c.weight_orientation, defaults.weight_orientation);
        return c;
      }()) {
  config_.validate();
  const robot::KinematicTree& tree = generator_.tree();
  // Movable child joints per link: a limb starts below a link where the tree branches.
  std::map<std::string, int> movable_children;
  std::map<std::string, const robot::JointInfo*> joint_into;
  for (const robot::JointInfo& j : model.joints) {
    joint_into[j.child_link] = &j;
    if (j.type != robot::JointInfo::Type::Fixed) {
      ++movable_children[j.parent_link];
    }
  }
  const Posture ref = scene_posture();
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(ref.base, ref.joints, poses);
  const ContactState init = initial_state(model, scene, tree, ref);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Contact& c : init.contacts) {
    centre += contact_point(scene, c);
  }
  if (!init.contacts.empty()) {
    centre /= static_cast<double>(init.contacts.size());
  }
  const Eigen::Matrix3d to_heading = yaw_rotation(-heading_of(ref.base));
  for (const std::string& name : config_.robot_surfaces) {
    const robot::ContactSurface* rs = robot::find_surface(model.surfaces, name);
    if (rs == nullptr) {
      throw std::invalid_argument("ContactPlannerConfig.robot_surfaces: unknown robot surface '" +
                                  name + "' of robot '" + model.name + "'");
    }
    Limb limb;
    limb.length = rs->pose.translation().norm();
    std::string link = rs->frame;
    while (true) {
      const auto it = joint_into.find(link);
      if (it == joint_into.end()) {
        break;  // the root link itself
      }
      const std::string& parent = it->second->parent_link;
      if (parent == model.root_link() || movable_children[parent] >= 2) {
        break;
      }
      limb.length += it->second->origin.translation().norm();
      link = parent;
    }
    limb.root_link = tree.link_index(link);
    if (const auto own = joint_into.find(rs->frame); own != joint_into.end()) {
      const std::vector<std::string>& names = model.actuated_joints;
      const auto it = std::find(names.begin(), names.end(), own->second->name);
      if (it != names.end() && std::isfinite(own->second->lower) &&
          std::isfinite(own->second->upper)) {
        limb.last_joint = static_cast<int>(it - names.begin());
        limb.last_lower = own->second->lower;
        limb.last_upper = own->second->upper;
      }
    }
    limb.offset = to_heading * (poses[limb.root_link].translation() - centre);
    limb.can_crouch = poses[limb.root_link].translation().z() >
                      poses[tree.link_index(model.root_link())].translation().z() + 1e-6;
    limbs_[name] = limb;
  }
}

Posture ContactPlanner::facing_start(const Posture& parent, const Contact& added) const {
  const Limb& limb = limbs_.at(added.robot_surface);
  if (limb.last_joint < 0) return parent;
  const robot::KinematicTree& tree = generator_.tree();
  const robot::ContactSurface& rs = model_.surface(added.robot_surface);
  const std::size_t link = tree.link_index(rs.frame);
  const Eigen::Vector3d normal = scene_.surface_in_world(added.scene_surface).linear().col(2);
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  auto facing = [&](const Posture& p) {  // -1: the robot surface faces the scene surface
    tree.forward(p.base, p.joints, poses);
    return (poses[link] * rs.pose).linear().col(2).dot(normal);
  };
  Posture best = parent;
  double best_dot = facing(parent);
  Posture p = parent;
  constexpr int kSamples = 16;
  for (int k = 0; k <= kSamples; ++k) {
    p.joints[limb.last_joint] =
        limb.last_lower + (limb.last_upper - limb.last_lower) * static_cast<double>(k) / kSamples;
    const double d = facing(p);
    if (d < best_dot - 1e-9) {
      best_dot = d;
      best = p;
    }
  }
  return best;
}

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
    if (std::find(config_.robot_surfaces.begin(), config_.robot_surfaces.end(),
                  g.robot_surface) == config_.robot_surfaces.end() &&
        initial.find(g.robot_surface) == nullptr) {
      throw std::invalid_argument("goal state: robot surface '" + g.robot_surface +
                                  "' is not among the planner's robot_surfaces");
    }
  }
  const robot::KinematicTree& tree = generator_.tree();
  const double tol = config_.goal_tolerance;

  auto matches = [&](const Contact& c, const Contact& g) {
    if (c.robot_surface != g.robot_surface || c.scene_surface != g.scene_surface) return false;
    if (has_position(g) && (c.position - g.position).norm() > tol + 1e-12) return false;
    if (std::isfinite(g.yaw) &&
        std::abs(std::remainder(c.yaw - g.yaw, 2.0 * M_PI)) > config_.goal_yaw_tolerance) {
      return false;
    }
    return true;
  };
  auto is_goal = [&](const ContactState& s) {
    if (s.contacts.size() != goal.contacts.size()) return false;
    for (const Contact& g : goal.contacts) {
      const Contact* c = s.find(g.robot_surface);
      if (c == nullptr || !matches(*c, g)) return false;
    }
    return true;
  };
  // Lower bound (up to the step length) of the transitions left: a misplaced goal contact needs
  // a remove and an add per step_length of travel, a free one an add (after its steps), a
  // contact not in the goal a remove.
  auto heuristic = [&](const Node& n) {
    double h = 0.0;
    for (const Contact& g : goal.contacts) {
      const Contact* c = n.state.find(g.robot_surface);
      if (c != nullptr) {
        if (matches(*c, g)) continue;
        const double d = goal_distance(scene_, contact_point(scene_, *c), g);
        h += 2.0 * std::max(1.0, (d - tol) / config_.step_length);
      } else {
        const auto last = n.last_point.find(g.robot_surface);
        const double d =
            last == n.last_point.end() ? 0.0 : goal_distance(scene_, last->second, g);
        h += 1.0 + 2.0 * std::max(0.0, (d - tol) / config_.step_length - 1.0);
      }
    }
    for (const Contact& c : n.state.contacts) {
      bool in_goal = false;
      for (const Contact& g : goal.contacts) in_goal |= g.robot_surface == c.robot_surface;
      if (!in_goal) h += 1.0;
    }
    return h;
  };

  PlanningResult out;
  std::vector<Node> nodes;
  std::set<std::string> seen;
  std::priority_queue<OpenEntry> open;
  std::mt19937_64 rng(config_.seed);
  auto push = [&](Node n) {
    const std::string key = n.state.key();
    if (!seen.insert(key).second) return;
    n.h = heuristic(n);
    const int id = static_cast<int>(nodes.size());
    double stride = 0.0;
    if (n.kind == TransitionKind::Add && n.parent >= 0) {
      const auto last = nodes[static_cast<std::size_t>(n.parent)].last_point.find(n.moved);
      if (last != nodes[static_cast<std::size_t>(n.parent)].last_point.end()) {
        stride = (n.last_point.at(n.moved) - last->second).norm();
      }
    }
    open.push({n.g + config_.heuristic_weight * n.h, n.h, stride, id});
    nodes.push_back(std::move(n));
    ++out.generated;
  };
  {
    Node root;
    root.state = initial;
    root.loaded.assign(initial.contacts.size(), true);
    for (const Contact& c : initial.contacts) {
      root.last_point[c.robot_surface] = contact_point(scene_, c);
    }
    push(std::move(root));
  }

  // Candidate placements of free robot surface `name` while `n`'s contacts hold the robot.
  auto add_children = [&](int id) {
    const Node n = nodes[static_cast<std::size_t>(id)];  // a copy: push() grows `nodes`
    if (static_cast<int>(n.state.contacts.size()) >= config_.max_contacts) return;
    // The limb offsets were measured from the soles' centre: a hand on a rail (a limb rooted
    // above the root link) does not say where the hips are, so it counts only without any other.
    Eigen::Vector3d support = Eigen::Vector3d::Zero();
    int supporting = 0;
    for (int pass = 0; pass < 2 && supporting == 0; ++pass) {
      for (const Contact& c : n.state.contacts) {
        const auto limb = limbs_.find(c.robot_surface);
        const bool high = limb != limbs_.end() && limb->second.can_crouch;
        if (pass == 1 || !high) {
          support += contact_point(scene_, c);
          ++supporting;
        }
      }
    }
    support /= static_cast<double>(supporting);
    const double heading = heading_of(n.result.posture.base);
    for (const std::string& name : config_.robot_surfaces) {
      if (n.state.find(name) != nullptr) continue;
      const Limb& limb = limbs_.at(name);
      const robot::ContactSurface& rs = model_.surface(name);
      const Eigen::Vector3d anchor = support + yaw_rotation(heading) * limb.offset;
      const double reach = config_.reach_scale * limb.length + config_.reach_slack;
      const double crouch = limb.can_crouch ? config_.crouch : 0.0;
      const Contact* goal_contact = goal.find(name);
      for (const robot::ContactSurface& ss : scene_.surfaces) {
        const Eigen::Isometry3d sf = scene_.surface_in_world(ss.name);
        // Yaw: the goal's on the goal surface, else the default relative to the robot heading.
        // (A goal yaw on another surface is carried over in world terms: the soles keep the
        // heading they will have at the goal.)
        // A hand without a goal yaw goes across a rail (see hand_across_below).
        double yaw = 0.0;
        const bool goal_yaw = goal_contact != nullptr && std::isfinite(goal_contact->yaw);
        if (goal_yaw && goal_contact->scene_surface == ss.name) {
          yaw = goal_contact->yaw;
        } else if (!goal_yaw && limb.can_crouch &&
                   std::min(ss.half_x, ss.half_y) < config_.hand_across_below) {
          const Eigen::Vector3d a = sf.inverse() * anchor;  // the limb root, surface frame
          yaw = ss.half_y <= ss.half_x ? (a.y() < 0.0 ? -0.5 * M_PI : 0.5 * M_PI)
                                       : (a.x() < 0.0 ? M_PI : 0.0);
        } else {
          double world_yaw = 0.0;
          if (goal_contact != nullptr && std::isfinite(goal_contact->yaw)) {
            world_yaw = goal_contact->yaw +
                        heading_of(scene_.surface_in_world(goal_contact->scene_surface));
          } else {
            const auto d = config_.default_yaw.find(name);
            world_yaw = heading + (d == config_.default_yaw.end() ? 0.0 : d->second);
          }
          yaw = std::remainder(world_yaw - heading_of(sf), 2.0 * M_PI);
        }
        // The whole robot surface must lie on the scene surface.
        const double cy = std::abs(std::cos(yaw)), sy = std::abs(std::sin(yaw));
        double hx = ss.half_x - (cy * rs.half_x + sy * rs.half_y);
        double hy = ss.half_y - (sy * rs.half_x + cy * rs.half_y);
        if (hx < 0.0 || hy < 0.0) continue;
        hx -= std::min(config_.edge_margin, hx);
        hy -= std::min(config_.edge_margin, hy);
        const Eigen::Vector3d a_local = sf.inverse() * anchor;
        if (std::abs(a_local.z()) > reach + crouch) continue;
        const double x0 = std::max(-hx, a_local.x() - reach), x1 = std::min(hx, a_local.x() + reach);
        const double y0 = std::max(-hy, a_local.y() - reach), y1 = std::min(hy, a_local.y() + reach);
        if (x0 > x1 || y0 > y1) continue;
        const auto corners = rs.corners_in_frame();
        auto usable = [&](const Eigen::Vector2d& p) {
          const Eigen::Vector3d w = sf * Eigen::Vector3d(p.x(), p.y(), 0.0);
          // Distance to the segment the limb root sweeps when the robot crouches.
          const double dz = std::clamp(anchor.z() - w.z(), 0.0, crouch);
          if ((w - (anchor - Eigen::Vector3d(0.0, 0.0, dz))).norm() > reach) return false;
          // The robot surface's footprint, lifted 1 cm off the scene surface, must not be inside
          // another scene body (e.g. a floor placement under the step).
          const Eigen::Isometry3d pose = scene_.goal_robot_surface_pose({name, ss.name, p, yaw});
          for (const Eigen::Vector3d& corner_in_link : corners) {
            const Eigen::Vector3d corner_in_surface = rs.pose.inverse() * corner_in_link;
            const Eigen::Vector3d q = pose * corner_in_surface + 0.01 * sf.linear().col(2);
            for (const robot::SceneBody& body : scene_.bodies) {
              if (body.name == ss.frame) continue;
              const Eigen::Vector3d b = body.pose.inverse() * q;
              if ((b.cwiseAbs() - body.half_extents).maxCoeff() < 0.01) return false;
            }
          }
          return true;
        };
        std::vector<Eigen::Vector2d> candidates;
        if (goal_contact != nullptr && goal_contact->scene_surface == ss.name &&
            has_position(*goal_contact) && std::abs(goal_contact->position.x()) <= hx &&
            std::abs(goal_contact->position.y()) <= hy && usable(goal_contact->position)) {
          candidates.push_back(goal_contact->position);
        }
        // Short-stride candidate: every point within the goal tolerance of the goal placement
        // reaches the goal; the one nearest where the surface last touched the scene (the
        // shortest stride; the open list's tie-break prefers it) instead of the far end of the
        // tolerance toward the goal, which stretches the swing leg.
        const auto last = n.last_point.find(name);
        if (goal_contact != nullptr && goal_contact->scene_surface == ss.name &&
            has_position(*goal_contact) && last != n.last_point.end()) {
          const Eigen::Vector2d from = (sf.inverse() * last->second).head<2>();
          const Eigen::Vector2d off = from - goal_contact->position;
          const double r = 0.999 * tol;
          Eigen::Vector2d p = off.norm() > r ? goal_contact->position + off * (r / off.norm())
                                             : from;
          p = p.cwiseMax(Eigen::Vector2d(-hx, -hy)).cwiseMin(Eigen::Vector2d(hx, hy));
          if ((p - goal_contact->position).norm() <= tol && usable(p)) candidates.push_back(p);
        }
        // Goal-directed candidate: the usable grid point nearest the goal (or, without a goal
        // for this surface, nearest the limb root: the most comfortable placement).
        {
          double best = std::numeric_limits<double>::infinity();
          Eigen::Vector2d best_p = Eigen::Vector2d::Zero();
          const double step = config_.grid_step;
          for (double x = x0; x <= x1 + 1e-12; x += step) {
            for (double y = y0; y <= y1 + 1e-12; y += step) {
              const Eigen::Vector2d p(x, y);
              const Eigen::Vector3d w = sf * Eigen::Vector3d(x, y, 0.0);
              const double score = goal_contact != nullptr ? goal_distance(scene_, w, *goal_contact)
                                                           : (w - anchor).norm();
              if (score < best - 1e-12 && usable(p)) {
                best = score;
                best_p = p;
              }
            }
          }
          if (std::isfinite(best)) candidates.push_back(best_p);
        }
        std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
        int accepted = 0;
        for (int t = 0; t < 20 * config_.samples_per_surface && accepted < config_.samples_per_surface;
             ++t) {
          const Eigen::Vector2d p(ux(rng), uy(rng));
          if (usable(p)) {
            candidates.push_back(p);
            ++accepted;
          }
        }
        for (const Eigen::Vector2d& p : candidates) {
          Node child;
          child.state = n.state.with({name, ss.name, p, yaw});
          child.parent = id;
          child.kind = TransitionKind::Add;
          child.moved = name;
          child.g = n.g + 1;
          child.loaded.assign(n.state.contacts.size(), true);
          child.loaded.push_back(false);
          child.last_point = n.last_point;
          child.last_point[name] = contact_point(scene_, child.state.contacts.back());
          push(std::move(child));
        }
      }
    }
  };
  auto remove_children = [&](int id) {
    const Node n = nodes[static_cast<std::size_t>(id)];  // a copy: push() grows `nodes`
    if (n.state.contacts.size() < 2) return;
    for (const Contact& c : n.state.contacts) {
      Node child;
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
  };

  int goal_id = -1;
  std::string stop_reason = "every reachable contact state was explored";
  while (!open.empty()) {
    if (out.posture_calls >= config_.max_posture_calls) {
      stop_reason = "posture-generator budget of " + std::to_string(config_.max_posture_calls) +
                    " calls exhausted";
      break;
    }
    if (out.explored >= config_.max_expansions) {
      stop_reason = "expansion budget of " + std::to_string(config_.max_expansions) +
                    " states exhausted";
      break;
    }
    const int id = open.top().id;
    open.pop();
    {
      Node& n = nodes[static_cast<std::size_t>(id)];
      // A hand add starts from the parent's posture with the palm already turned to its surface
      // (facing_start): from a hanging hand the solver tends to stop with the palm short of the
      // rail or the arm against it (handrail_high_step, seeds 1-4: without it 3 searches miss
      // the plan within 250 calls and one takes 195; with it all take 48-60).
      const Node& parent = nodes[static_cast<std::size_t>(std::max(n.parent, 0))];
      const Posture warm =
          n.parent < 0 ? initial_posture
          : n.kind == TransitionKind::Add && limbs_.at(n.moved).can_crouch
              ? facing_start(parent.result.posture, *n.state.find(n.moved))
              : parent.result.posture;
      std::vector<Contact> contacts = n.state.contacts;
      std::vector<bool> loaded = n.loaded;
      contacts.insert(contacts.end(), n.held.begin(), n.held.end());
      loaded.resize(contacts.size(), false);
      // A remove state: shift the weight with the freed contact still loaded, then unload it.
      const bool shift = n.kind == TransitionKind::Remove;
      n.result = generator_.solve(contacts, warm, loaded, shift);
      n.evaluated = true;
      ++out.posture_calls;
      if (!n.result.feasible && n.result.residuals.contact_position < config_.polish_below &&
          out.posture_calls < config_.max_posture_calls) {
        n.result = polisher_.solve(contacts, n.result.posture, loaded, false);
        ++out.posture_calls;
        ++out.polished;
      }
      n.feasible = n.result.feasible;
      {
        const PostureResiduals& r = n.result.residuals;
        std::ostringstream line;
        line << (n.feasible ? "ok   " : "FAIL ") << "g=" << n.g << " h=" << n.h << " "
             << (n.kind == TransitionKind::Add ? "add " : n.kind == TransitionKind::Remove ? "remove " : "")
             << n.moved << " -> " << n.state.key(1e-2) << " [pos " << r.contact_position << " m, force "
             << r.equilibrium_force << " N, moment " << r.equilibrium_moment << " Nm, torque "
             << r.torque_limit << " Nm, dist " << r.min_distance << " m " << r.closest_pair << ", "
             << n.result.solve_seconds << " s]";
        out.trace.push_back(line.str());
      }
      if (!n.feasible) {
        ++out.infeasible;
        if (n.parent < 0) {
          stop_reason = "the initial state has no feasible posture";
          break;
        }
        continue;
      }
      ++out.explored;
      if (is_goal(n.state)) {
        goal_id = id;
        break;
      }
    }
    remove_children(id);
    add_children(id);
  }

  // The path to the goal, or to the feasible state nearest the goal (lowest h, then fewest steps).
  int last = goal_id;
  if (last < 0) {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const Node& n = nodes[i];
      if (!n.feasible) continue;
      if (last < 0 || n.h < nodes[static_cast<std::size_t>(last)].h - 1e-12 ||
          (std::abs(n.h - nodes[static_cast<std::size_t>(last)].h) <= 1e-12 &&
           n.g < nodes[static_cast<std::size_t>(last)].g)) {
        last = static_cast<int>(i);
      }
    }
  }
  std::vector<int> path;
  for (int i = last; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) path.push_back(i);
  std::reverse(path.begin(), path.end());

  // CoM lead: a remove state followed by the add of the freed surface ahead of the support has
  // its CoM pulled com_lead toward that placement, and the add state is solved again from it
  // with the same pull (the controller holds the add state's CoM during the swing). A re-solve
  // that comes out infeasible keeps the search's posture.
  for (std::size_t j = 0; config_.com_lead > 0.0 && j + 1 < path.size(); ++j) {
    Node& r = nodes[static_cast<std::size_t>(path[j])];
    Node& a = nodes[static_cast<std::size_t>(path[j + 1])];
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
    auto resolve = [&](Node& n, const Posture& warm, bool shift) {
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
    if (resolve(r, nodes[static_cast<std::size_t>(r.parent)].result.posture, true)) {
      // The add state no higher than the weight shift: reaching for the placement with the
      // stance knee straightened raises the CoM (the stair: +3 cm) and the swing has less room.
      std::vector<Eigen::Isometry3d> poses(generator_.tree().num_links());
      generator_.tree().forward(r.result.posture.base, r.result.posture.joints, poses);
      target.z() = generator_.tree().center_of_mass(poses).z();
      resolve(a, r.result.posture, false);
    }
  }

  plans::ContactPlan& plan = out.plan;
  plan.plan_id = plan_id;
  plan.robot = model_.name;
  plan.scene = scene_.name;
  plan.joint_names = model_.actuated_joints;
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  for (int i : path) {
    const Node& n = nodes[static_cast<std::size_t>(i)];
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
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  plan.complete = goal_id >= 0;
  std::ostringstream report;
  if (plan.complete) {
    report << "goal reached in " << (path.size() - 1) << " transitions";
  } else {
    report << "goal NOT reached (" << stop_reason << "); best partial plan: "
           << (path.empty() ? 0 : path.size() - 1) << " transitions";
    if (last >= 0) {
      report << ", remaining heuristic " << nodes[static_cast<std::size_t>(last)].h;
      std::string missing;
      for (const Contact& g : goal.contacts) {
        const Contact* c = nodes[static_cast<std::size_t>(last)].state.find(g.robot_surface);
        if (c == nullptr || !matches(*c, g)) missing += (missing.empty() ? "" : ", ") +
                                                        g.robot_surface + " on " + g.scene_surface;
      }
      report << ", goal contacts not reached: " << missing;
    }
  }
  report << "; " << out.explored << " states explored, " << out.posture_calls
         << " posture-generator calls (" << out.polished << " polish, " << out.led
         << " CoM lead, " << out.infeasible
         << " infeasible states), " << out.generated
         << " states generated, " << out.seconds << " s";
  plan.report = report.str();
  return out;
}

}  // namespace mindstep::planner
