#include "planner/contact_state.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "robot/kinematics.h"

namespace mindstep::planner {

const Contact* ContactState::find(const std::string& robot_surface) const {
  for (const Contact& c : contacts) {
    if (c.robot_surface == robot_surface) {
      return &c;
    }
  }
  return nullptr;
}

ContactState ContactState::with(const Contact& contact) const {
  if (find(contact.robot_surface) != nullptr) {
    throw std::invalid_argument("ContactState::with: robot surface '" + contact.robot_surface +
                                "' is already in contact");
  }
  ContactState s = *this;
  s.contacts.push_back(contact);
  return s;
}

ContactState ContactState::without(const std::string& robot_surface) const {
  ContactState s;
  for (const Contact& c : contacts) {
    if (c.robot_surface != robot_surface) {
      s.contacts.push_back(c);
    }
  }
  if (s.contacts.size() == contacts.size()) {
    throw std::invalid_argument("ContactState::without: robot surface '" + robot_surface +
                                "' is not in contact");
  }
  return s;
}

std::string ContactState::key(double resolution) const {
  std::vector<const Contact*> sorted;
  for (const Contact& c : contacts) {
    sorted.push_back(&c);
  }
  std::sort(sorted.begin(), sorted.end(),
            [](const Contact* a, const Contact* b) { return a->robot_surface < b->robot_surface; });
  std::ostringstream out;
  auto q = [resolution](double v) { return std::llround(v / resolution); };
  for (const Contact* c : sorted) {
    out << c->robot_surface << '@' << c->scene_surface << '(' << q(c->position.x()) << ','
        << q(c->position.y()) << ',' << q(std::remainder(c->yaw, 2.0 * M_PI)) << ");";
  }
  return out.str();
}

Contact placement_from_pose(const robot::Scene& scene, const std::string& robot_surface,
                            const std::string& scene_surface,
                            const Eigen::Isometry3d& robot_surface_in_world) {
  const Eigen::Isometry3d local =
      scene.surface_in_world(scene_surface).inverse() * robot_surface_in_world;
  Contact c;
  c.robot_surface = robot_surface;
  c.scene_surface = scene_surface;
  c.position = local.translation().head<2>();
  // Robot surface x axis in the scene surface frame; its yaw about the scene normal.
  const Eigen::Vector3d x = local.linear().col(0);
  c.yaw = std::atan2(x.y(), x.x());
  return c;
}

ContactState initial_state(const robot::RobotModel& model, const robot::Scene& scene,
                           const robot::KinematicTree& tree, const Posture& posture) {
  std::vector<Eigen::Isometry3d> poses(tree.num_links());
  tree.forward(posture.base, posture.joints, poses);
  ContactState s;
  for (const robot::InitialContact& ic : scene.initial_contacts) {
    const robot::ContactSurface& rs = model.surface(ic.robot_surface);
    s.contacts.push_back(placement_from_pose(scene, ic.robot_surface, ic.scene_surface,
                                             poses[tree.link_index(rs.frame)] * rs.pose));
  }
  return s;
}

void check_state(const ContactState& state, const robot::RobotModel& model,
                 const robot::Scene& scene, const std::string& what, bool allow_any) {
  if (state.contacts.empty()) {
    throw std::invalid_argument(what + ": no contact");
  }
  for (std::size_t i = 0; i < state.contacts.size(); ++i) {
    const Contact& c = state.contacts[i];
    const std::string where = what + ": contact " + std::to_string(i) + " (" + c.robot_surface +
                              " on " + c.scene_surface + ")";
    if (robot::find_surface(model.surfaces, c.robot_surface) == nullptr) {
      throw std::invalid_argument(where + ": unknown robot surface '" + c.robot_surface +
                                  "' of robot '" + model.name + "'");
    }
    const robot::ContactSurface* ss = robot::find_surface(scene.surfaces, c.scene_surface);
    if (ss == nullptr) {
      throw std::invalid_argument(where + ": unknown scene surface '" + c.scene_surface +
                                  "' in scene '" + scene.name + "'");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (state.contacts[j].robot_surface == c.robot_surface) {
        throw std::invalid_argument(where + ": robot surface used twice");
      }
    }
    const double x = c.position.x(), y = c.position.y();
    const bool any = allow_any && (std::isnan(x) || std::isnan(y));
    if (!any) {
      if (!std::isfinite(x) || !std::isfinite(y)) {
        throw std::invalid_argument(where + ": non-finite placement (" + std::to_string(x) + ", " +
                                    std::to_string(y) + ")");
      }
      if (std::abs(x) > ss->half_x + 1e-9 || std::abs(y) > ss->half_y + 1e-9) {
        throw std::invalid_argument(
            where + ": placement (" + std::to_string(x) + ", " + std::to_string(y) +
            ") m is outside the surface (|x| <= " + std::to_string(ss->half_x) +
            ", |y| <= " + std::to_string(ss->half_y) + ")");
      }
    }
    if (!(allow_any && std::isnan(c.yaw)) && !std::isfinite(c.yaw)) {
      throw std::invalid_argument(where + ": non-finite yaw " + std::to_string(c.yaw));
    }
  }
}

}  // namespace mindstep::planner
