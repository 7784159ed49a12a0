#include "plant/contact_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "dynamics/simbody_robot_internals.h"
#include "robot/collision_geometry.h"

namespace mindstep::plant {
namespace {

SimTK::Vec3 to_vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

SimTK::Transform to_transform(const Eigen::Isometry3d& X) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = X.linear()(i, j);
  }
  return SimTK::Transform(SimTK::Rotation(m), to_vec3(X.translation()));
}

void require_positive(double value, const std::string& field) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument("ContactConfig." + field + ": " + std::to_string(value) +
                                " (expected a finite value > 0)");
  }
}

// Corners, edge midpoints and face centres of a box (26 points), box frame.
std::vector<Eigen::Vector3d> box_points(const Eigen::Vector3d& half) {
  std::vector<Eigen::Vector3d> out;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      for (int k = -1; k <= 1; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        out.emplace_back(i * half.x(), j * half.y(), k * half.z());
      }
    }
  }
  return out;
}

// Rims of both caps and of the middle section (8 each) plus the cap centres, shape frame (z axis).
std::vector<Eigen::Vector3d> cylinder_points(double radius, double length) {
  std::vector<Eigen::Vector3d> out;
  for (const double z : {-0.5 * length, 0.0, 0.5 * length}) {
    for (int a = 0; a < 8; ++a) {
      const double t = a * M_PI / 4.0;
      out.emplace_back(radius * std::cos(t), radius * std::sin(t), z);
    }
  }
  out.emplace_back(0.0, 0.0, -0.5 * length);
  out.emplace_back(0.0, 0.0, 0.5 * length);
  return out;
}

// Axis points and cube-diagonal points on the sphere (14 points).
std::vector<Eigen::Vector3d> sphere_points(double radius) {
  std::vector<Eigen::Vector3d> out;
  for (int a = 0; a < 3; ++a) {
    for (const double s : {-1.0, 1.0}) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      p[a] = s * radius;
      out.push_back(p);
    }
  }
  const double d = radius / std::sqrt(3.0);
  for (const double x : {-d, d}) {
    for (const double y : {-d, d}) {
      for (const double z : {-d, d}) out.emplace_back(x, y, z);
    }
  }
  return out;
}

void validate_config(const ContactConfig& c) {
  require_positive(c.stiffness, "stiffness");
  require_positive(c.tangential_stiffness, "tangential_stiffness");
  if (!(c.dissipation >= 0.0))
    throw std::invalid_argument("ContactConfig.dissipation: must be >= 0");
  if (!(c.tangential_damping >= 0.0)) {
    throw std::invalid_argument("ContactConfig.tangential_damping: must be >= 0");
  }
  if (!(c.default_friction >= 0.0)) {
    throw std::invalid_argument("ContactConfig.default_friction: must be >= 0");
  }
  if (c.grid_x < 2 || c.grid_y < 2) {
    throw std::invalid_argument("ContactConfig.grid_x/grid_y: " + std::to_string(c.grid_x) + "x" +
                                std::to_string(c.grid_y) + " (expected >= 2 each)");
  }
  if (!(c.surface_exclusion >= 0.0)) {
    throw std::invalid_argument("ContactConfig.surface_exclusion: must be >= 0");
  }
}

// Every scene surface is on a scene body and has a friction >= 0.
void check_scene_surfaces(const robot::Scene& scene) {
  for (const robot::ContactSurface& s : scene.surfaces) {
    const bool known = std::any_of(scene.bodies.begin(), scene.bodies.end(),
                                   [&](const robot::SceneBody& b) { return b.name == s.frame; });
    if (!known) {
      throw std::invalid_argument("scene '" + scene.name + "': surface '" + s.name +
                                  "' is on unknown body '" + s.frame + "'");
    }
    if (!(s.friction >= 0.0)) {
      throw std::invalid_argument("scene '" + scene.name + "': surface '" + s.name +
                                  "': friction must be >= 0");
    }
  }
}

}  // namespace

/// The Simbody force element: computes contact at realizeVelocity into a cache entry, applies the
/// cached body forces in calcForce (so changing the torques, which invalidates only Dynamics, does
/// not recompute contact).
class ContactForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  explicit ContactForceImpl(const ContactModel* model) : model_(model) {}

  void realizeTopology(SimTK::State& state) const override {
    const std::size_t np = model_->points_.size();
    model_->anchor_index_ = model_->forces_->allocateDiscreteVariable(
        state, SimTK::Stage::Velocity,
        new SimTK::Value<std::vector<ContactResult::Anchor>>(
            std::vector<ContactResult::Anchor>(np)));
    ContactResult empty;
    empty.surfaces.resize(model_->surface_names_.size());
    empty.links.resize(model_->collision_link_names_.size());
    empty.body_forces.assign(model_->num_bodies_,
                             SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    empty.next_anchors.resize(np);
    model_->result_index_ = model_->forces_->allocateCacheEntry(
        state, SimTK::Stage::Velocity, new SimTK::Value<ContactResult>(empty));
    model_->scratch_.resize(np);
  }

  void realizeVelocity(const SimTK::State& state) const override {
    ContactResult& out = SimTK::Value<ContactResult>::updDowncast(
                             model_->forces_->updCacheEntry(state, model_->result_index_))
                             .upd();
    model_->compute(state, out);
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const ContactResult& r = model_->result(state);
    for (int b = 0; b < model_->num_bodies_; ++b) body_forces[b] += r.body_forces[b];
  }

  // The bristle springs and the Hunt–Crossley law are not conservative fields with a simple
  // energy (the anchors move), so no potential energy is reported.
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  const ContactModel* model_;
};

// A robot surface's rectangle, whose half-space (within surface_exclusion) culls the collision
// points of its link: the surface grid models that side of the link.
struct ContactModel::SurfacePlane {
  int link;
  Eigen::Isometry3d pose;  // surface in link
};

// A collision shape (or an extra box) of a link, as its candidate contact points.
struct ContactModel::Primitive {
  std::string link;
  Eigen::Isometry3d origin;
  std::vector<Eigen::Vector3d> points;  // shape frame
};

ContactModel::ContactModel(const dynamics::SimbodyRobot& robot, const robot::Scene& scene,
                           const ContactConfig& config, SimTK::GeneralForceSubsystem& forces)
    : config_(config), matter_(&robot.matter()), forces_(&forces) {
  const ContactConfig& c = config_;
  validate_config(c);
  dissipation_ = c.dissipation;
  num_bodies_ = robot.matter().getNumBodies();

  // ---- robot surfaces ----
  const int per_surface = c.grid_x * c.grid_y;
  const double k_point = c.stiffness / per_surface;
  const double kt_point = c.tangential_stiffness / per_surface;
  const double bt_point = c.tangential_damping / per_surface;
  const std::vector<SurfacePlane> planes = add_surface_points(robot, k_point, kt_point, bt_point);

  // ---- link collision primitives ----
  if (c.link_collisions) {
    const double kc = c.collision_point_stiffness > 0.0 ? c.collision_point_stiffness : k_point;
    const double ktc = c.collision_point_tangential_stiffness > 0.0
                           ? c.collision_point_tangential_stiffness
                           : kt_point;
    const double btc = c.collision_point_tangential_damping > 0.0
                           ? c.collision_point_tangential_damping
                           : bt_point;
    add_collision_points(robot, collision_primitives(robot), planes, kc, ktc, btc);
  }

  // ---- scene boxes ----
  add_scene_boxes(scene);
  check_scene_surfaces(scene);

  SimTK::Force::Custom(forces, new ContactForceImpl(this));
}

std::vector<ContactModel::SurfacePlane> ContactModel::add_surface_points(
    const dynamics::SimbodyRobot& robot, double k_point, double kt_point, double bt_point) {
  const ContactConfig& c = config_;
  const robot::RobotModel& model = robot.model();
  std::vector<SurfacePlane> planes;
  for (const robot::ContactSurface& s : model.surfaces) {
    if (!(s.half_x > 0.0) || !(s.half_y > 0.0)) {
      throw std::invalid_argument("robot '" + model.name + "': surface '" + s.name +
                                  "': half sizes must be > 0");
    }
    int link;
    try {
      link = robot.link_index(s.frame);
    } catch (const std::out_of_range&) {
      throw std::invalid_argument("robot '" + model.name + "': surface '" + s.name +
                                  "' is on unknown link '" + s.frame + "'");
    }
    const dynamics::LinkFrame& lf = robot.link_frame(link);
    const SimTK::Transform X_BS = lf.X_BL * to_transform(s.pose);
    Group g;
    g.body = lf.body;
    g.first = static_cast<int>(points_.size());
    g.surface = static_cast<int>(surface_names_.size());
    g.link = -1;
    g.centre = X_BS.p();
    g.surface_origin = X_BS.p();
    g.radius = std::hypot(s.half_x, s.half_y);
    for (int i = 0; i < c.grid_x; ++i) {
      for (int j = 0; j < c.grid_y; ++j) {
        const double x = s.half_x * (2.0 * i / (c.grid_x - 1) - 1.0);
        const double y = s.half_y * (2.0 * j / (c.grid_y - 1) - 1.0);
        points_.push_back(
            Point{lf.body, X_BS * SimTK::Vec3(x, y, 0.0), k_point, kt_point, bt_point});
      }
    }
    g.last = static_cast<int>(points_.size());
    groups_.push_back(g);
    surface_names_.push_back(s.name);
    planes.push_back(SurfacePlane{link, s.pose});
  }
  return planes;
}

std::vector<ContactModel::Primitive> ContactModel::collision_primitives(
    const dynamics::SimbodyRobot& robot) const {
  const ContactConfig& c = config_;
  std::unordered_map<std::string, int> wanted;
  for (const std::string& l : c.collision_links) {
    try {
      robot.link_index(l);
    } catch (const std::out_of_range&) {
      throw std::invalid_argument("ContactConfig.collision_links: unknown link '" + l + "'");
    }
    wanted[l] = 1;
  }
  std::vector<Primitive> prims;
  for (const robot::CollisionShape& s : robot::collision_shapes(robot.model())) {
    if (!wanted.empty() && !wanted.count(s.link)) continue;
    switch (s.type) {
      case robot::CollisionShape::Type::Box:
        prims.push_back({s.link, s.origin, box_points(s.half_extents)});
        break;
      case robot::CollisionShape::Type::Cylinder:
        prims.push_back({s.link, s.origin, cylinder_points(s.radius, s.length)});
        break;
      case robot::CollisionShape::Type::Sphere:
        prims.push_back({s.link, s.origin, sphere_points(s.radius)});
        break;
      case robot::CollisionShape::Type::Mesh:
        break;  // no mesh support: give such robots extra_link_boxes
    }
  }
  for (const ContactConfig::LinkBox& b : c.extra_link_boxes) {
    try {
      robot.link_index(b.link);
    } catch (const std::out_of_range&) {
      throw std::invalid_argument("ContactConfig.extra_link_boxes: unknown link '" + b.link + "'");
    }
    if (!(b.half_extents.minCoeff() > 0.0)) {
      throw std::invalid_argument("ContactConfig.extra_link_boxes: box on '" + b.link +
                                  "' needs positive half extents");
    }
    prims.push_back({b.link, b.pose, box_points(b.half_extents)});
  }
  return prims;
}

void ContactModel::add_collision_points(const dynamics::SimbodyRobot& robot,
                                        const std::vector<Primitive>& prims,
                                        const std::vector<SurfacePlane>& planes, double kc,
                                        double ktc, double btc) {
  std::unordered_map<std::string, int> link_slot;
  for (const Primitive& p : prims) {
    const int link = robot.link_index(p.link);
    const dynamics::LinkFrame& lf = robot.link_frame(link);
    Group g;
    g.body = lf.body;
    g.first = static_cast<int>(points_.size());
    g.surface = -1;
    const auto [it, inserted] =
        link_slot.emplace(p.link, static_cast<int>(collision_link_names_.size()));
    if (inserted) collision_link_names_.push_back(p.link);
    g.link = it->second;
    const std::vector<Eigen::Vector3d> kept = uncovered_points(p, link, planes);
    if (kept.empty()) continue;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& pl : kept) centre += pl;
    centre /= static_cast<double>(kept.size());
    double radius = 0.0;
    for (const Eigen::Vector3d& pl : kept) {
      radius = std::max(radius, (pl - centre).norm());
      points_.push_back(Point{lf.body, lf.X_BL * to_vec3(pl), kc, ktc, btc});
    }
    g.centre = lf.X_BL * to_vec3(centre);
    g.radius = radius;
    g.surface_origin = SimTK::Vec3(0);
    g.last = static_cast<int>(points_.size());
    groups_.push_back(g);
  }
}

std::vector<Eigen::Vector3d> ContactModel::uncovered_points(
    const Primitive& p, int link, const std::vector<SurfacePlane>& planes) const {
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& ps : p.points) {
    const Eigen::Vector3d pl = p.origin * ps;  // link frame
    bool covered = false;
    for (const SurfacePlane& sp : planes) {
      if (sp.link != link) continue;
      const double height = sp.pose.linear().col(2).dot(pl - sp.pose.translation());
      if (height > -config_.surface_exclusion) covered = true;
    }
    if (!covered) kept.push_back(pl);
  }
  return kept;
}

void ContactModel::add_scene_boxes(const robot::Scene& scene) {
  for (const robot::SceneBody& b : scene.bodies) {
    if (!(b.half_extents.minCoeff() > 0.0) || b.half_extents.hasNaN()) {
      throw std::invalid_argument("scene '" + scene.name + "': body '" + b.name +
                                  "': half extents must be > 0");
    }
    Box box;
    box.X_GB = to_transform(b.pose);
    box.half = to_vec3(b.half_extents);
    box.radius = b.half_extents.norm();
    for (int f = 0; f < 6; ++f) {
      const int axis = f / 2;
      const double sign = (f % 2 == 0) ? 1.0 : -1.0;
      const Eigen::Vector3d n = sign * b.pose.linear().col(axis);
      box.friction[f] = config_.default_friction;
      for (const robot::ContactSurface& s : scene.surfaces) {
        if (s.frame != b.name) continue;
        const Eigen::Vector3d ns = b.pose.linear() * s.pose.linear().col(2);
        if (ns.dot(n) > 0.99) box.friction[f] = s.friction;
      }
    }
    boxes_.push_back(box);
  }
  near_.assign(boxes_.size(), 0);
}

const ContactResult& ContactModel::result(const SimTK::State& state) const {
  return SimTK::Value<ContactResult>::downcast(forces_->getCacheEntry(state, result_index_)).get();
}

const ContactResult::Anchor* ContactModel::anchors(const SimTK::State& state) const {
  return SimTK::Value<std::vector<ContactResult::Anchor>>::downcast(
             forces_->getDiscreteVariable(state, anchor_index_))
      .get()
      .data();
}

void ContactModel::advance_anchors(SimTK::State& state) const {
  const ContactResult& r = result(state);
  std::copy(r.next_anchors.begin(), r.next_anchors.end(), scratch_.begin());
  std::vector<ContactResult::Anchor>& a =
      SimTK::Value<std::vector<ContactResult::Anchor>>::updDowncast(
          forces_->updDiscreteVariable(state, anchor_index_))
          .upd();
  std::copy(scratch_.begin(), scratch_.end(), a.begin());
}

void ContactModel::clear_anchors(SimTK::State& state) const {
  std::vector<ContactResult::Anchor>& a =
      SimTK::Value<std::vector<ContactResult::Anchor>>::updDowncast(
          forces_->updDiscreteVariable(state, anchor_index_))
          .upd();
  std::fill(a.begin(), a.end(), ContactResult::Anchor{});
}

double ContactModel::signed_distance(const Eigen::Vector3d& p, int box) const {
  const Box& b = boxes_.at(box);
  const SimTK::Vec3 pb = ~b.X_GB * to_vec3(p);
  double outside = 0.0;
  double inside = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double d = std::abs(pb[a]) - b.half[a];
    if (d > 0.0) outside += d * d;
    inside = std::min(inside, -d);
  }
  return outside > 0.0 ? std::sqrt(outside) : -inside;
}

std::vector<Eigen::Vector3d> ContactModel::surface_points(const SimTK::State& state,
                                                          int surface) const {
  std::vector<Eigen::Vector3d> out;
  for (const Group& g : groups_) {
    if (g.surface != surface) continue;
    for (int i = g.first; i < g.last; ++i) {
      const Point& p = points_[i];
      out.push_back(
          to_eigen(matter_->getMobilizedBody(p.body).getBodyTransform(state) * p.station));
    }
  }
  return out;
}

void ContactModel::compute(const SimTK::State& state, ContactResult& out) const {
  const ContactResult::Anchor* anchor = anchors(state);
  for (SurfaceContact& s : out.surfaces) s = SurfaceContact{};
  for (LinkCollision& l : out.links) l = LinkCollision{};
  for (SimTK::SpatialVec& f : out.body_forces)
    f = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));

  for (const Group& g : groups_) {
    const SimTK::MobilizedBody& mob = matter_->getMobilizedBody(g.body);
    const SimTK::Transform& X_GB = mob.getBodyTransform(state);
    const SimTK::SpatialVec& V_GB = mob.getBodyVelocity(state);
    const SimTK::Vec3 centre = X_GB * g.centre;
    // Cull the group against every box with its bounding sphere.
    bool any = false;
    std::vector<char>& near = near_;
    const int nb = static_cast<int>(boxes_.size());
    for (int b = 0; b < nb; ++b) {
      const Box& box = boxes_[b];
      const SimTK::Vec3 pb = ~box.X_GB * centre;
      double d2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double e = std::abs(pb[a]) - box.half[a];
        if (e > 0.0) d2 += e * e;
      }
      near[b] = d2 <= g.radius * g.radius;
      any = any || near[b];
    }
    for (int i = g.first; i < g.last; ++i) {
      ContactResult::Anchor& next = out.next_anchors[i];
      next = ContactResult::Anchor{};
      if (!any) continue;
      const Point& pt = points_[i];
      const SimTK::Vec3 r = X_GB.R() * pt.station;  // from body origin, world
      const SimTK::Vec3 p = X_GB.p() + r;
      // Deepest penetration among the boxes; within a box, the face of least penetration.
      int best_box = -1;
      double depth = 0.0;
      SimTK::Vec3 normal(0);
      double mu = 0.0;
      for (int b = 0; b < nb; ++b) {
        if (!near[b]) continue;
        const Box& box = boxes_[b];
        const SimTK::Vec3 pb = ~box.X_GB * p;
        bool inside = true;
        double face_depth = std::numeric_limits<double>::infinity();
        int face = -1;
        for (int a = 0; a < 3 && inside; ++a) {
          if (std::abs(pb[a]) >= box.half[a]) {
            inside = false;
            break;
          }
          const double dp = box.half[a] - pb[a];  // to the +a face
          const double dm = box.half[a] + pb[a];  // to the -a face
          if (dp < face_depth) {
            face_depth = dp;
            face = 2 * a;
          }
          if (dm < face_depth) {
            face_depth = dm;
            face = 2 * a + 1;
          }
        }
        if (!inside || face < 0 || face_depth <= depth) continue;
        best_box = b;
        depth = face_depth;
        const double sign = (face % 2 == 0) ? 1.0 : -1.0;
        normal = sign * box.X_GB.R().col(face / 2);
        mu = box.friction[face];
      }
      if (best_box < 0) continue;

      const SimTK::Vec3 v = V_GB[1] + V_GB[0] % r;
      const double vn = ~v * normal;
      double fn = pt.k * depth * std::sqrt(depth) * (1.0 - 1.5 * dissipation_ * vn);
      if (fn < 0.0) fn = 0.0;

      SimTK::Vec3 ft(0);
      if (mu > 0.0 && fn > 0.0) {
        const SimTK::Vec3 a = anchor[i].box == best_box ? anchor[i].point : p;
        SimTK::Vec3 d = p - a;
        d -= (~d * normal) * normal;
        const SimTK::Vec3 vt = v - vn * normal;
        ft = -pt.kt * d - pt.bt * vt;
        const double limit = mu * fn;
        const double mag = ft.norm();
        if (mag > limit) {
          ft *= limit / mag;
          next.point = p + ft / pt.kt;  // slide the anchor so the spring alone carries mu*fn
        } else {
          next.point = a;
        }
        next.box = best_box;
      } else {
        next.point = p;
        next.box = best_box;
      }
      const SimTK::Vec3 f = fn * normal + ft;
      out.body_forces[g.body] += SimTK::SpatialVec(r % f, f);
      if (g.surface >= 0) {
        SurfaceContact& s = out.surfaces[g.surface];
        const SimTK::Vec3 origin = X_GB * g.surface_origin;
        s.force += to_eigen(f);
        s.torque += to_eigen((p - origin) % f);
        s.in_contact = true;
        s.max_penetration = std::max(s.max_penetration, depth);
        ++s.active_points;
      } else {
        LinkCollision& l = out.links[g.link];
        l.force += to_eigen(f);
        l.in_contact = true;
        l.max_penetration = std::max(l.max_penetration, depth);
      }
    }
  }
}

}  // namespace mindstep::plant
