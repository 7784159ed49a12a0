#pragma once
// Builds a Simbody multibody model of a floating-base robot from a robot::RobotModel and answers
// the dynamics queries a whole-body controller needs (mass matrix, bias forces, Jacobians, CoM),
// in the wire convention of FloatingBaseState. Used by the plant (which adds contact forces) and by
// the controller (queries only). Knows nothing of DDS or of the scene.
//
// This header does not include Simbody (~5 s of parsing per translation unit): the Simbody objects
// live in a private implementation, and the SimTK types of the plant's part of the interface are
// only declared. Code that works with them (the plant, tests of the Simbody model) includes
// dynamics/simbody_robot_internals.h, which brings Simbody and LinkFrame.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dynamics/floating_base_state.h"
#include "robot/robot_model.h"

namespace SimTK {  // dynamics/simbody.h; declared only, for the Simbody access below
class State;
class MultibodySystem;
class SimbodyMatterSubsystem;
class GeneralForceSubsystem;
class QIndex;
class UIndex;
}  // namespace SimTK

namespace mindstep::dynamics {

struct LinkFrame;               // dynamics/simbody_robot_internals.h
struct JointPassiveParameters;  // dynamics/joint_forces.h

/// How URDF <mimic> joints are modelled.
enum class MimicMode {
  /// Each mimic joint keeps its own mobilizer, tied to its master by a holonomic
  /// Constraint::CoordinateCoupler q_mimic = multiplier * q_master + offset.
  Couple,
  /// Each mimic joint is welded at q = offset (its value with the master at zero) and merged like a
  /// fixed joint; the master stays an independent joint moving only its own link.
  Lock,
};

/// Modelling options (plain data; the lead maps YAML onto it). Validated by SimbodyRobot.
struct SimbodyRobotOptions {
  /// Gravity acceleration in the world frame, m/s².
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  MimicMode mimic_mode = MimicMode::Couple;
  /// Integration step the passive joint forces must be stable with (the plant's step), s.
  double time_step = 1e-3;
  /// Apply URDF position limits as one-sided spring-dampers (JointForcesImpl).
  bool joint_limits = true;
  /// Requested stop stiffness, N·m/rad (N/m for prismatic joints). Each joint gets
  /// min(limit_stiffness, 0.25 / (h² · Minv_ii)), i.e. h·omega <= 0.5 for the joint's own stop
  /// mode, where Minv_ii is the diagonal of the inverse mass matrix of the free-floating robot at
  /// q = 0 (the lightest the joint ever is): light joints (fingers, wrists) get softer stops
  /// instead of an unstable integration.
  double limit_stiffness = 2.0e4;
  /// Damping ratio of the stop's spring-damper (about the joint's effective inertia).
  double limit_damping_ratio = 1.0;
  /// Apply URDF <dynamics damping friction>.
  bool joint_dynamics = true;
  /// Regularisation of URDF Coulomb friction (tau = -f·tanh(qdot/v)), rad/s. Raised per joint to
  /// 4·f·h·Minv_ii when smaller, so that the friction's linearised damping f/v keeps
  /// h·(f/v)·Minv_ii
  /// <= 0.25 (URDF damping itself must satisfy h·d·Minv_ii <= 0.5 or construction fails).
  double friction_velocity = 0.01;
  /// Mass given to a link that a joint moves but that has no mass and no massive descendant
  /// (Simbody cannot integrate it), kg, with the inertia of a 1 cm sphere. 0 = such a link is an
  /// error naming it.
  double massless_link_mass = 0.0;
};

/// A Simbody model of the robot plus one working State (the "data" of the model/data split).
/// Queries read the current state; set_state() changes it. Not thread-safe; not copyable.
///
/// Frames: world = Simbody Ground (z up). Generalized velocities everywhere are in the wire order
/// of FloatingBaseState (nu = [v_base (3), omega_base (3), qdot (n)], world frame, n actuated
/// joints in RobotModel::actuated_joints order); with coupled mimic joints the queries are the
/// constrained (reduced) quantities: M = G^T M_tree G, h = G^T h_tree, J = J_tree G, where
/// u_tree = G nu.
class SimbodyRobot {
 public:
  /// Adds force elements to the system before it is finalised (the plant adds contact here).
  using ForceInstaller = std::function<void(const SimbodyRobot&, SimTK::GeneralForceSubsystem&)>;

  /// Builds the model. Throws std::invalid_argument naming the element for anything unsupported
  /// or inconsistent (floating/planar joints, a link with two parents, a bad inertia, a massless
  /// terminal link moved by a joint, non-positive effort limits, bad options, ...).
  explicit SimbodyRobot(const robot::RobotModel& model, const SimbodyRobotOptions& options = {},
                        const ForceInstaller& install_forces = {});
  ~SimbodyRobot();
  SimbodyRobot(const SimbodyRobot&) = delete;
  SimbodyRobot& operator=(const SimbodyRobot&) = delete;

  // ---- dimensions and names ----
  /// Number of actuated joints n.
  int num_joints() const { return static_cast<int>(joint_names_.size()); }
  /// 6 + n.
  int num_velocities() const { return 6 + num_joints(); }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const robot::RobotModel& model() const { return model_; }
  const SimbodyRobotOptions& options() const { return options_; }
  /// Effort limits of the actuated joints, N·m (N), actuated order.
  const Eigen::VectorXd& effort_limits() const { return effort_limits_; }
  /// Sum of all link masses, kg.
  double total_mass() const { return total_mass_; }
  /// Index of a URDF link for the link queries; throws std::out_of_range naming it.
  int link_index(std::string_view link) const;
  /// Where the link sits in the Simbody model (LinkFrame: dynamics/simbody_robot_internals.h).
  const LinkFrame& link_frame(int link) const;
  const std::vector<std::string>& link_names() const { return link_names_; }

  // ---- state ----
  /// Sets the working state (joint vectors must have n entries) and realizes it to Velocity.
  /// The quaternion is normalised. Throws std::invalid_argument on size mismatch.
  void set_state(const FloatingBaseState& state);
  /// Reads the working state in the wire convention (resizes `out` only when needed).
  void get_state(FloatingBaseState& out) const;
  /// Writes a wire state into a Simbody state of this system (q and u only; mimic coordinates
  /// follow their masters). Does not realize.
  void to_simbody(const FloatingBaseState& in, SimTK::State& s) const;
  /// Reads a Simbody state of this system in the wire convention.
  void from_simbody(const SimTK::State& s, FloatingBaseState& out) const;
  /// Normalises the base quaternion of a Simbody state of this system (after an integration
  /// step). 1 kHz path: no allocation.
  void normalize_base_quaternion(SimTK::State& s) const;
  /// Sets the commanded joint torques (N·m, actuated order, size n) in a Simbody state of this
  /// system; no saturation here (the plant saturates). Invalidates its Dynamics stage.
  /// 1 kHz path: no allocation.
  void apply_joint_torques(SimTK::State& s, const Eigen::Ref<const Eigen::VectorXd>& tau) const;

  // ---- queries at the working state (allocation-free after construction where Simbody is) ----
  /// Joint-space mass matrix M(q), (6+n)x(6+n), wire order; kinetic energy = nu^T M nu / 2.
  void mass_matrix(Eigen::Ref<Eigen::MatrixXd> M) const;
  /// Bias forces h(q, nu) = Coriolis/centrifugal + gravity, so that M nudot + h = S^T tau + J^T f.
  /// Excludes joint damping, friction, limit stops and contact. Size 6+n.
  void bias_forces(Eigen::Ref<Eigen::VectorXd> h) const;
  /// Gravity part of h: g(q) = h(q, 0). Size 6+n.
  void gravity_forces(Eigen::Ref<Eigen::VectorXd> g) const;
  /// Inverse dynamics tau_gen = M nudot + h (6+n): base wrench (force N, torque about the base
  /// origin N·m, world) then joint torques.
  void inverse_dynamics(const Eigen::Ref<const Eigen::VectorXd>& nudot,
                        Eigen::Ref<Eigen::VectorXd> tau) const;
  /// World pose of a link frame.
  Eigen::Isometry3d link_pose(int link) const;
  /// Jacobian (6 x (6+n)) of the frame at `point` (link frame coordinates, m) rigidly attached to
  /// `link`: rows 0-2 map nu to the point's linear velocity, rows 3-5 to the angular velocity,
  /// both in the world frame.
  void frame_jacobian(int link, const Eigen::Vector3d& point, Eigen::Ref<Eigen::MatrixXd> J) const;
  /// One row of the same Jacobian's linear part: row = directionᵀ J_linear(point) (1 x (6+n),
  /// wire order; `direction_world` in the world frame, any length), i.e. what maps nu to the
  /// point's velocity along the direction: what a distance constraint needs, without the
  /// 6 x (6+n) Jacobian (~10 µs on HRP-2). Walks the link's path to the root only.
  /// Allocation-free. Throws std::invalid_argument when `row` does not have 6+n entries.
  void frame_jacobian_row(int link, const Eigen::Vector3d& point,
                          const Eigen::Vector3d& direction_world,
                          Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>> row) const;
  /// Jdot*nu of the same frame: its acceleration with nudot = 0 (linear, then angular; world).
  Eigen::Matrix<double, 6, 1> frame_bias_acceleration(int link, const Eigen::Vector3d& point) const;
  /// Velocity of the frame (linear, then angular; world).
  Eigen::Matrix<double, 6, 1> frame_velocity(int link, const Eigen::Vector3d& point) const;
  /// Whole-body centre of mass, world, m.
  Eigen::Vector3d center_of_mass() const;
  /// Its velocity, world, m/s.
  Eigen::Vector3d center_of_mass_velocity() const;
  /// CoM Jacobian, 3 x (6+n).
  void com_jacobian(Eigen::Ref<Eigen::MatrixXd> J) const;
  /// Kinetic energy, J.
  double kinetic_energy() const;
  /// Gravitational potential energy (zero at z = 0) plus the joint stops' spring energy, J.
  double potential_energy() const;

  // ---- Simbody access (for the plant and for tests; dynamics/simbody_robot_internals.h) ----
  const SimTK::MultibodySystem& system() const;
  const SimTK::SimbodyMatterSubsystem& matter() const;
  const SimTK::State& state() const;
  SimTK::State& upd_state();
  /// Simbody index of the generalized speed of actuated joint j.
  SimTK::UIndex joint_u_index(int j) const;
  /// Simbody index of the coordinate of actuated joint j.
  SimTK::QIndex joint_q_index(int j) const;
  /// Passive joint parameters actually used (stiffness after the per-joint stability cap).
  const std::vector<JointPassiveParameters>& passive_joints() const;
  /// true when the model has constraints (coupled mimic joints) and states need projection.
  bool has_constraints() const { return has_constraints_; }

 private:
  struct Impl;       // the Simbody system, its working state and workspaces (simbody_robot.cc)
  struct BodyGroup;  // links welded together into one Simbody body (simbody_robot.cc)
  using ChildJoints = std::unordered_map<std::string, std::vector<const robot::JointInfo*>>;
  using LinkPlacement = std::pair<int, Eigen::Isometry3d>;  // body group, link frame in its body

  void build(const ForceInstaller& install_forces);
  // The steps of build(), in its order. Depth-first from `root`, fills link_names_, link_lookup_
  // and link_group (per link) and returns the body groups, parents before children.
  std::vector<BodyGroup> group_links(const ChildJoints& child_joints, const std::string& root,
                                     std::vector<LinkPlacement>& link_group);
  // A substitute mass (SimbodyRobotOptions::massless_link_mass) for each massless body with
  // nothing massive below it; throws when there is none.
  void give_massless_bodies_mass(std::vector<BodyGroup>& groups) const;
  // The Simbody bodies and mobilizers (a free base, pins and sliders) and the link frames.
  void add_bodies(std::vector<BodyGroup>& groups, const std::vector<LinkPlacement>& link_group);
  // A CoordinateCoupler per coupled mimic joint.
  void add_mimic_constraints(const std::vector<BodyGroup>& groups);
  // Gravity, the joint torques, the passive joint forces (parameters set later) and the caller's.
  void add_forces(const ForceInstaller& install_forces);
  // The Simbody q and u indices of the base and of each joint, the couplings and effort_limits_
  // (the system realized to Model).
  void map_indices(const std::vector<BodyGroup>& groups,
                   const std::unordered_map<std::string, int>& actuated);
  void set_passive_joint_forces(const std::vector<BodyGroup>& groups,
                                const std::unordered_map<std::string, int>& actuated);
  // The passive parameters of actuated joint j, whose diagonal entry of the inverse mass matrix
  // is inv_inertia; validates the URDF <dynamics> and <limit>.
  JointPassiveParameters passive_parameters(const robot::JointInfo& joint, int j,
                                            double inv_inertia) const;
  void size_workspaces(const std::vector<BodyGroup>& groups);

  robot::RobotModel model_;
  SimbodyRobotOptions options_;
  std::unique_ptr<Impl> impl_;  // one pointer hop for the queries; never null

  std::vector<std::string> joint_names_;
  std::vector<std::string> link_names_;
  std::unordered_map<std::string, int> link_lookup_;
  Eigen::VectorXd effort_limits_;
  double total_mass_ = 0.0;
  bool has_constraints_ = false;
};

}  // namespace mindstep::dynamics
