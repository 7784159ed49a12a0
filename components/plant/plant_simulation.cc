#include "plant/plant_simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dynamics/simbody_robot_internals.h"
#include "plant/contact_model.h"
#include "plant/external_push_force.h"

namespace mindstep::plant {

// Sized once (constructor); the 1-kHz step reuses them.
struct PlantSimulation::StepVectors {
  SimTK::Vector udot;
  SimTK::Vector qdot;
  SimTK::Vector q_prev;  // state before the step, for roll_back()
  SimTK::Vector u_prev;
};

const char* to_string(StepStatus status) {
  switch (status) {
    case StepStatus::Ok:
      return "ok";
    case StepStatus::TorqueSaturated:
      return "torque saturated";
    case StepStatus::TorqueRejected:
      return "torque rejected (non-finite)";
    case StepStatus::Diverged:
      return "diverged";
  }
  return "unknown";
}

PlantSimulation::PlantSimulation(const robot::RobotModel& robot, const robot::Scene& scene,
                                 const PlantConfig& config)
    : config_(config), scene_(scene), vectors_(std::make_unique<StepVectors>()) {
  if (!(config_.time_step > 0.0) || !(config_.time_step <= 0.01)) {
    throw std::invalid_argument("PlantConfig.time_step: " + std::to_string(config_.time_step) +
                                " s (expected 0 < h <= 0.01)");
  }
  if (!std::isfinite(config_.initial_height_offset)) {
    throw std::invalid_argument("PlantConfig.initial_height_offset: must be finite");
  }
  config_.robot.time_step = config_.time_step;
  robot_ = std::make_unique<dynamics::SimbodyRobot>(
      robot, config_.robot,
      [this](const dynamics::SimbodyRobot& r, SimTK::GeneralForceSubsystem& forces) {
        contact_ = std::make_unique<ContactModel>(r, scene_, config_.contact, forces);
        pushes_ = std::make_unique<ExternalPushForce>(r, forces, config_.time_step);
      });
  try {
    pushes_->set_schedule(config_.pushes);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("PlantConfig.") + e.what());
  }
  const dynamics::SimbodyRobot& rb = *robot_;
  const int n = rb.num_joints();

  // ---- initial state from the scene ----
  initial_ = dynamics::FloatingBaseState::zero(n);
  initial_.base_position = scene_.base_pose.translation();
  initial_.base_orientation = Eigen::Quaterniond(scene_.base_pose.linear()).normalized();
  for (const auto& [joint, value] : scene_.posture) {
    const auto it = std::find(rb.joint_names().begin(), rb.joint_names().end(), joint);
    if (it == rb.joint_names().end()) {
      throw std::invalid_argument("scene '" + scene_.name + "': posture names joint '" + joint +
                                  "', which is not an actuated joint of robot '" + robot.name +
                                  "'");
    }
    if (!std::isfinite(value)) {
      throw std::invalid_argument("scene '" + scene_.name + "': posture of joint '" + joint +
                                  "' is not finite");
    }
    initial_.joint_positions[it - rb.joint_names().begin()] = value;
  }

  if (config_.settle_initial_contacts && !scene_.initial_contacts.empty()) {
    robot_->set_state(initial_);
    const double weight = rb.total_mass() * config_.robot.gravity.norm();
    const double share = weight / static_cast<double>(scene_.initial_contacts.size());
    const double static_depth = std::pow(share / config_.contact.stiffness, 2.0 / 3.0);
    double shift = -std::numeric_limits<double>::infinity();
    for (const robot::InitialContact& ic : scene_.initial_contacts) {
      const auto& names = contact_->surface_names();
      const auto it = std::find(names.begin(), names.end(), ic.robot_surface);
      if (it == names.end()) {
        throw std::invalid_argument("scene '" + scene_.name +
                                    "': initial contact names robot "
                                    "surface '" +
                                    ic.robot_surface + "', unknown to robot '" + robot.name + "'");
      }
      Eigen::Isometry3d X_scene;
      try {
        X_scene = scene_.surface_in_world(ic.scene_surface);
      } catch (const std::exception&) {
        throw std::invalid_argument("scene '" + scene_.name +
                                    "': initial contact names scene "
                                    "surface '" +
                                    ic.scene_surface + "', which does not exist");
      }
      const Eigen::Vector3d normal = X_scene.linear().col(2);
      if (normal.z() < 0.5) {
        throw std::invalid_argument("scene '" + scene_.name + "': initial contact on '" +
                                    ic.scene_surface +
                                    "': settling needs an upward-facing scene surface");
      }
      double lowest = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& p :
           contact_->surface_points(rb.state(), static_cast<int>(it - names.begin()))) {
        lowest = std::min(lowest, normal.dot(p - X_scene.translation()));
      }
      shift = std::max(shift, (-static_depth - lowest) / normal.z());
    }
    initial_.base_position.z() += shift;
  }
  initial_.base_position.z() += config_.initial_height_offset;

  held_torque_ = Eigen::VectorXd::Zero(n);
  state_.applied_torques = Eigen::VectorXd::Zero(n);
  state_.robot = dynamics::FloatingBaseState::zero(n);
  for (const std::string& name : contact_->surface_names()) {
    SurfaceContactState c;
    c.name = name;
    state_.contacts.push_back(c);
  }
  const int nu = rb.state().getNU();
  const int nq = rb.state().getNQ();
  vectors_->udot.resize(nu);
  vectors_->qdot.resize(nq);
  vectors_->q_prev.resize(nq);
  vectors_->u_prev.resize(nu);
  reset();
}

PlantSimulation::~PlantSimulation() = default;

void PlantSimulation::reset() { set_robot_state(initial_); }

void PlantSimulation::set_robot_state(const dynamics::FloatingBaseState& s) {
  SimTK::State& st = robot_->upd_state();
  st.setTime(0.0);
  contact_->clear_anchors(st);
  held_torque_.setZero();
  robot_->apply_joint_torques(st, held_torque_);
  robot_->set_state(s);
  if (robot_->has_constraints()) {
    robot_->system().project(st, 1e-10);
    robot_->system().realize(st, SimTK::Stage::Velocity);
  }
  state_.step = 0;
  state_.last_status = StepStatus::Ok;
  state_.applied_torques.setZero();
  state_.push_force.setZero();
  publish();
}

void PlantSimulation::set_pushes(const std::vector<ExternalPush>& pushes) {
  pushes_->set_schedule(pushes);
  config_.pushes = pushes;
  // The forces are computed at Dynamics; a schedule change must not reuse a cached evaluation.
  robot_->state().invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
}

const ContactResult& PlantSimulation::contact_result() const {
  return contact_->result(robot_->state());
}

StepStatus PlantSimulation::step(const Eigen::VectorXd& tau) {
  const int n = robot_->num_joints();
  if (tau.size() != n) {
    throw std::invalid_argument("PlantSimulation::step: " + std::to_string(tau.size()) +
                                " torques for " + std::to_string(n) + " joints");
  }
  StepStatus status = StepStatus::Ok;
  if (!tau.allFinite()) {
    status = StepStatus::TorqueRejected;
  } else {
    const Eigen::VectorXd& limit = robot_->effort_limits();
    for (int j = 0; j < n; ++j) {
      const double t = std::clamp(tau[j], -limit[j], limit[j]);
      if (t != tau[j]) status = StepStatus::TorqueSaturated;
      held_torque_[j] = t;
    }
  }

  const SimTK::MultibodySystem& system = robot_->system();
  const SimTK::SimbodyMatterSubsystem& matter = robot_->matter();
  SimTK::State& s = robot_->upd_state();
  StepVectors& v = *vectors_;
  const double h = config_.time_step;

  v.q_prev = s.getQ();
  v.u_prev = s.getU();
  robot_->apply_joint_torques(s, held_torque_);
  try {
    system.realize(s, SimTK::Stage::Acceleration);
  } catch (const std::exception&) {
    // Simbody refuses non-finite inertias; the state was already finite, so this is divergence.
    return roll_back();
  }
  v.udot = s.getUDot();
  contact_->advance_anchors(s);

  // u1 = u0 + h udot(q0, u0); q1 = q0 + h N(q0) u1 (N needs only the still-valid Position stage).
  {
    SimTK::Vector& u = s.updU();
    for (int i = 0; i < u.size(); ++i) u[i] += h * v.udot[i];
  }
  matter.multiplyByN(s, false, s.getU(), v.qdot);
  {
    SimTK::Vector& q = s.updQ();
    for (int i = 0; i < q.size(); ++i) q[i] += h * v.qdot[i];
  }
  s.setTime(static_cast<double>(state_.step + 1) * h);
  bool finite = true;
  {
    const SimTK::Vector& q = s.getQ();
    const SimTK::Vector& u = s.getU();
    for (int i = 0; i < q.size(); ++i) finite = finite && std::isfinite(q[i]);
    for (int i = 0; i < u.size(); ++i) finite = finite && std::isfinite(u[i]);
  }
  if (!finite) return roll_back();
  try {
    if (robot_->has_constraints()) {
      system.project(s, 1e-10);  // also normalises the quaternion
    } else {
      robot_->normalize_base_quaternion(s);
    }
    system.realize(s, SimTK::Stage::Velocity);
  } catch (const std::exception&) {
    return roll_back();
  }

  state_.push_force = pushes_->total_force(static_cast<long>(state_.step));
  ++state_.step;
  state_.applied_torques = held_torque_;
  state_.last_status = status;
  publish();
  return status;
}

StepStatus PlantSimulation::roll_back() {
  SimTK::State& s = robot_->upd_state();
  s.updQ() = vectors_->q_prev;
  s.updU() = vectors_->u_prev;
  s.setTime(static_cast<double>(state_.step) * config_.time_step);
  contact_->clear_anchors(s);
  robot_->system().realize(s, SimTK::Stage::Velocity);
  state_.last_status = StepStatus::Diverged;
  return StepStatus::Diverged;
}

void PlantSimulation::publish() {
  const SimTK::State& s = robot_->state();
  state_.time = s.getTime();
  robot_->from_simbody(s, state_.robot);
  const ContactResult& r = contact_->result(s);
  for (std::size_t i = 0; i < state_.contacts.size(); ++i) {
    const SurfaceContact& c = r.surfaces[i];
    SurfaceContactState& out = state_.contacts[i];
    out.force = c.force;
    out.torque = c.torque;
    out.in_contact = c.in_contact;
    out.max_penetration = c.max_penetration;
  }
}

}  // namespace mindstep::plant
