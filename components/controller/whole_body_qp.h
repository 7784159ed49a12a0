#pragma once
// The whole-body QP of the controller (paper §3): each control tick, from the measured robot state
// and the FSM's targets, one strictly convex QP in the accelerations and the contact forces, whose
// solution gives the joint torques.
//
// Assembly, TSID / mc_rtc style: update() reads the state's dynamics once (RobotDynamics), then
// each term writes its part of the preallocated QpStorage (whole_body_qp_problem.h): the
// constraint assemblers of constraints/ (contacts, equations of motion, torque limits, collision
// dampers, joint-limit dampers, contact-force bounds), then the tasks of tasks/ (regularisation,
// posture, base orientation, CoM, moving link). The order is fixed: the objective is summed in it,
// and lockstep runs are bit-identical only as long as it stays.
//
// Decision variables x = [nudot (6+n), w (16 per active contact)]. nudot is the generalized
// acceleration in the wire order of dynamics::FloatingBaseState. Each active contact carries a
// force at each of the robot surface's 4 corners, and each corner force is a non-negative
// combination of the 4 edges of the friction pyramid inscribed in the Coulomb cone of the scene
// surface,
//   f_corner = s Σ_i w_i g_i,  g_i = (n ± μ' t₁ or n ± μ' t₂) / |·|,  w_i ≥ 0,
// with s = WholeBodyQpConfig::force_scale_fraction · m g (so that w is O(1), the solver's
// tolerances being distances in x) and μ' = friction_margin · μ. The cone constraint is therefore
// just the simple bounds w ≥ 0, and any w gives a force inside the (inner-pyramid) cone.
//
// Equalities:
//  - the first 6 rows (base rows) of the floating-base equations of motion,
//      M_b nudot + h_b = Σ_c (J_cᵀ Γ_c s w_c)_b,
//    where J_c is the 6-D Jacobian of the contact's surface frame (origin at its centre, world
//    axes) and Γ_c maps w_c to the contact wrench (force; moment about the surface origin);
//  - non-sliding contacts: J_c nudot + J̇_c nu = −contact_damping · J_c nu (6 rows per contact;
//    the damping pulls back the small velocity the compliant plant contact produces; the rotational
//    rows add contact_tilt_gain · (n_robot × −n_scene), which turns a surface set down on one edge
//    flat).
// The joint rows of the equations of motion are not constraints: they define the torques,
//      τ = (M nudot + h − Σ_c J_cᵀ Γ_c s w_c)_joints,
// after the solve. Every (nudot, w) pair satisfying the base rows is realisable by exactly that τ
// (the joints are fully actuated), so keeping τ out of x loses nothing and makes the QP n
// variables smaller (the dense solver's cost grows with the cube of its size).
//
// Inequalities:
//  - torque limits on x: −τ_max − h_j ≤ M_j nudot − (Σ J_cᵀ Γ_c s)_j w ≤ τ_max − h_j;
//  - joint position limits as velocity dampers (the §5 damper with d the distance to the limit):
//      q̇ + Δt q̈ ≥ −ξ (d − d_s) / (d_i − d_s) when d < d_i (mirror for the upper limit),
//    which are simple bounds on the joint accelerations;
//  - friction cones: w ≥ 0 (simple bounds);
//  - self-collision velocity dampers (self_collision_dampers.h), rows on nudot.
//
// Objective (weights and gains in WholeBodyQpConfig), ½ Σ_t w_t |A_t x − b_t|² + regularisation:
//  - CoM: c̈ = c̈* with c̈* = k_p (c* − c) + k_d (ċ* − ċ), ċ* the target's feed-forward velocity.
//    The base translation rows of the equations of motion are exactly the total linear momentum
//    balance m c̈ = Σ f + m g (base linear velocity is the world velocity of the base origin), so
//    the task is written on the forces, A = Σ_c (force rows of Γ_c) s / m, b = c̈* − g, which needs
//    no J̇_com nu (without any contact c̈ = g whatever x is, and the task is absent). ċ is likewise
//    read from the momentum: m ċ = (M nu)_0..2.
//  - moving link (the FSM's moving surface, if any): 6-D surface-frame acceleration to a PD on its
//    position (with the target's feed-forward velocity) and orientation target;
//  - base orientation toward the posture's base orientation (keeps the trunk upright);
//  - posture: q̈_j = k_p (q*_j − q_j) − k_d q̇_j for every joint;
//  - regularisation: ε_a |nudot|² + ε_w |w|².
// Every joint is in the posture task and every variable is regularised, so H is positive definite
// whatever tasks are active.
//  - scene-collision velocity dampers (scene_collision_dampers.h): every link against every scene
//    box, rows on nudot, leaving out the links in an active contact with a body and letting the
//    moving link come down onto its goal surface (but not through the goal body's other faces:
//    that is what stalls the foot against a step edge in the paper's Figure 9).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "controller/constraints/collision_constraints.h"
#include "controller/constraints/contact_constraints.h"
#include "controller/constraints/contact_force_bounds.h"
#include "controller/constraints/equations_of_motion.h"
#include "controller/constraints/joint_limit_dampers.h"
#include "controller/constraints/torque_limits.h"
#include "controller/fsm.h"
#include "controller/scene_collision_dampers.h"
#include "controller/self_collision_dampers.h"
#include "controller/tasks/base_orientation_task.h"
#include "controller/tasks/com_task.h"
#include "controller/tasks/moving_link_task.h"
#include "controller/tasks/posture_task.h"
#include "controller/tasks/regularization_task.h"
#include "controller/whole_body_qp_problem.h"
#include "dynamics/floating_base_state.h"
#include "dynamics/simbody_robot.h"
#include "qp/dense_qp_solver.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::controller {

/// Weights, gains and limits of the whole-body QP (plain data; the lead maps YAML onto it).
/// Gains are per unit mass/inertia (the QP tracks accelerations), in 1/s² (k_p) and 1/s (k_d).
struct WholeBodyQpConfig {
  /// Control period, s: the step the velocity dampers look ahead by.
  double time_step = 1e-3;
  /// Maximum number of simultaneously active contacts (the QP workspaces are sized for it).
  int max_contacts = 4;

  double com_weight = 1000.0;
  double com_kp = 40.0;
  double com_kd = 12.0;

  double moving_weight = 1000.0;
  double moving_position_kp = 100.0;
  double moving_position_kd = 20.0;
  double moving_orientation_kp = 100.0;
  double moving_orientation_kd = 20.0;

  /// Low against the CoM and moving-link weights on purpose: a long step up needs the pelvis to
  /// pitch for reach, and a stiff trunk task made the swing foot land short of its placement.
  double base_orientation_weight = 10.0;
  double base_orientation_kp = 100.0;
  double base_orientation_kd = 20.0;

  double posture_weight = 1.0;
  double posture_kp = 40.0;
  double posture_kd = 12.0;

  /// ε_a, on |nudot|² ((rad/s²)⁻² or (m/s²)⁻²).
  double acceleration_regularization = 1e-4;
  /// ε_w, on |w|² (w dimensionless, see force_scale_fraction).
  double force_regularization = 1e-3;

  /// Scale of the force variables: s = force_scale_fraction · m g, N.
  double force_scale_fraction = 1.0 / 16.0;
  /// μ' = friction_margin · μ of the scene surface (0 < margin ≤ 1).
  double friction_margin = 0.9;
  /// Gain pulling the contact surface velocity back to zero, 1/s.
  double contact_damping = 20.0;
  /// Gain turning a contact surface flat onto its scene surface (rotational rows), 1/s².
  double contact_tilt_gain = 100.0;

  /// Velocity damper of the joint position limits: influence distance d_i, safety distance d_s
  /// (rad or m, 0 ≤ d_s < d_i) and ξ (rad/s or m/s).
  double limit_influence_distance = 0.1;
  double limit_safety_distance = 0.01;
  double limit_damper_gain = 0.5;
  /// The damper's acceleration bound is clipped to ± this, rad/s², so that a joint entering the
  /// influence zone fast asks for a finite deceleration (the torque limits may still bind).
  double limit_max_acceleration = 500.0;

  /// Torque limits used by the QP: torque_limit_fraction · the URDF effort limits (0 < f ≤ 1).
  double torque_limit_fraction = 1.0;

  /// Self-collision velocity dampers on the manifest's self_collision_pairs (FCL distances).
  bool self_collision_avoidance = true;
  SelfCollisionConfig self_collision;
  /// Scene-collision velocity dampers (FCL distances between link shapes and scene boxes).
  bool scene_collision_avoidance = true;
  SceneCollisionConfig scene_collision;

  qp::QpSettings qp;

  /// Throws std::invalid_argument naming the field and the value.
  void validate() const;
};

/// Outcome of one tick.
enum class WbcStatus {
  kOk,             ///< QP optimal; torque computed from its solution.
  kInvalidState,   ///< non-finite or wrongly sized state: torque held.
  kInvalidTarget,  ///< non-finite target, too many contacts or a bad surface index: torque held.
  kQpFailed,       ///< QP not optimal (see qp_status): torque held.
};
const char* to_string(WbcStatus status);

/// The wrench one active contact exerts on the robot (from the QP solution).
struct ContactForces {
  int robot_surface = -1;
  std::array<Eigen::Vector3d, 4> corner_position;     ///< world, m (ContactSurface corner order)
  std::array<Eigen::Vector3d, 4> corner_force;        ///< world, N, applied on the robot
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< scene surface normal, world
  double friction = 0.0;                              ///< μ' used
  Eigen::Vector3d force = Eigen::Vector3d::Zero();    ///< Σ corner forces, world, N
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();   ///< about the surface origin, world, N·m
};

/// Result of one tick. Sized once by WholeBodyQp::make_output().
struct WholeBodyQpOutput {
  Eigen::VectorXd torque;        ///< N·m, actuated order (held on failure)
  Eigen::VectorXd acceleration;  ///< nudot, wire order (of the last successful solve)
  int num_contacts = 0;
  std::vector<ContactForces> contacts;  ///< first num_contacts entries valid (max_contacts)

  WbcStatus status = WbcStatus::kOk;
  bool holding = false;  ///< the torque is the last valid one (status != kOk)
  qp::QpStatus qp_status = qp::QpStatus::kOptimal;
  int num_variables = 0;
  int num_equalities = 0;
  int num_inequalities =
      0;  ///< general rows (torque limits, collision dampers); bounds not counted
  /// Smallest self-collision shape distance, m (+inf when avoidance is off).
  double min_self_distance = std::numeric_limits<double>::infinity();
  /// Smallest link-to-scene distance, m (+inf when avoidance is off or nothing is near), and the
  /// pair (names owned by the controller; nullptr when none).
  double min_scene_distance = std::numeric_limits<double>::infinity();
  const std::string* scene_closest_link = nullptr;
  const std::string* scene_closest_body = nullptr;
  int iterations = 0;
  /// The full QP was infeasible and this tick was solved without the collision-damper rows
  /// (torque limits only); iterations_relaxed_first: iterations of the failed first solve.
  bool dampers_relaxed = false;
  int iterations_relaxed_first = 0;
  /// The full QP was infeasible and this tick was solved with the damper rows that ask for
  /// separation lowered to asking for none (only "no faster approach" kept); dampers_relaxed
  /// stays false when that was feasible.
  bool dampers_softened = false;
  /// Even that was infeasible: solved without any general inequality (torque limits dropped; the
  /// torque may exceed the effort limits and the plant saturates it).
  bool torque_limits_relaxed = false;
  double solve_time = 0.0;  ///< s, QP solve only
  double tick_time = 0.0;   ///< s, model update + assembly + solve
  double objective = 0.0;
  /// Task errors at the measured state (for the controller status topic).
  double com_error = 0.0;                 ///< m, |c* − c|
  double moving_position_error = 0.0;     ///< m, moving surface to its target (0 if none)
  double moving_orientation_error = 0.0;  ///< rad (0 if none)
  double base_orientation_error = 0.0;    ///< rad, base to the posture's base orientation
};

class WholeBodyQp {
 public:
  /// Builds the controller's own SimbodyRobot from `robot` (it never reads the plant) and sizes
  /// every workspace; the scene gives the friction and normals of the contacts. Throws
  /// std::invalid_argument for a bad config.
  WholeBodyQp(const robot::RobotModel& robot, const robot::Scene& scene,
              const WholeBodyQpConfig& config = {},
              const dynamics::SimbodyRobotOptions& model_options = {});
  ~WholeBodyQp();
  WholeBodyQp(const WholeBodyQp&) = delete;
  WholeBodyQp& operator=(const WholeBodyQp&) = delete;

  /// An output sized for this controller (allocates; call once).
  WholeBodyQpOutput make_output() const;

  /// One control tick (1 kHz): sets the model to `state`, assembles and solves the QP for the
  /// targets' active contacts and tasks, fills `out`. Never throws; bad input or a failed solve is
  /// reported in out.status and the last valid torque is held (zero before the first success).
  /// No heap allocation in this class's code (the workspaces are sized at construction).
  void update(const dynamics::FloatingBaseState& state, const FsmOutput& targets,
              WholeBodyQpOutput& out);

  /// The controller's model (at the last valid state).
  const dynamics::SimbodyRobot& model() const { return *robot_; }
  const WholeBodyQpConfig& config() const { return config_; }
  /// Torque limits used, N·m, actuated order.
  const Eigen::VectorXd& torque_limits() const { return torque_limits_.limits(); }

  /// True when `state` is sized for the robot, finite and has a normalisable orientation (what
  /// update() requires before it touches the model).
  bool state_valid(const dynamics::FloatingBaseState& state) const;
  /// Reports `status` in `out` and puts the last valid torque there (zero before the first
  /// success): what update() does on bad input, for callers that reject a tick themselves.
  void hold(WbcStatus status, WholeBodyQpOutput& out) const;

 private:
  bool targets_valid(const FsmOutput& targets) const;
  // The equalities, general inequalities and simple bounds of this tick; returns the number of
  // general inequality rows.
  int assemble_constraints(const QpLayout& layout, const FsmOutput& targets,
                           WholeBodyQpOutput& out);
  // The objective: regularisation, then the tasks (the order fixes the floating-point sums).
  void assemble_objective(const QpLayout& layout, const FsmOutput& targets, WholeBodyQpOutput& out);
  // Solves with `num_inequalities` general rows, dropping the collision-damper rows and then the
  // torque limits while the QP is infeasible.
  const qp::QpResult& solve(const QpLayout& layout, int num_inequalities, WholeBodyQpOutput& out);

  WholeBodyQpConfig config_;
  robot::Scene scene_;
  std::unique_ptr<dynamics::SimbodyRobot> robot_;
  int n_ = 0;   // actuated joints
  int nv_ = 0;  // 6 + n
  double mass_ = 0.0;
  Eigen::Vector3d gravity_;
  double force_scale_ = 1.0;
  int num_robot_surfaces_ = 0;
  int num_scene_surfaces_ = 0;

  // The terms of the QP, in the order update() assembles them.
  RobotDynamics dynamics_;
  ContactConstraints contacts_;
  TorqueLimits torque_limits_;
  CollisionConstraints collisions_;
  JointLimitDampers joint_limits_;
  ContactForceBounds force_bounds_;
  RegularizationTask regularization_;
  PostureTask posture_;
  BaseOrientationTask base_orientation_;
  ComTask com_;
  MovingLinkTask moving_link_;
  QpStorage qp_;  // sized for max_contacts and every damper row

  // One solver per number of active contacts (the solver's variable count is fixed).
  std::vector<std::unique_ptr<qp::DenseQpSolver>> solvers_;
  Eigen::VectorXd last_torque_;
};

}  // namespace mindstep::controller
