#pragma once
// The active contacts of the whole-body QP (formulation in whole_body_qp.h): for each, the
// friction-pyramid generators, the map Γ_c from its 16 generator weights to its wrench, the
// generalized force Σ_c J_cᵀ Γ_c s the weights exert (which the equations of motion, the torque
// limits and the torque recovery share), and its 6 non-sliding equality rows
//   J_c nudot = −J̇_c nu − contact_damping · J_c nu  (+ contact_tilt_gain · (n_robot × −n_scene)
//   on the rotational rows).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "controller/fsm.h"
#include "controller/surface_frame.h"
#include "controller/whole_body_qp_problem.h"
#include "robot/scene.h"

namespace mindstep::controller {

struct ContactForces;

/// Constants of the contact model.
struct ContactConstraintParameters {
  double force_scale = 1.0;          ///< s, N per unit generator weight
  double friction_margin = 0.9;      ///< μ' = friction_margin · μ
  double contact_damping = 20.0;     ///< 1/s
  double contact_tilt_gain = 100.0;  ///< 1/s²
};

class ContactConstraints {
 public:
  /// `surfaces`: the robot's surface frames; `scene_normal` / `scene_friction`: per scene surface,
  /// outward world normal and μ. Workspaces sized for `max_contacts` (allocates; call once).
  ContactConstraints(std::vector<SurfaceFrame> surfaces, std::vector<Eigen::Vector3d> scene_normal,
                     std::vector<double> scene_friction, const ContactConstraintParameters& params,
                     int nv, int max_contacts);

  /// For the layout's nc contacts of `contacts` (indices already checked): the generators, Γ_c,
  /// the generalized forces, and the non-sliding rows 6 + 6c .. of qp.A_eq / qp.b_eq. Writes the
  /// geometry of each contact (surface, normal, μ', corner positions) into `out[c]`. 1 kHz path:
  /// allocates only inside the model's queries.
  void assemble(const QpLayout& layout, const RobotDynamics& dynamics,
                const std::vector<ActiveContact>& contacts, QpStorage& qp,
                std::vector<ContactForces>& out);

  /// Σ_c J_cᵀ Γ_c s, nv x 16 nc (first nw columns valid): generalized force per unit w.
  const Eigen::MatrixXd& generalized_forces() const { return JtG_; }
  /// Γ_c of every contact side by side, 6 x 16 nc: the wrench (force, N per unit w / s; moment
  /// about the surface origin, world axes) each generator weight exerts.
  const Eigen::MatrixXd& wrench_map() const { return Gamma_; }
  /// μ' of contact c of the last assemble().
  double friction(int c) const { return friction_[static_cast<std::size_t>(c)]; }
  double force_scale() const { return params_.force_scale; }

  /// The corner forces, total force and moment about the corners' centre of each contact from
  /// the solved weights `w` (16 nc), into `out` (whose geometry assemble() filled). No allocation.
  void report_forces(const QpLayout& layout, const Eigen::Ref<const Eigen::VectorXd>& w,
                     std::vector<ContactForces>& out) const;

 private:
  std::vector<SurfaceFrame> surfaces_;
  std::vector<Eigen::Vector3d> scene_normal_;
  std::vector<double> scene_friction_;
  ContactConstraintParameters params_;

  Eigen::MatrixXd J_;                                       // 6 x nv scratch
  Eigen::MatrixXd Gamma_;                                   // 6 x 16 max_contacts
  Eigen::MatrixXd JtG_;                                     // nv x 16 max_contacts
  std::vector<std::array<Eigen::Vector3d, 4>> generators_;  // per contact: pyramid edges
  std::vector<double> friction_;                            // per contact: μ'
};

/// Per scene surface (Scene::surfaces order): outward world normal, and μ, the inputs of
/// ContactConstraints.
std::vector<Eigen::Vector3d> scene_normals(const robot::Scene& scene);
std::vector<double> scene_frictions(const robot::Scene& scene);

}  // namespace mindstep::controller
