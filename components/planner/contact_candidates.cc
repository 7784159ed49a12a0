#include "planner/contact_candidates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/contact_heuristic.h"

namespace mindstep::planner {

namespace {

Eigen::Matrix3d yaw_rotation(double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

/// Everything placements() knows about one (free robot surface, scene surface) pair.
struct ContactCandidates::Slot {
  const std::string* name = nullptr;
  const Limb* limb = nullptr;
  const robot::ContactSurface* rs = nullptr;
  const robot::ContactSurface* ss = nullptr;
  const Contact* goal_contact = nullptr;  ///< the goal's contact of the robot surface, if any
  Eigen::Isometry3d sf = Eigen::Isometry3d::Identity();  ///< scene surface in world
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();      ///< limb root above the support, world
  double reach = 0.0, crouch = 0.0;                      ///< m
  double yaw = 0.0;                                      ///< rad, scene surface frame
  double hx = 0.0, hy = 0.0;  ///< m: half-sizes of the rectangle the surface centre may take
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;  ///< m: that rectangle within reach
  std::array<Eigen::Vector3d, 4> corners;         ///< robot surface corners, link frame
};

ContactCandidates::ContactCandidates(const robot::RobotModel& model, const robot::Scene& scene,
                                     const robot::KinematicTree& tree,
                                     const ContactPlannerConfig& config)
    : model_(model), scene_(scene), tree_(tree), config_(config) {
  // Movable child joints per link: a limb starts below a link where the tree branches.
  std::map<std::string, int> movable_children;
  std::map<std::string, const robot::JointInfo*> joint_into;
  for (const robot::JointInfo& j : model.joints) {
    joint_into[j.child_link] = &j;
    if (j.type != robot::JointInfo::Type::Fixed) {
      ++movable_children[j.parent_link];
    }
  }
  Posture ref;
  ref.base = scene.base_pose;
  ref.joints = tree.joint_vector(scene.posture);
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

Posture ContactCandidates::facing_start(const Posture& parent, const Contact& added) const {
  const Limb& limb = limbs_.at(added.robot_surface);
  if (limb.last_joint < 0) return parent;
  const robot::ContactSurface& rs = model_.surface(added.robot_surface);
  const std::size_t link = tree_.link_index(rs.frame);
  const Eigen::Vector3d normal = scene_.surface_in_world(added.scene_surface).linear().col(2);
  std::vector<Eigen::Isometry3d> poses(tree_.num_links());
  auto facing = [&](const Posture& p) {  // -1: the robot surface faces the scene surface
    tree_.forward(p.base, p.joints, poses);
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

Eigen::Vector3d ContactCandidates::support_centre(const ContactState& state) const {
  // The limb offsets were measured from the soles' centre: a hand on a rail (a limb rooted
  // above the root link) does not say where the hips are, so it counts only without any other.
  Eigen::Vector3d support = Eigen::Vector3d::Zero();
  int supporting = 0;
  for (int pass = 0; pass < 2 && supporting == 0; ++pass) {
    for (const Contact& c : state.contacts) {
      const auto limb = limbs_.find(c.robot_surface);
      const bool high = limb != limbs_.end() && limb->second.can_crouch;
      if (pass == 1 || !high) {
        support += contact_point(scene_, c);
        ++supporting;
      }
    }
  }
  support /= static_cast<double>(supporting);
  return support;
}

double ContactCandidates::placement_yaw(const Slot& slot, double heading) const {
  // The goal's on the goal surface, else the default relative to the robot heading. (A goal yaw
  // on another surface is carried over in world terms: the soles keep the heading they will
  // have at the goal.) A hand without a goal yaw goes across a rail (see hand_across_below).
  const Contact* goal_contact = slot.goal_contact;
  const robot::ContactSurface& ss = *slot.ss;
  const bool goal_yaw = goal_contact != nullptr && std::isfinite(goal_contact->yaw);
  if (goal_yaw && goal_contact->scene_surface == ss.name) {
    return goal_contact->yaw;
  }
  if (!goal_yaw && slot.limb->can_crouch &&
      std::min(ss.half_x, ss.half_y) < config_.hand_across_below) {
    const Eigen::Vector3d a = slot.sf.inverse() * slot.anchor;  // the limb root, surface frame
    return ss.half_y <= ss.half_x ? (a.y() < 0.0 ? -0.5 * M_PI : 0.5 * M_PI)
                                  : (a.x() < 0.0 ? M_PI : 0.0);
  }
  double world_yaw = 0.0;
  if (goal_contact != nullptr && std::isfinite(goal_contact->yaw)) {
    world_yaw =
        goal_contact->yaw + heading_of(scene_.surface_in_world(goal_contact->scene_surface));
  } else {
    const auto d = config_.default_yaw.find(*slot.name);
    world_yaw = heading + (d == config_.default_yaw.end() ? 0.0 : d->second);
  }
  return std::remainder(world_yaw - heading_of(slot.sf), 2.0 * M_PI);
}

bool ContactCandidates::usable(const Slot& slot, const Eigen::Vector2d& p) const {
  const Eigen::Isometry3d& sf = slot.sf;
  const Eigen::Vector3d w = sf * Eigen::Vector3d(p.x(), p.y(), 0.0);
  // Distance to the segment the limb root sweeps when the robot crouches.
  const double dz = std::clamp(slot.anchor.z() - w.z(), 0.0, slot.crouch);
  if ((w - (slot.anchor - Eigen::Vector3d(0.0, 0.0, dz))).norm() > slot.reach) return false;
  // The robot surface's footprint, lifted 1 cm off the scene surface, must not be inside
  // another scene body (e.g. a floor placement under the step).
  const Eigen::Isometry3d pose =
      scene_.goal_robot_surface_pose({*slot.name, slot.ss->name, p, slot.yaw});
  for (const Eigen::Vector3d& corner_in_link : slot.corners) {
    const Eigen::Vector3d corner_in_surface = slot.rs->pose.inverse() * corner_in_link;
    const Eigen::Vector3d q = pose * corner_in_surface + 0.01 * sf.linear().col(2);
    for (const robot::SceneBody& body : scene_.bodies) {
      if (body.name == slot.ss->frame) continue;
      const Eigen::Vector3d b = body.pose.inverse() * q;
      if ((b.cwiseAbs() - body.half_extents).maxCoeff() < 0.01) return false;
    }
  }
  return true;
}

void ContactCandidates::slot_placements(const Slot& slot,
                                        const std::map<std::string, Eigen::Vector3d>& last_point,
                                        std::mt19937_64& rng,
                                        std::vector<Eigen::Vector2d>& candidates) const {
  const Contact* goal_contact = slot.goal_contact;
  const double hx = slot.hx, hy = slot.hy, tol = config_.goal_tolerance;
  if (goal_contact != nullptr && goal_contact->scene_surface == slot.ss->name &&
      has_position(*goal_contact) && std::abs(goal_contact->position.x()) <= hx &&
      std::abs(goal_contact->position.y()) <= hy && usable(slot, goal_contact->position)) {
    candidates.push_back(goal_contact->position);
  }
  // Short-stride candidate: every point within the goal tolerance of the goal placement
  // reaches the goal; the one nearest where the surface last touched the scene (the
  // shortest stride; the open list's tie-break prefers it) instead of the far end of the
  // tolerance toward the goal, which stretches the swing leg.
  const auto last = last_point.find(*slot.name);
  if (goal_contact != nullptr && goal_contact->scene_surface == slot.ss->name &&
      has_position(*goal_contact) && last != last_point.end()) {
    const Eigen::Vector2d from = (slot.sf.inverse() * last->second).head<2>();
    const Eigen::Vector2d off = from - goal_contact->position;
    const double r = 0.999 * tol;
    Eigen::Vector2d p = off.norm() > r ? goal_contact->position + off * (r / off.norm()) : from;
    p = p.cwiseMax(Eigen::Vector2d(-hx, -hy)).cwiseMin(Eigen::Vector2d(hx, hy));
    if ((p - goal_contact->position).norm() <= tol && usable(slot, p)) candidates.push_back(p);
  }
  // Goal-directed candidate: the usable grid point nearest the goal (or, without a goal
  // for this surface, nearest the limb root: the most comfortable placement).
  {
    double best = std::numeric_limits<double>::infinity();
    Eigen::Vector2d best_p = Eigen::Vector2d::Zero();
    const double step = config_.grid_step;
    for (double x = slot.x0; x <= slot.x1 + 1e-12; x += step) {
      for (double y = slot.y0; y <= slot.y1 + 1e-12; y += step) {
        const Eigen::Vector2d p(x, y);
        const Eigen::Vector3d w = slot.sf * Eigen::Vector3d(x, y, 0.0);
        const double score = goal_contact != nullptr ? goal_distance(scene_, w, *goal_contact)
                                                     : (w - slot.anchor).norm();
        if (score < best - 1e-12 && usable(slot, p)) {
          best = score;
          best_p = p;
        }
      }
    }
    if (std::isfinite(best)) candidates.push_back(best_p);
  }
  std::uniform_real_distribution<double> ux(slot.x0, slot.x1), uy(slot.y0, slot.y1);
  int accepted = 0;
  for (int t = 0; t < 20 * config_.samples_per_surface && accepted < config_.samples_per_surface;
       ++t) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    if (usable(slot, p)) {
      candidates.push_back(p);
      ++accepted;
    }
  }
}

std::vector<Contact> ContactCandidates::placements(
    const ContactState& state, double heading, const ContactState& goal,
    const std::map<std::string, Eigen::Vector3d>& last_point, std::mt19937_64& rng) const {
  std::vector<Contact> out;
  if (static_cast<int>(state.contacts.size()) >= config_.max_contacts) return out;
  const Eigen::Vector3d support = support_centre(state);
  for (const std::string& name : config_.robot_surfaces) {
    if (state.find(name) != nullptr) continue;
    Slot slot;
    slot.name = &name;
    slot.limb = &limbs_.at(name);
    slot.rs = &model_.surface(name);
    slot.anchor = support + yaw_rotation(heading) * slot.limb->offset;
    slot.reach = config_.reach_scale * slot.limb->length + config_.reach_slack;
    slot.crouch = slot.limb->can_crouch ? config_.crouch : 0.0;
    slot.goal_contact = goal.find(name);
    const robot::ContactSurface& rs = *slot.rs;
    for (const robot::ContactSurface& ss : scene_.surfaces) {
      slot.ss = &ss;
      slot.sf = scene_.surface_in_world(ss.name);
      slot.yaw = placement_yaw(slot, heading);
      // The whole robot surface must lie on the scene surface.
      const double cy = std::abs(std::cos(slot.yaw)), sy = std::abs(std::sin(slot.yaw));
      double hx = ss.half_x - (cy * rs.half_x + sy * rs.half_y);
      double hy = ss.half_y - (sy * rs.half_x + cy * rs.half_y);
      if (hx < 0.0 || hy < 0.0) continue;
      hx -= std::min(config_.edge_margin, hx);
      hy -= std::min(config_.edge_margin, hy);
      const Eigen::Vector3d a_local = slot.sf.inverse() * slot.anchor;
      if (std::abs(a_local.z()) > slot.reach + slot.crouch) continue;
      slot.hx = hx;
      slot.hy = hy;
      slot.x0 = std::max(-hx, a_local.x() - slot.reach);
      slot.x1 = std::min(hx, a_local.x() + slot.reach);
      slot.y0 = std::max(-hy, a_local.y() - slot.reach);
      slot.y1 = std::min(hy, a_local.y() + slot.reach);
      if (slot.x0 > slot.x1 || slot.y0 > slot.y1) continue;
      slot.corners = rs.corners_in_frame();
      std::vector<Eigen::Vector2d> candidates;
      slot_placements(slot, last_point, rng, candidates);
      for (const Eigen::Vector2d& p : candidates) out.push_back({name, ss.name, p, slot.yaw});
    }
  }
  return out;
}

}  // namespace mindstep::planner
