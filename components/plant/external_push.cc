#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "plant/external_push_force.h"

namespace mindstep::plant {

namespace {

std::string vec_text(const Eigen::Vector3d& v) {
  std::ostringstream o;
  o << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return o.str();
}

/// The Simbody side: reads the state's time and lets the schedule add its forces. Time-dependent,
/// so it must not claim to depend on positions only (the default).
class ExternalPushImpl : public SimTK::Force::Custom::Implementation {
 public:
  explicit ExternalPushImpl(const ExternalPushForce* owner) : owner_(owner) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    owner_->apply(state, body_forces);
  }
  // A prescribed force of time, not of the state: it has no potential.
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  const ExternalPushForce* owner_;
};

}  // namespace

void ExternalPush::validate(const std::string& where) const {
  if (link.empty()) throw std::invalid_argument(where + ".link: empty (expected a link name)");
  if (!std::isfinite(start_s) || start_s < 0.0) {
    throw std::invalid_argument(where + ".start_s: " + std::to_string(start_s) +
                                " (expected a finite time >= 0 s)");
  }
  if (!std::isfinite(duration_s) || duration_s < 0.0) {
    throw std::invalid_argument(where + ".duration_s: " + std::to_string(duration_s) +
                                " (expected a finite duration >= 0 s)");
  }
  if (!force_n.allFinite()) {
    throw std::invalid_argument(where + ".force_n: " + vec_text(force_n) +
                                " (expected three finite numbers, N)");
  }
  if (!point_m.allFinite()) {
    throw std::invalid_argument(where + ".point: " + vec_text(point_m) +
                                " (expected three finite numbers, m)");
  }
}

void validate_pushes(const std::vector<ExternalPush>& pushes,
                     const std::vector<std::string>& link_names, const std::string& robot_name) {
  for (std::size_t i = 0; i < pushes.size(); ++i) {
    const std::string where = "pushes[" + std::to_string(i) + "]";
    pushes[i].validate(where);
    if (std::find(link_names.begin(), link_names.end(), pushes[i].link) == link_names.end()) {
      std::string valid;
      for (const std::string& l : link_names) valid += (valid.empty() ? "" : ", ") + l;
      throw std::invalid_argument(where + ".link: '" + pushes[i].link +
                                  "' is not a link of robot '" + robot_name + "' (links: " + valid +
                                  ")");
    }
  }
}

ExternalPushForce::ExternalPushForce(const dynamics::SimbodyRobot& robot,
                                     SimTK::GeneralForceSubsystem& forces, double time_step)
    : robot_(&robot), time_step_(time_step) {
  if (!(time_step > 0.0)) {
    throw std::invalid_argument("ExternalPushForce: time step " + std::to_string(time_step) +
                                " s (expected > 0)");
  }
  SimTK::Force::Custom(forces, new ExternalPushImpl(this));
}

void ExternalPushForce::set_schedule(const std::vector<ExternalPush>& pushes) {
  validate_pushes(pushes, robot_->link_names(), robot_->model().name);
  std::vector<Resolved> resolved;
  resolved.reserve(pushes.size());
  for (const ExternalPush& p : pushes) {
    const dynamics::LinkFrame& f = robot_->link_frame(robot_->link_index(p.link));
    Resolved r;
    r.body = f.body;
    r.station = f.X_BL * SimTK::Vec3(p.point_m.x(), p.point_m.y(), p.point_m.z());
    r.force = SimTK::Vec3(p.force_n.x(), p.force_n.y(), p.force_n.z());
    // Whole steps: the step starting at k h is pushed when start <= k h < start + duration,
    // evaluated on the rounded step indices so that 5.0 s + 0.1 s is exactly 100 steps.
    r.first_step = std::lround(p.start_s / time_step_);
    r.end_step = std::lround((p.start_s + p.duration_s) / time_step_);
    resolved.push_back(r);
  }
  pushes_ = pushes;
  resolved_ = std::move(resolved);
}

Eigen::Vector3d ExternalPushForce::total_force(long step) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Resolved& r : resolved_) {
    if (step >= r.first_step && step < r.end_step)
      sum += Eigen::Vector3d(r.force[0], r.force[1], r.force[2]);
  }
  return sum;
}

void ExternalPushForce::apply(const SimTK::State& state,
                              SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
  if (resolved_.empty()) return;
  const long step = std::lround(state.getTime() / time_step_);
  const SimTK::SimbodyMatterSubsystem& matter = robot_->matter();
  for (const Resolved& r : resolved_) {
    if (step < r.first_step || step >= r.end_step) continue;
    matter.getMobilizedBody(r.body).applyForceToBodyPoint(state, r.station, r.force, body_forces);
  }
}

}  // namespace mindstep::plant
