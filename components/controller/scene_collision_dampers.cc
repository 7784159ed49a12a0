#include "controller/scene_collision_dampers.h"

#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "controller/config_check.h"
#include "controller/damper_parameters.h"
#include "controller/shape_box_distance.h"
#include "robot/collision_geometry.h"
#include "robot/fcl_geometry.h"

namespace mindstep::controller {

void SceneCollisionConfig::validate() const {
  validate_damper_parameters("SceneCollisionConfig", influence_distance, safety_distance, gain,
                             max_acceleration);
  require_field(
      "SceneCollisionConfig",
      std::isfinite(landing_cone) && landing_cone > 0.0 && landing_cone < 0.5 * std::numbers::pi,
      "landing_cone", landing_cone, "in (0, pi/2) rad");
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].empty()) {
      throw std::invalid_argument("SceneCollisionConfig.links[" + std::to_string(i) +
                                  "] is empty: expected a robot link name");
    }
  }
}

void SceneCollisionDampers::Exclusions::clear() { std::fill(mask_.begin(), mask_.end(), kNone); }

void SceneCollisionDampers::Exclusions::exclude(int slot, int body) {
  if (slot < 0 || slot >= num_slots_ || body < 0 || body >= num_bodies_) return;
  mask_[static_cast<std::size_t>(slot * num_bodies_ + body)] = kExcluded;
}

bool SceneCollisionDampers::Exclusions::excluded(int slot, int body) const {
  if (slot < 0 || slot >= num_slots_ || body < 0 || body >= num_bodies_) return false;
  return mask_[static_cast<std::size_t>(slot * num_bodies_ + body)] == kExcluded;
}

int SceneCollisionDampers::Exclusions::landing(int slot, int body) const {
  if (slot < 0 || slot >= num_slots_ || body < 0 || body >= num_bodies_) return kNone;
  const int code = mask_[static_cast<std::size_t>(slot * num_bodies_ + body)];
  return code >= 0 ? code : kNone;
}

struct SceneCollisionDampers::Impl {
  struct Shape {
    int slot = -1;  // checked-link slot
    int link = -1;  // SimbodyRobot link index
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    std::shared_ptr<fcl::CollisionGeometry<double>> geometry;
    double radius = 0.0;  // bounding sphere about the shape origin, m
  };
  struct Body {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d inverse = Eigen::Isometry3d::Identity();
    Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
    fcl::Transform3d transform = fcl::Transform3d::Identity();
    std::shared_ptr<fcl::CollisionGeometry<double>> geometry;
  };
  std::vector<std::string> link_names;  // per slot
  std::vector<std::string> body_names;  // per body
  std::vector<Shape> shapes;
  std::vector<Body> bodies;
  std::vector<int> surface_slot;  // per model.surfaces entry: slot of its link, -1 if unchecked
  std::vector<int> surface_body;  // per scene.surfaces entry: index of its body
  std::vector<Eigen::Vector3d> surface_inward;  // per scene.surfaces entry: −normal, world
  double cos_landing_cone = 0.0;
  std::vector<RowInfo> rows;  // one per shape pair, filled by assemble()
  int num_rows = 0;
  // Frame Jacobian of each checked link at its origin, computed at most once per assemble():
  // SimbodyRobot::frame_jacobian costs ~10 µs for HRP-2, against < 1 µs for an FCL query, and the
  // row at any witness point p of the link follows from it (v_p = v_o + ω × (p − o)).
  std::vector<Eigen::MatrixXd> link_jacobians;  // per slot, 6 x nv
  std::vector<unsigned char> jacobian_ready;    // per slot, this assemble()
};

SceneCollisionDampers::SceneCollisionDampers(const robot::RobotModel& model,
                                             const dynamics::SimbodyRobot& robot,
                                             const robot::Scene& scene,
                                             const SceneCollisionConfig& config)
    : impl_(std::make_unique<Impl>()), config_(config) {
  config_.validate();
  Impl& m = *impl_;
  const std::vector<robot::CollisionShape> all = robot::collision_shapes(model);
  if (config_.links.empty()) {
    // Every link with at least one primitive shape, in the URDF order of collision_shapes().
    for (const robot::CollisionShape& s : all) {
      if (s.type == robot::CollisionShape::Type::Mesh) continue;
      if (std::find(m.link_names.begin(), m.link_names.end(), s.link) == m.link_names.end()) {
        m.link_names.push_back(s.link);
      }
    }
  } else {
    for (std::size_t i = 0; i < config_.links.size(); ++i) {
      const std::string& link = config_.links[i];
      const std::string where =
          "SceneCollisionConfig.links[" + std::to_string(i) + "] = '" + link + "'";
      if (!model.has_link(link)) {
        throw std::invalid_argument(where + ": no such link in robot '" + model.name + "'");
      }
      if (std::find(m.link_names.begin(), m.link_names.end(), link) != m.link_names.end()) {
        throw std::invalid_argument(where + ": listed twice");
      }
      const bool primitive = std::any_of(all.begin(), all.end(), [&](const auto& s) {
        return s.link == link && s.type != robot::CollisionShape::Type::Mesh;
      });
      if (!primitive) {
        throw std::invalid_argument(where +
                                    ": the link has no box, cylinder or sphere collision shape");
      }
      m.link_names.push_back(link);
    }
  }
  for (int slot = 0; slot < static_cast<int>(m.link_names.size()); ++slot) {
    const std::string& link = m.link_names[static_cast<std::size_t>(slot)];
    for (const robot::CollisionShape& s : all) {
      if (s.link != link) continue;
      auto geometry = robot::fcl_geometry(s);
      if (!geometry) continue;  // mesh: FCL has no primitive for it
      m.shapes.push_back({slot, robot.link_index(s.link), s.origin, std::move(geometry),
                          robot::bounding_radius(s)});
    }
  }
  for (const robot::SceneBody& b : scene.bodies) {
    Impl::Body body;
    body.pose = b.pose;
    body.inverse = b.pose.inverse();
    body.half_extents = b.half_extents;
    body.transform = fcl::Transform3d(b.pose.matrix());
    body.geometry = robot::fcl_geometry(b);
    m.bodies.push_back(std::move(body));
    m.body_names.push_back(b.name);
  }
  for (const robot::ContactSurface& s : model.surfaces) {
    m.surface_slot.push_back(link_slot(s.frame));
  }
  for (const robot::ContactSurface& s : scene.surfaces) {
    m.surface_body.push_back(body_index(s.frame));
    m.surface_inward.push_back(-scene.surface_in_world(s.name).linear().col(2));
  }
  m.cos_landing_cone = std::cos(config_.landing_cone);
  m.rows.resize(m.shapes.size() * m.bodies.size());
  m.link_jacobians.assign(m.link_names.size(), Eigen::MatrixXd::Zero(6, robot.num_velocities()));
  m.jacobian_ready.assign(m.link_names.size(), 0);
}

SceneCollisionDampers::~SceneCollisionDampers() = default;

int SceneCollisionDampers::num_shape_pairs() const {
  return static_cast<int>(impl_->shapes.size() * impl_->bodies.size());
}

int SceneCollisionDampers::num_links() const { return static_cast<int>(impl_->link_names.size()); }

int SceneCollisionDampers::num_bodies() const { return static_cast<int>(impl_->bodies.size()); }

int SceneCollisionDampers::link_slot(std::string_view link) const {
  const auto& names = impl_->link_names;
  const auto it = std::find(names.begin(), names.end(), link);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

int SceneCollisionDampers::body_index(std::string_view body) const {
  const auto& names = impl_->body_names;
  const auto it = std::find(names.begin(), names.end(), body);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

SceneCollisionDampers::Exclusions SceneCollisionDampers::make_exclusions() const {
  Exclusions e;
  e.num_slots_ = num_links();
  e.num_bodies_ = num_bodies();
  e.mask_.assign(static_cast<std::size_t>(e.num_slots_ * e.num_bodies_), Exclusions::kNone);
  return e;
}

void SceneCollisionDampers::check_surfaces(int robot_surface, int scene_surface) const {
  if (robot_surface < 0 || robot_surface >= static_cast<int>(impl_->surface_slot.size())) {
    throw std::out_of_range("SceneCollisionDampers: robot surface index " +
                            std::to_string(robot_surface) + " outside [0, " +
                            std::to_string(impl_->surface_slot.size()) + ")");
  }
  if (scene_surface < 0 || scene_surface >= static_cast<int>(impl_->surface_body.size())) {
    throw std::out_of_range("SceneCollisionDampers: scene surface index " +
                            std::to_string(scene_surface) + " outside [0, " +
                            std::to_string(impl_->surface_body.size()) + ")");
  }
}

void SceneCollisionDampers::exclude_contact(Exclusions& exclusions, int robot_surface,
                                            int scene_surface) const {
  check_surfaces(robot_surface, scene_surface);
  exclusions.exclude(impl_->surface_slot[static_cast<std::size_t>(robot_surface)],
                     impl_->surface_body[static_cast<std::size_t>(scene_surface)]);
}

void SceneCollisionDampers::allow_landing(Exclusions& exclusions, int robot_surface,
                                          int scene_surface) const {
  check_surfaces(robot_surface, scene_surface);
  const int slot = impl_->surface_slot[static_cast<std::size_t>(robot_surface)];
  const int body = impl_->surface_body[static_cast<std::size_t>(scene_surface)];
  if (slot < 0 || slot >= exclusions.num_slots_ || body < 0 || body >= exclusions.num_bodies_) {
    return;
  }
  int& code = exclusions.mask_[static_cast<std::size_t>(slot * exclusions.num_bodies_ + body)];
  if (code != Exclusions::kExcluded) code = scene_surface;
}

int SceneCollisionDampers::assemble(const dynamics::SimbodyRobot& robot,
                                    const Eigen::Ref<const Eigen::VectorXd>& nu, double dt,
                                    const Exclusions& exclusions, Eigen::Ref<Eigen::MatrixXd> C,
                                    Eigen::Ref<Eigen::VectorXd> lower) {
  if (exclusions.num_slots_ != num_links() || exclusions.num_bodies_ != num_bodies()) {
    throw std::invalid_argument(
        "SceneCollisionDampers::assemble: exclusion mask not made by this object's "
        "make_exclusions()");
  }
  Impl& m = *impl_;
  m.num_rows = 0;
  std::fill(m.jacobian_ready.begin(), m.jacobian_ready.end(), static_cast<unsigned char>(0));
  const double di = config_.influence_distance;
  const double ds = config_.safety_distance;
  closest_ = ClosestPair{};
  int rows = 0;
  auto note = [&](const Impl::Shape& s, int body, double d) {
    if (d < closest_.distance) {
      closest_.distance = d;
      closest_.link = &m.link_names[static_cast<std::size_t>(s.slot)];
      closest_.body = &m.body_names[static_cast<std::size_t>(body)];
    }
  };
  // Shape-major, so that each link pose is computed once per shape, not once per body.
  for (const Impl::Shape& s : m.shapes) {
    const Eigen::Isometry3d pose = robot.link_pose(s.link);
    const Eigen::Isometry3d shape = pose * s.origin;
    for (int b = 0; b < static_cast<int>(m.bodies.size()); ++b) {
      if (exclusions.excluded(s.slot, b)) continue;
      const Impl::Body& body = m.bodies[static_cast<std::size_t>(b)];
      // Distance from the bounding sphere to the box (exact for the sphere, so a lower bound for
      // the shape): a box of the size of the floor would defeat a sphere-sphere test.
      const Eigen::Vector3d c = body.inverse * shape.translation();
      const Eigen::Vector3d outside = (c.cwiseAbs() - body.half_extents).cwiseMax(0.0);
      const double bound = outside.norm() - s.radius;
      if (bound >= di) {
        note(s, b, bound);
        continue;
      }
      // Signed: a standing sole or a foot landing slightly into a box still gets a meaningful
      // separating direction. shape_box_distance never aborts in penetration (FCL's EPA can).
      ShapeBoxDistance result;
      if (!shape_box_distance(*s.geometry, shape, *body.geometry, body.pose, body.half_extents,
                              result)) {
        continue;
      }
      const double d = result.distance;
      if (d >= di) {
        note(s, b, d);
        continue;
      }
      const Eigen::Vector3d& p = result.on_shape;
      // n points from the link toward the box, so that d = nᵀ(q − p) on both sides of contact.
      const Eigen::Vector3d& n = result.direction;
      // A landing foot coming down onto its goal surface: no row, and not "the closest pair".
      const int landing = exclusions.landing(s.slot, b);
      if (landing >= 0 &&
          n.dot(m.surface_inward[static_cast<std::size_t>(landing)]) >= m.cos_landing_cone) {
        continue;
      }
      note(s, b, d);
      const std::size_t slot = static_cast<std::size_t>(s.slot);
      Eigen::MatrixXd& J = m.link_jacobians[slot];
      if (!m.jacobian_ready[slot]) {
        robot.frame_jacobian(s.link, Eigen::Vector3d::Zero(), J);
        m.jacobian_ready[slot] = 1;
      }
      const Eigen::Vector3d local = pose.inverse() * p;
      const Eigen::Vector3d bias = robot.frame_bias_acceleration(s.link, local).head<3>();
      // −nᵀ v_p = −nᵀ v_o − (r × n)ᵀ ω, r = p − o.
      const Eigen::Vector3d r_cross_n = (p - pose.translation()).cross(n);
      auto row = C.row(rows);
      row.noalias() = -n.transpose() * J.topRows<3>();
      row.noalias() -= r_cross_n.transpose() * J.bottomRows<3>();
      const double d_dot = row.dot(nu);
      // ḋ + Δt (C nudot − nᵀ J̇ nu) ≥ −ξ (d − d_s)/(d_i − d_s).
      const double wanted = (-config_.gain * (d - ds) / (di - ds) - d_dot) / dt + n.dot(bias);
      lower[rows] = std::min(wanted, config_.max_acceleration);
      RowInfo& info = m.rows[static_cast<std::size_t>(rows)];
      info.link = &m.link_names[static_cast<std::size_t>(s.slot)];
      info.body = &m.body_names[static_cast<std::size_t>(b)];
      info.distance = d;
      info.link_point = p;
      info.body_point = result.on_box;
      info.normal = n;
      ++rows;
      m.num_rows = rows;
    }
  }
  return rows;
}

const SceneCollisionDampers::RowInfo& SceneCollisionDampers::row_info(int k) const {
  if (k < 0 || k >= impl_->num_rows) {
    throw std::out_of_range("SceneCollisionDampers::row_info: row " + std::to_string(k) +
                            " outside [0, " + std::to_string(impl_->num_rows) + ")");
  }
  return impl_->rows[static_cast<std::size_t>(k)];
}

}  // namespace mindstep::controller
