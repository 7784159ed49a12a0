#pragma once
// The planner's posture generator (paper §3): for a contact state, a whole-body configuration that
// realizes every contact, is in static equilibrium with contact forces inside linearized friction
// cones, respects joint and torque limits, avoids collisions with a margin and stays close to a
// reference posture. Solved as one bounded nonlinear least-squares problem (Ceres, LM, dense QR)
// over the base pose, the joints (bounded by their limits) and the weights of the friction-pyramid
// edges at the four corners of every contact (squared parameters, hence nonnegative); the
// inequalities (torque limits, collision margins) enter as hinge penalties. The contact and
// equilibrium residuals have analytic Jacobians (chain_jacobian.h); the hinges are differenced
// numerically, and only while active. A contact may be kinematic-only (placed, carrying no
// force): the add and remove states of the contact planner.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "planner/chain_jacobian.h"
#include "planner/collision_checker.h"
#include "planner/static_torques.h"
#include "robot/kinematics.h"
#include "robot/robot_model.h"
#include "robot/scene.h"

namespace mindstep::planner {

namespace costs {
struct SolveContext;
}  // namespace costs

/// A contact to realize: the robot surface lies on the scene surface, its centre at `position`
/// (m, in the scene surface's x-y plane) and its x axis turned by `yaw` (rad) about the normal.
using Contact = robot::GoalContact;

/// A whole-body configuration.
struct Posture {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  ///< root link frame -> world
  Eigen::VectorXd joints;                                  ///< rad / m, actuated_joints order
};

struct PostureGeneratorConfig {
  double collision_margin = 0.02;  ///< m: pairs closer than this are penalized
  /// m: the equilibrium's corner forces act this far inside the edges of each contact surface
  /// (capped at half of each half-size), so a posture on one sole has its CoM at least this far
  /// inside the sole: the controller needs room to balance, a CoM on the edge is not executable.
  double support_margin = 0.015;
  /// Residual weights: contact position (1/m), orientation (1/rad), equilibrium (per unit of the
  /// robot's weight m·g, moments per m·g·1 m), torque excess (per unit of the joint's effort),
  /// collision (1/m), reference posture (1/rad), force-weight regularization (per unit weight m·g).
  double weight_position = 10000.0;
  double weight_orientation = 3000.0;
  double weight_equilibrium = 3000.0;
  double weight_torque = 100.0;
  double weight_collision = 1000.0;
  double weight_posture = 1.0;
  /// 1/rad: pull of the base's yaw to the reference (scene) base's; 0: the base turns freely.
  double weight_base_yaw = 0.0;
  /// 1/m: pull of the CoM over the remaining support in the weight-shift pre-stage of
  /// solve(..., shift_weight_first = true) (soft: the main stages do the exact balance).
  double weight_com_shift = 300.0;
  /// 1/m: the same pull in the stages after the pre-stage, traded against the reference posture.
  double weight_com_hold = 30.0;
  /// Contact weights of that pre-stage, relative to weight_position / weight_orientation.
  double shift_contact_scale = 0.1;
  double weight_force_regularization = 0.01;
  /// Levenberg–Marquardt iterations per stage (solve() runs three: contacts and statics, then
  /// twice with the collision hinges added, the restart recovering from stalls at the
  /// non-smooth box-box distances).
  int max_iterations = 200;
  /// Ceres' relative cost-decrease stop of each stage.
  double function_tolerance = 1e-10;
  /// Stop after a stage whose result is feasible with no collision pair within the margin (after
  /// stage 1) or after stage 2, instead of always running the three stages (the planner's
  /// search: a feasible posture is all it needs, the rest only polishes the reference term).
  bool stop_when_feasible = false;
  /// Analytic Jacobians of the contact and equilibrium residuals (chain_jacobian.h); false:
  /// finite differences of the same residuals (kept to compare against).
  bool analytic_jacobians = true;
  /// Central finite differences for the numeric Jacobians (the torque and collision hinges,
  /// and all of them without analytic_jacobians); false: forward, half the evaluations.
  bool central_differences = true;
  /// Feasibility tolerances applied to the reported residuals.
  double tolerance_position = 1e-3;     ///< m
  double tolerance_orientation = 1e-2;  ///< rad
  double tolerance_force = 1.0;         ///< N
  double tolerance_moment = 0.5;        ///< N·m
  double tolerance_torque = 1.0;        ///< N·m above the effort limit
  double tolerance_penetration = 1e-3;  ///< m: min distance must be >= -this
  /// Throws std::invalid_argument naming the field and value when a value is out of range.
  void validate() const;
};

/// Each constraint's residual at the returned posture, in physical units.
struct PostureResiduals {
  double contact_position = 0.0;     ///< max over contacts of |surface origin error|, m
  double contact_orientation = 0.0;  ///< max over contacts of the rotation error angle, rad
  double equilibrium_force = 0.0;    ///< |sum f + m g|, N
  double equilibrium_moment = 0.0;   ///< |sum (p - c) x f|, N·m (about the CoM)
  double friction_violation = 0.0;   ///< max over corner forces of friction_cone_violation, N
  double joint_limit = 0.0;          ///< max excess over a joint bound, rad
  double torque_limit = 0.0;         ///< max over joints of |tau| - effort (0 when within), N·m
  double min_distance = 0.0;         ///< min signed distance over the checked pairs, m
  std::string closest_pair;          ///< "link / other" of min_distance
};

/// Force the scene exerts on the robot at one corner of a contact surface.
struct CornerForce {
  std::size_t contact = 0;                          ///< index in the contact state
  std::size_t link = 0;                             ///< KinematicTree link index
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< world, m
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< world, N
};

struct PostureResult {
  bool feasible = false;  ///< every residual within the configured tolerances
  Posture posture;
  std::vector<CornerForce> forces;
  Eigen::VectorXd torques;  ///< static joint torques, N·m, actuated order
  PostureResiduals residuals;
  int iterations = 0;
  double solve_seconds = 0.0;
  std::string solver_report;  ///< Ceres brief report
};

/// Posture generator for one robot in one scene. Construction builds the kinematic tree and FCL
/// geometry once; solve() is called for every contact state the planner explores.
class PostureGenerator {
 public:
  /// `model` and `scene` must outlive the generator. Throws std::invalid_argument on a bad config.
  PostureGenerator(const robot::RobotModel& model, const robot::Scene& scene,
                   PostureGeneratorConfig config = {});

  /// Half-sitting at the scene's initial base pose: the reference posture and default start.
  Posture reference() const;

  /// Solves for `contacts` starting from `initial` (reference() when omitted). Throws
  /// std::invalid_argument on an unknown surface, a repeated robot surface, no contact, or a
  /// joint vector of the wrong size; an unreachable state is returned with feasible = false and
  /// its residuals.
  PostureResult solve(const std::vector<Contact>& contacts) const;
  PostureResult solve(const std::vector<Contact>& contacts, const Posture& initial) const;
  /// As above, but only the contacts with `loaded[i]` true carry force: the others are realized
  /// kinematically and must hold no load. The planner's "add contact" states use this (paper
  /// Figure 5): the new contact touches its surface while the previous contacts still hold the
  /// whole weight, so the controller can move the link there with the CoM of this posture.
  /// Throws std::invalid_argument when `loaded` has the wrong size or no contact is loaded.
  /// `shift_weight_first` (a remove state: the unloaded contacts are where `initial` has them,
  /// loaded): first solve with every contact loaded and the CoM pulled horizontally over the
  /// loaded contacts (weight_com_shift), then as above from there — the weight shift the
  /// controller performs with the contact still down (a direct solve settles in a local minimum
  /// that trades the contacts against the equilibrium).
  /// `com_target` (world, m; z NaN: any height): the CoM is pulled to this point (horizontally
  /// over it when z is NaN) instead of over the loaded contacts' centroid — weight_com_shift in
  /// the pre-stage, weight_com_hold after it (without shift_weight_first only the latter). The
  /// planner leads a one-foot posture's CoM toward the next placement; the pull is soft, the
  /// equilibrium constraints still decide.
  PostureResult solve(const std::vector<Contact>& contacts, const Posture& initial,
                      const std::vector<bool>& loaded, bool shift_weight_first = false,
                      const std::optional<Eigen::Vector3d>& com_target = std::nullopt) const;

  /// Residuals of a given posture and corner forces for `contacts` (used by solve()).
  PostureResiduals evaluate(const std::vector<Contact>& contacts, const Posture& posture,
                            const std::vector<CornerForce>& forces) const;

  /// The smooth residuals Ceres sees (6 per contact: position, orientation; then 6 of the
  /// equilibrium wrench) and their Jacobian with respect to x = (base position, base rotation
  /// vector, joints, 16 edge-weight parameters per contact, force = m g s² edge), as solve()
  /// differentiates them (analytic unless config.analytic_jacobians is false). For tests: the
  /// analytic Jacobian against finite differences. Throws std::invalid_argument on wrong sizes.
  void smooth_residuals(const std::vector<Contact>& contacts, const Eigen::VectorXd& x,
                        Eigen::VectorXd& residuals, Eigen::MatrixXd* jacobian) const;

  const robot::KinematicTree& tree() const { return tree_; }
  const CollisionChecker& collisions() const { return collisions_; }
  /// Indices of collision pairs not ignored for `contacts`: a link touching a scene body through
  /// a contact is not checked against that body.
  std::vector<std::size_t> active_pairs(const std::vector<Contact>& contacts) const;

 private:
  /// The constant data of a solve for `contacts`; throws std::invalid_argument on a bad state.
  costs::SolveContext context(const std::vector<Contact>& contacts) const;
  /// `result`'s posture, corner forces, static torques, residuals and feasibility at the
  /// parameters (base: position + rotation vector; joints; per contact the edge weights).
  void assemble(const std::vector<Contact>& contacts, const costs::SolveContext& ctx,
                const double* base, const Eigen::VectorXd& q,
                const std::vector<Eigen::VectorXd>& weights, PostureResult& result) const;

  const robot::RobotModel& model_;
  const robot::Scene& scene_;
  PostureGeneratorConfig config_;
  robot::KinematicTree tree_;
  StaticTorques torques_;
  CollisionChecker collisions_;
  ChainJacobian chain_;
  Eigen::VectorXd lower_, upper_, effort_, reference_;
};

}  // namespace mindstep::planner
